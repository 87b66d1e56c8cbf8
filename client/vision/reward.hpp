#pragma once

#include "client/vision/grid_observation.hpp"

namespace naoxcs::vision {

/// The reward of the paper's section IV-A3 for reaching `observation`: 1000 when bit 5 (the
/// centre cell, index 4) is 1; otherwise 100 for every other bit that is 1, and 0 when none is.
double Reward(const GridObservation& observation);

/// True when the centre cell sees the target: the goal state that ends a trial.
bool IsGoal(const GridObservation& observation);

/// The reward for reaching the goal.
inline constexpr double kGoalReward = 1000.0;
/// The reward for each non-centre cell that sees red.
inline constexpr double kPartialReward = 100.0;

}  // namespace naoxcs::vision
