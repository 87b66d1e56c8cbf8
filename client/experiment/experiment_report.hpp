#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/experiment/preset.hpp"
#include "client/experiment/records_csv.hpp"

namespace naoxcs::experiment {

/// One finished run read back from disk.
struct RunData {
  std::uint32_t run = 0;
  std::vector<TrialRow> trials;
  nlohmann::json info;  ///< its run.json
};

/// Averages over runs at one point of a figure's x axis.
struct CurvePoint {
  std::size_t runs = 0;  ///< runs that have this trial
  double steps = 0.0;
  double macro_population = 0.0;
  double payoff = 0.0;
  double robot_seconds = 0.0;
  double goal_rate = 0.0;
};

/// The runs of one condition and what they add up to.
struct ConditionData {
  const ConditionSpec* spec = nullptr;
  std::vector<RunData> runs;
  /// x -> averages: the trial number for table2-like presets, trials since the change for
  /// presets with trials after the change (the paper's Fig. 4 starts at the change).
  std::map<std::uint32_t, CurvePoint> curve;
  double seconds_per_trial = 0.0;  ///< mean robot seconds over every trial of every run
  /// The same with the reset to (0, 0) before each trial counted (the paper's robot spent it).
  double seconds_with_reset_per_trial = 0.0;
  double steps_per_trial = 0.0;
  double test_goal_rate = 0.0;  ///< share of test trials that reached the goal
  double test_steps = 0.0;      ///< mean steps of the test trials
  double change_trial = 0.0;    ///< mean number of trials before the change
  std::size_t changes_requested_by_robot = 0;
  /// Per run, the first trial after the change from which every trial reached the goal (0: never).
  std::vector<std::uint32_t> convergence;
  /// The first x of the averaged steps curve from which it stays within 0.25 steps of its last
  /// training value (0 for an empty curve): where the mean curve levels off.
  std::uint32_t curve_settles = 0;
};

/// Everything an experiment folder holds.
struct ExperimentData {
  PresetSpec preset;
  std::uint32_t runs_planned = 0;
  std::uint64_t seed = 0;
  std::vector<ConditionData> conditions;
  std::vector<std::string> missing;  ///< runs planned but not complete on disk, and why
};

/// Reads every planned run of `preset` from `out` (complete runs only; the others are listed in
/// `missing`) and computes the averages.
ExperimentData CollectResults(const PresetSpec& preset, std::uint32_t runs, std::uint64_t seed,
                              const std::filesystem::path& out);

/// What WriteReport() produced.
struct ReportFiles {
  std::filesystem::path report;
  std::vector<std::filesystem::path> plots;
  std::string plot_problem;  ///< why plots are missing, empty when they were drawn
};

/// Writes out/summary/*.csv (the averaged curves), out/summary/summary.json (SummaryJson()),
/// out/plots/*.png (laid out like the paper's Fig. 3 or Fig. 4, drawn with gnuplot) and
/// out/report.md (our numbers beside the paper's).
///
/// report.md's "Statistics" section gives, per condition, the mean over runs of a per-run figure
/// with its 95% bootstrap interval (table2: a run's mean robot seconds and steps per trial over
/// all its trials; relearn: the same over trials 1..trials_after_change after the change), and
/// tests the paper's orderings (Table II's, Fig. 4's beta_p = 0.8 against 0.2) with a paired
/// Wilcoxon signed-rank test over the runs with the same number in both conditions, each claim
/// judged "reproduced", "opposite" or "inconclusive" at p < 0.05 (uncorrected); a claim whose
/// condition is not in `data` is skipped and said so.
ReportFiles WriteReport(const ExperimentData& data, const std::filesystem::path& out);

/// The figures of `data` as JSON (for --json): per condition its averages and "statistics"
/// (figure -> mean, low, high, runs), and "claims", one object per tested ordering with its
/// test (pairs, nonzero_pairs, mean_difference interval, w_plus, p_value, p_exact) and "verdict".
nlohmann::json SummaryJson(const ExperimentData& data);

}  // namespace naoxcs::experiment
