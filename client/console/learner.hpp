#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "client/controller/explore_strategy.hpp"
#include "client/controller/goal_memory.hpp"
#include "client/controller/learning_rates.hpp"
#include "common/messages.hpp"

namespace naoxcs::console {

/// Which trials the learner runs: only explore trials, only exploit trials, Wilson's alternation,
/// or the paper's framework (goal memory, stop exploring once learned, verify after a change).
enum class RunMode : std::uint8_t { kExplore = 0, kExploit = 1, kAlternate = 2, kPaper = 3 };

/// What one environment step did, as the console shows it.
struct StepReport {
  std::uint32_t trial = 0;  ///< 1-based number of the trial this step belongs to
  bool exploit = false;
  std::uint32_t step_in_trial = 0;  ///< 1-based
  std::string bits;                 ///< the 9-bit state the action was chosen on, e.g. "100000000"
  msg::Direction action = msg::Direction::kUp;
  double reward = 0.0;    ///< the reward the step earned
  msg::HeadPose pose;     ///< head pose after the step
  std::string next_bits;  ///< the state after the step
  bool trial_ended = false;
  std::optional<msg::LearningProgress> trial_result;  ///< set when trial_ended
};

/// One classifier as the paper's Table III prints it, plus whether it is in the current [M]/[A].
struct ClassifierRow {
  std::uint64_t id = 0;
  std::string condition;  ///< ternary string over {0, 1, #}
  msg::Direction action = msg::Direction::kUp;
  double prediction = 0.0;
  double error = 0.0;
  double fitness = 0.0;
  std::uint32_t experience = 0;
  std::uint32_t numerosity = 0;
  bool in_match_set = false;
  bool in_action_set = false;
};

/// Where the paper's framework is (learning / learned / waiting-for-change / verifying /
/// relearning; Wilson's alternation reports "alternating"), and what it asks of the operator.
struct FrameworkView {
  std::string state;
  /// The remembered optimal sequence (valid once an exploit trial reached the goal).
  controller::GoalMemory goal_memory;
  /// Set while the learner asks for an environment change (the text the robot says).
  std::optional<std::string> change_request;
};

/// What the console needs from the learning controller: one step at a time, live settings, a
/// view of the population and its persistence.
///
/// The console calls every method from one thread at a time (it serializes them), so an
/// implementation needs no locking of its own. Methods that take a setting throw
/// std::invalid_argument with a message naming the bad value; the console turns that into a 400.
class Learner {
 public:
  virtual ~Learner() = default;

  /// Runs one environment step, opening a trial first when none is open. Throws
  /// client::LinkError when the robot does not answer; the open trial is then abandoned.
  virtual StepReport Step() = 0;

  /// Closes the open trial without learning from its remaining steps (stop, emergency stop).
  virtual void AbortTrial() = 0;

  /// Takes effect at the next trial.
  virtual void SetMode(RunMode mode) = 0;
  virtual RunMode mode() const = 0;

  /// Takes effect at the next trial.
  virtual void SetStrategy(controller::ExploreStrategy strategy) = 0;
  virtual controller::ExploreStrategy strategy() const = 0;

  /// Takes effect at the next update. Throws std::invalid_argument (from
  /// controller::LearningRates::Validate()) for a rate outside (0, 1].
  virtual void SetLearningRates(const controller::LearningRates& rates) = 0;
  virtual controller::LearningRates learning_rates() const = 0;

  virtual FrameworkView framework() const = 0;

  /// The population with the current [M] and [A] marked.
  virtual std::vector<ClassifierRow> Population() const = 0;

  /// Writes the population as the text LoadPopulation() reads back (the console stores it
  /// atomically). Throws std::runtime_error with a clear message on failure.
  virtual void SavePopulation(std::ostream& out) const = 0;

  /// Replaces the population with the one in `path`. On any error (missing, corrupt, wrong
  /// version) throws std::runtime_error with a clear message and keeps the current population.
  virtual void LoadPopulation(const std::filesystem::path& path) = 0;

  /// Tells the learner the environment was changed (by the sim, or by the operator who confirmed
  /// it), so the paper's framework moves on to verifying the remembered sequence.
  virtual void EnvironmentChanged() = 0;
};

std::string_view ToString(RunMode mode);
/// Parse the names ToString() prints; throw std::invalid_argument listing the valid names.
RunMode ParseRunMode(std::string_view text);
msg::Direction ParseDirection(std::string_view text);

}  // namespace naoxcs::console
