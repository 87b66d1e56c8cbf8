#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "client/xcs/action_selection.hpp"
#include "client/xcs/action_set.hpp"
#include "client/xcs/bit_string.hpp"
#include "client/xcs/match_set.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/population.hpp"
#include "client/xcs/prediction_array.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// What a step is allowed to change.
enum class LearningMode {
  kLearn,   ///< Covering, reinforcement, GA, subsumption, deletion, Specify: the full XCS.
  kUpdate,  ///< Covering and reinforcement only (no GA, no Specify); the time step does not move.
  kFrozen,  ///< Nothing changes: no covering, no update, no GA; only actions are selected.
};

/// The XCS classifier system of Butz & Wilson, "An Algorithmic Description of XCS" (2001), with
/// the separate learning rates beta_p, beta_eps and beta_F of the NAO paper (equations 1, 4, 5),
/// driven one step at a time by its caller.
///
/// One step of a multi-step problem (a maze, the robot's head search) is:
///
///   1. FormMatchSet(input): forms [M] for the input; in kLearn and kUpdate mode it covers until
///      theta_mna actions are advocated (creating classifiers, deleting if the population exceeds
///      N).
///   2. prediction_array(): the fitness-weighted prediction of every action, with "not advocated"
///      visible for actions no classifier proposes.
///   3. The caller picks the action itself, or calls SelectAction() with a built-in or its own
///      selector (RandomActionSelector, GreedyActionSelector, SemiUniformActionSelector).
///   4. FormActionSet(action): forms [A]. The caller may inspect it (action_set(), population()),
///      ask ActionSetMatch(new_input) whether a new input matches all, none or some of [A]'s
///      classifiers, and RestrictActionSet(new_input) to keep only the matching ones.
///   5. The caller executes the action, gets reward r and whether the problem ended, and calls
///      Reward(r, end_of_problem). If a previous action set [A]-1 exists, it is updated towards
///      P = r_-1 + gamma * max PA (PA of this step) and the GA may run in it; at the end of a
///      problem [A] itself is updated towards r (and the GA may run in it) and [A]-1 is cleared;
///      otherwise [A] becomes [A]-1 for the next step.
///
/// A single-step problem (the multiplexer) is the same sequence with end_of_problem = true on every
/// step: [A] is updated towards r and [A]-1 never exists.
///
/// EndProblem() forgets [M], [A], [A]-1 and the stored reward without learning (an aborted trial).
///
/// Inputs are BitStrings of exactly input_length() bits; bit index 0 is the first bit (for the
/// robot's camera code, the paper's bit 1, the top-left cell). Actions are integers in
/// [0, action_count()).
///
/// Every random choice draws from the one generator this instance owns: the same seed, parameters
/// and sequence of calls give the same population bit for bit. Parameters may change between steps
/// (set_parameters()), for instance beta_p when the environment changes. The time step counts the
/// Reward() calls made in kLearn mode; covering and GA time stamps use it.
///
/// The instance is not thread-safe; use one per thread.
class Xcs {
 public:
  /// Creates an empty XCS for inputs of `input_length` bits and `action_count` actions, with its
  /// generator seeded by `seed`. Throws std::invalid_argument if the parameters are invalid (naming
  /// every bad field), `input_length` is 0 or `action_count` < 1, or theta_mna > action_count.
  Xcs(const Parameters& parameters, std::size_t input_length, int action_count, std::uint64_t seed);

  // --- one step -------------------------------------------------------------------------------

  /// Forms the match set [M] for `input` and the prediction array. Covers missing actions unless
  /// the mode is kFrozen. Clears [A] (the action set of the previous call is now in [A]-1 if
  /// Reward() moved it there). Throws std::invalid_argument if `input` has the wrong length.
  const MatchSet& FormMatchSet(const BitString& input);

  /// Returns the prediction array of the last FormMatchSet().
  const PredictionArray& prediction_array() const { return prediction_array_; }

  /// Calls `selector` with the prediction array and this instance's generator and returns the
  /// action it picked. Throws std::logic_error if no match set was formed since the last step or
  /// the selector returns an action out of range.
  int SelectAction(const ActionSelector& selector);

  /// Forms the action set [A] from [M] for `action` (chosen by the caller or SelectAction()).
  /// Throws std::invalid_argument for an action out of range and std::logic_error if no match set
  /// was formed. [A] may be empty (for a not-advocated action, or in kFrozen mode).
  const ActionSet& FormActionSet(int action);

  /// Reports whether `input` matches all, none or some classifiers of [A].
  SetMatch ActionSetMatch(const BitString& input) const;

  /// Keeps only the classifiers of [A] that match `input`; returns how many remain.
  std::size_t RestrictActionSet(const BitString& input);

  /// Reports whether `input` matches all, none or some classifiers of [A]-1.
  SetMatch PreviousActionSetMatch(const BitString& input) const;

  /// Keeps only the classifiers of [A]-1 that match `input`; returns how many remain.
  std::size_t RestrictPreviousActionSet(const BitString& input);

  /// Gives the reward of the action of [A] (see the class comment). In kFrozen mode it changes
  /// nothing; in kUpdate mode it updates but runs no GA. Throws std::logic_error if no action set
  /// was formed since the last FormMatchSet().
  void Reward(double reward, bool end_of_problem);

  /// Ends the current problem without learning: clears [M], [A], [A]-1 and the stored reward.
  void EndProblem();

  // --- state ----------------------------------------------------------------------------------

  /// Returns the match set of the last FormMatchSet().
  const MatchSet& match_set() const { return match_set_; }

  /// Returns the current action set [A].
  const ActionSet& action_set() const { return action_set_; }

  /// Returns the previous step's action set [A]-1 (empty at the start of a problem).
  const ActionSet& previous_action_set() const { return previous_action_set_; }

  /// Returns the population [P].
  const Population& population() const { return population_; }

  /// Returns the number of macro-classifiers in [P].
  std::size_t macro_size() const { return population_.size(); }

  /// Returns the number of micro-classifiers in [P] (never more than N after a step).
  std::int64_t micro_size() const { return population_.micro_size(); }

  /// Returns the time step t (Reward() calls in kLearn mode, plus the time loaded from a file).
  std::int64_t time_step() const { return time_step_; }

  /// Returns the input length in bits.
  std::size_t input_length() const { return population_.condition_length(); }

  /// Returns the number of actions.
  int action_count() const { return action_count_; }

  /// Returns the parameters in force.
  const Parameters& parameters() const { return parameters_; }

  /// Replaces the parameters from the next call on; throws std::invalid_argument (and keeps the old
  /// ones) if they are invalid. A smaller N deletes classifiers at once until the population fits.
  void set_parameters(const Parameters& parameters);

  /// Returns the learning mode.
  LearningMode mode() const { return mode_; }

  /// Sets the learning mode (kFrozen for test trials and inspection).
  void set_mode(LearningMode mode) { mode_ = mode; }

  /// Returns this instance's generator (for callers' own selectors; drawing from it is part of the
  /// deterministic sequence).
  Random& random() { return random_; }

  /// Returns the number of GA invocations so far.
  std::int64_t ga_count() const { return ga_count_; }

  /// Returns the number of covering classifiers created so far.
  std::int64_t covering_count() const { return covering_count_; }

  // --- persistence ----------------------------------------------------------------------------

  /// Writes the population, parameters, time step, counters and generator state to `path` in the
  /// text format of serialization.hpp, atomically (a temporary file renamed over `path`). Throws
  /// std::runtime_error if the file cannot be written; `path` is then untouched.
  void Save(const std::filesystem::path& path) const;

  /// Writes the same text to `out`.
  void Save(std::ostream& out) const;

  /// Reads a file written by Save(). Throws std::runtime_error naming the file and line for a
  /// corrupt, truncated or unknown-version file; nothing is half-loaded because the result is a
  /// new instance.
  static Xcs Load(const std::filesystem::path& path);

  /// Reads the text of Save(std::ostream&); `source` names the origin in error messages.
  static Xcs Load(std::istream& in, const std::string& source = "<stream>");

  /// Restores a population and counters (used by Load and by tests building a population by hand).
  /// Throws std::invalid_argument if a classifier does not fit (wrong length, action out of range,
  /// numerosity < 1) or the population exceeds N.
  void RestorePopulation(Population population, std::int64_t time_step);

 private:
  friend void WriteXcs(std::ostream& out, const Xcs& xcs);
  friend Xcs ReadXcs(std::istream& in, const std::string& source);

  void Cover(const BitString& input);
  void UpdateAndDiscover(ActionSet& set, double payoff, const BitString& input);
  void DeleteWhileOverLimit();
  std::array<IndexSet*, 3> Tracked();

  Parameters parameters_;
  int action_count_;
  Random random_;
  Population population_;
  MatchSet match_set_;
  PredictionArray prediction_array_;
  ActionSet action_set_;
  ActionSet previous_action_set_;
  BitString input_;
  BitString previous_input_;
  double previous_reward_ = 0;
  bool have_match_set_ = false;
  LearningMode mode_ = LearningMode::kLearn;
  std::int64_t time_step_ = 0;
  std::int64_t ga_count_ = 0;
  std::int64_t covering_count_ = 0;
  std::vector<std::uint8_t> action_present_;
};

}  // namespace naoxcs::xcs
