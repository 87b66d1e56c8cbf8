#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "client/experiment/experiment_report.hpp"

// The averaged curves of an experiment as CSV tables and as the paper's figure (gnuplot).
namespace naoxcs::experiment {

/// Every x that any condition's curve has, ascending.
std::vector<std::uint32_t> CurveXs(const ExperimentData& data);

/// Writes summary/{steps,macro_population,payoff,robot_seconds,goal_rate}.csv: x, then one column
/// per condition (empty where a condition has no run at that x).
void WriteCurveTables(const ExperimentData& data, const std::filesystem::path& summary);

/// How far apart on the x axis DrawFigure() draws the conditions' points, in trials, so that
/// curves which coincide (conditions with identical runs, or the same means) stay visible side
/// by side; each condition also has its own dash pattern and point type.
inline constexpr double kConditionOffset = 0.12;

/// What DrawFigure() produced.
struct PlotResult {
  std::string figure;         ///< "fig3" (Table II-like presets) or "fig4" (with a change)
  std::filesystem::path png;  ///< where the figure is, or would have been
  std::string problem;        ///< why there is no figure; empty when it was drawn
};

/// Draws `plots`/<preset>-<figure>.png from the tables WriteCurveTables() wrote into `summary`,
/// laid out like the paper's Fig. 3 (steps, population) or Fig. 4 (steps, payoff after the
/// change) with one legend in a strip of its own under both panels, and keeps the gnuplot script
/// beside it. Only a whole plot reaches the PNG (drawn into a scratch file, then written
/// atomically), so a failed gnuplot or a full disk leaves no partial file; a missing gnuplot is a
/// `problem`, not an error.
PlotResult DrawFigure(const ExperimentData& data, const std::filesystem::path& summary,
                      const std::filesystem::path& plots);

}  // namespace naoxcs::experiment
