#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

namespace naoxcs::controller {

/// The prediction array: the system prediction of each action, std::nullopt where no classifier
/// of the match set advocates it.
using PredictionValues = std::vector<std::optional<double>>;

/// An action and why it was chosen (recorded per step).
struct ActionChoice {
  int action = 0;
  /// "greedy", "greedy-tie", "random", "unknown", "same-input", "continue", "keep", "reselect",
  /// "drop"
  std::string_view reason;
};

/// The reason of a greedy choice with one best action ...
inline constexpr std::string_view kGreedy = "greedy";
/// ... and of one drawn at random among several actions of the same best prediction.
inline constexpr std::string_view kGreedyTie = "greedy-tie";
/// The reason of a move made where no classifier advocated anything (a frozen XCS).
inline constexpr std::string_view kUnknown = "unknown";

/// True for the reasons of moves that show no knowledge: a tie broken at random, a move nothing
/// advocated.
inline bool IsGuess(std::string_view reason) {
  return reason == kGreedyTie || reason == kUnknown;
}

/// The action choices of the explore strategies and of exploit trials (section III-D), on the
/// controller's own seeded generator. Every draw comes from raw 64-bit outputs with fixed
/// formulas, so a seed gives the same choices with every standard library.
class ActionSelector {
 public:
  explicit ActionSelector(std::uint64_t seed) : engine_(seed) {}

  /// The action of highest prediction ("greedy"); ties are broken uniformly at random
  /// ("greedy-tie").
  ActionChoice Greedy(const PredictionValues& predictions);
  /// A uniformly random action among those the match set advocates.
  ActionChoice Random(const PredictionValues& predictions);
  /// Greedy with probability `p_greedy`, otherwise Random().
  ActionChoice SemiUniform(const PredictionValues& predictions, double p_greedy);

  /// Consistent actions on a changed input (see docs/controller.md). `matching_share` is the part
  /// of the previous action set, weighted by numerosity x fitness, whose conditions match the new
  /// input. All of it matches: keep `current` ("continue"). None: the action set is dropped and a
  /// new random action is drawn ("drop"). Some: keep `current` with probability `matching_share`
  /// ("keep"), otherwise draw uniformly among the other advocated actions ("reselect").
  ActionChoice ConsistentOnChange(int current, double matching_share,
                                  const PredictionValues& predictions);

  /// A uniform double in [0, 1).
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// A uniform integer in [0, n), n > 0.
  std::uint64_t Below(std::uint64_t n);

 private:
  std::mt19937_64 engine_;
};

}  // namespace naoxcs::controller
