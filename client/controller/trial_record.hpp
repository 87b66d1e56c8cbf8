#pragma once

#include <cstdint>
#include <string>

#include "client/controller/framework_state.hpp"
#include "client/controller/learning_rates.hpp"
#include "client/controller/trial_kind.hpp"

namespace naoxcs::controller {

/// What the controller did on one head step of a trial.
struct StepRecord {
  std::uint32_t trial = 0;  ///< 1-based
  std::uint32_t step = 0;   ///< 1-based within the trial
  TrialKind kind = TrialKind::kExplore;
  std::string input;       ///< the 9 bits before the move, paper's bit 1 first
  int action = 0;          ///< 0 up, 1 right, 2 down, 3 left (the paper's 00..11)
  std::string choice;      ///< why this action: "greedy", "random", "continue", "drop", ...
  double predicted = 0.0;  ///< the prediction array's value of the action (0 when unknown)
  std::string next_input;  ///< the 9 bits after the move
  double reward = 0.0;
  double yaw_rad = 0.0;  ///< head pose after the move
  double pitch_rad = 0.0;
  std::int64_t robot_time_ns = 0;  ///< frame stamp after the move
  bool learned = false;            ///< an XCS update happened on this step
  bool goal = false;
  bool boundary = false;
};

/// The result of one trial.
struct TrialRecord {
  std::uint32_t trial = 0;  ///< 1-based over the run, test trials included
  TrialKind kind = TrialKind::kExplore;
  FrameworkState state = FrameworkState::kLearning;  ///< the framework's state when it started
  TrialOutcome outcome = TrialOutcome::kStepLimit;
  std::uint32_t steps = 0;
  double payoff = 0.0;                 ///< sum of the rewards of its steps
  std::string goal_input;              ///< the 9 bits at the goal, empty if not reached
  std::uint32_t macro_population = 0;  ///< at the end of the trial
  std::uint32_t micro_population = 0;
  double robot_seconds = 0.0;  ///< robot clock from the first frame to the last
  /// Robot clock spent on the reset to (0, 0) before the trial: from the last frame of the trial
  /// before to the first frame of this one (0 for a runner's first trial, which has none before).
  double reset_seconds = 0.0;
  bool environment_changed = false;  ///< the environment was changed just before this trial
  std::string scenario;              ///< the environment the trial ran in
  LearningRates rates;               ///< the learning rates in force
};

}  // namespace naoxcs::controller
