#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/experiment/experiment_report.hpp"

// Checks report.md warns about: conditions whose runs came out the same, trial for trial.
namespace naoxcs::experiment {

/// Two conditions whose runs with the same number produced the same trial records.
struct IdenticalTrajectories {
  std::string a;  ///< condition names, in the preset's order
  std::string b;
  std::size_t pairs = 0;            ///< runs with the same number in both conditions
  std::vector<std::uint32_t> runs;  ///< the run numbers whose records are identical
};

/// True when two runs' trial records are the same in every trial: kind, framework state,
/// outcome, steps, payoff, goal state, population sizes, robot seconds, reset seconds, change
/// marks and scenario. The learning rates in force are not compared: they are what a condition
/// sets.
bool SameTrajectory(const RunData& x, const RunData& y);

/// Every pair of conditions with at least one identical run pair, in the preset's order.
std::vector<IdenticalTrajectories> FindIdenticalTrajectories(const ExperimentData& data);

/// summary.json's "identical_trajectories": one object per pair (a, b, pairs, runs).
nlohmann::json IdenticalTrajectoriesJson(const std::vector<IdenticalTrajectories>& found);

/// report.md's warning section ("" when nothing was found): which conditions, in how many runs,
/// and why that happens.
std::string IdenticalTrajectoriesSection(const ExperimentData& data,
                                         const std::vector<IdenticalTrajectories>& found);

}  // namespace naoxcs::experiment
