#include "client/experiment/experiment_report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>

#include "client/experiment/execute_run.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::experiment {
namespace {

constexpr std::uint64_t kSeed = 3;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("naoxcs-report-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// What a synthetic run's trial `trial` (1-based, trials_since_change `since`) took.
struct TrialCost {
  std::uint32_t steps = 0;
  double seconds = 0.0;
};
using CostOf =
    std::function<TrialCost(std::size_t condition, std::uint32_t run, std::uint32_t since)>;

// Writes a complete run folder as ExecuteRun() would (trials.csv and run.json), `before` trials
// before the change and `after` from it on, the last `tests` of them test trials.
void WriteRun(const std::filesystem::path& out, const PresetSpec& preset, std::size_t condition,
              std::uint32_t run, std::uint32_t before, std::uint32_t after, std::uint32_t tests,
              const CostOf& cost) {
  std::vector<TrialRow> rows;
  for (std::uint32_t t = 1; t <= before + after; ++t) {
    TrialRow row;
    row.record.trial = t;
    row.record.kind =
        t > before + after - tests ? controller::TrialKind::kTest : controller::TrialKind::kExplore;
    row.record.outcome = controller::TrialOutcome::kGoal;
    row.trials_since_change = t > before ? t - before : 0;
    row.record.environment_changed = t == before + 1;
    const TrialCost c = cost(condition, run, row.trials_since_change);
    row.record.steps = c.steps;
    row.record.robot_seconds = c.seconds;
    row.record.scenario = preset.initial_scenario;
    rows.push_back(row);
  }
  const std::string& name = preset.conditions[condition].name;
  const auto dir = RunFolder(out, name, run);
  WriteFileAtomically(dir / "trials.csv", TrialsCsv(rows));
  const nlohmann::json info = {{"status", "complete"},
                               {"seed", ConditionRunSeed(preset, kSeed, name, run)},
                               {"change", {{"after_trial", before}, {"requested_by_robot", true}}}};
  WriteFileAtomically(dir / "run.json", info.dump(2));
}

// Table II-like runs: every trial of run r of condition c takes seconds[c] + a per-run offset
// shared by the conditions (runs differ much more than conditions do, as with common seeds)
// plus a small per-pair jitter under 0.4 s, below the smallest gap between seconds[] (0.7 s).
ExperimentData Table2Data(const std::filesystem::path& out, const std::vector<double>& seconds,
                          std::uint32_t runs) {
  const PresetSpec preset = MakePreset("table2");
  for (std::size_t c = 0; c < preset.conditions.size(); ++c) {
    for (std::uint32_t r = 1; r <= runs; ++r) {
      WriteRun(out, preset, c, r, 10, 12, 2,
               [&](std::size_t cond, std::uint32_t run, std::uint32_t) {
                 const double value = seconds[cond] + 3.0 * std::sin(run) +
                                      0.1 * static_cast<double>((run * 7 + cond * 3) % 5);
                 return TrialCost{static_cast<std::uint32_t>(std::lround(value / 2.0)), value};
               });
    }
  }
  return CollectResults(preset, runs, kSeed, out);
}

std::vector<std::string> Verdicts(const nlohmann::json& summary) {
  std::vector<std::string> v;
  for (const auto& claim : summary["claims"]) v.push_back(claim["verdict"]);
  return v;
}

const std::vector<double> kPaperSeconds = {34.2, 30.5, 24.4, 20.2, 19.5};

TEST(ExperimentReportTest, Table2ClaimsInThePapersOrderAreReproduced) {
  const auto out = TempDir("clear");
  const ExperimentData data = Table2Data(out, kPaperSeconds, 8);
  ASSERT_TRUE(data.missing.empty()) << data.missing.front();
  const nlohmann::json summary = SummaryJson(data);
  ASSERT_EQ(summary["claims"].size(), 5u);
  EXPECT_EQ(Verdicts(summary), std::vector<std::string>(5, "reproduced"));
  const auto& first = summary["claims"][0];
  EXPECT_EQ(first["a"], "uniform-wilson");
  EXPECT_EQ(first["b"], "semi-uniform-wilson");
  EXPECT_EQ(first["pairs"], 8);
  EXPECT_EQ(first["nonzero_pairs"], 8);
  // All 8 differences positive: the largest W+ of 256 sign patterns, two-sided p = 2 / 256.
  EXPECT_DOUBLE_EQ(first["p_value"].get<double>(), 2.0 / 256.0);
  EXPECT_DOUBLE_EQ(first["w_plus"].get<double>(), 36.0);
  EXPECT_TRUE(first["p_exact"].get<bool>());
  // The mean difference is 34.2 - 30.5 plus the mean jitter difference, (7r + 0) % 5 against
  // (7r + 3) % 5 over r = 1..8: (2+4+1+3+0+2+4+1 - (0+2+4+1+3+0+2+4)) / 8 * 0.1 = 0.0125.
  const auto& diff = first["mean_difference"];
  EXPECT_NEAR(diff["mean"].get<double>(), 3.7 + 0.0125, 1e-6);
  EXPECT_LT(diff["low"].get<double>(), diff["mean"].get<double>());
  EXPECT_GT(diff["high"].get<double>(), diff["mean"].get<double>());
  EXPECT_GT(diff["low"].get<double>(), 3.3);  // the jitter moves a difference by 0.4 at most
  EXPECT_LT(diff["high"].get<double>(), 4.1);
  // Per condition: the mean over runs of the runs' mean seconds per trial.
  const auto& uw = summary["conditions"]["uniform-wilson"]["statistics"]["seconds_per_trial"];
  EXPECT_EQ(uw["runs"], 8);
  EXPECT_NEAR(uw["mean"].get<double>(), data.conditions[0].seconds_per_trial, 1e-9);
  EXPECT_LT(uw["low"].get<double>(), uw["mean"].get<double>());
  EXPECT_TRUE(summary["conditions"]["uniform-wilson"]["statistics"].contains("steps_per_trial"));

  const ReportFiles files = WriteReport(data, out);
  const std::string report = ReadFile(files.report);
  const auto table = report.find("## Table II");
  const auto statistics = report.find("## Statistics");
  const auto figure = report.find("## Figure");
  ASSERT_NE(statistics, std::string::npos) << report;
  EXPECT_LT(table, statistics);
  EXPECT_LT(statistics, figure);
  EXPECT_NE(
      report.find("| `uniform-wilson` | `semi-uniform-wilson` | seconds_per_trial | A > B (34.2 > "
                  "30.5 s) | 3.71 ["),
      std::string::npos)
      << report;
  EXPECT_NE(report.find("| 36 | 8 | 0.0078 | exact | reproduced (p < 0.05) |"), std::string::npos)
      << report;
  EXPECT_NE(
      report.find("| `consistent-paper` | `uniform-wilson` | seconds_per_trial | A < B (19.5 < "
                  "34.2 s) |"),
      std::string::npos);
  EXPECT_NE(report.find("not corrected for multiple comparisons"), std::string::npos);
  // The summary file carries the same claims.
  const auto written = nlohmann::json::parse(ReadFile(out / "summary" / "summary.json"));
  EXPECT_EQ(written["claims"], summary["claims"]);
  std::filesystem::remove_all(out);
}

TEST(ExperimentReportTest, ReversedTable2DataIsOpposite) {
  const auto out = TempDir("reversed");
  const std::vector<double> reversed(kPaperSeconds.rbegin(), kPaperSeconds.rend());
  const ExperimentData data = Table2Data(out, reversed, 8);
  const nlohmann::json summary = SummaryJson(data);
  EXPECT_EQ(Verdicts(summary), std::vector<std::string>(5, "opposite"));
  const std::string report = ReadFile(WriteReport(data, out).report);
  EXPECT_NE(report.find("opposite (p < 0.05)"), std::string::npos);
  EXPECT_EQ(report.find("reproduced (p"), std::string::npos);
  std::filesystem::remove_all(out);
}

TEST(ExperimentReportTest, IdenticalConditionsAreInconclusive) {
  const auto out = TempDir("identical");
  const ExperimentData data = Table2Data(out, std::vector<double>(5, 25.0), 8);
  const nlohmann::json summary = SummaryJson(data);
  // The jitter still differs between conditions, but by under 0.4 s in both directions: with 8
  // runs the signed ranks cannot reach p < 0.05 unless nearly every pair points one way.
  for (const auto& claim : summary["claims"]) {
    EXPECT_EQ(claim["verdict"], "inconclusive") << claim.dump();
    EXPECT_GE(claim["p_value"].get<double>(), 0.05);
  }
  std::filesystem::remove_all(out);

  // Truly identical runs: every difference is zero, none is left to rank, p = 1.
  const auto same = TempDir("same");
  const PresetSpec preset = MakePreset("table2");
  for (std::size_t c = 0; c < preset.conditions.size(); ++c) {
    for (std::uint32_t r = 1; r <= 6; ++r) {
      WriteRun(same, preset, c, r, 10, 12, 2, [](std::size_t, std::uint32_t run, std::uint32_t) {
        return TrialCost{10, 20.0 + run};
      });
    }
  }
  const ExperimentData identical = CollectResults(preset, 6, kSeed, same);
  const nlohmann::json s = SummaryJson(identical);
  for (const auto& claim : s["claims"]) {
    EXPECT_EQ(claim["verdict"], "inconclusive");
    EXPECT_EQ(claim["nonzero_pairs"], 0);
    EXPECT_DOUBLE_EQ(claim["p_value"].get<double>(), 1.0);
  }
  const std::string report = ReadFile(WriteReport(identical, same).report);
  EXPECT_NE(report.find("| 0 | 0 | 1.0000 | exact | inconclusive (p = 1.0000) |"),
            std::string::npos)
      << report;
  std::filesystem::remove_all(same);
}

TEST(ExperimentReportTest, RelearnClaimsUseTheTrialsAfterTheChangeAndPairByRun) {
  const auto out = TempDir("relearn");
  PresetSpec preset = MakePreset("relearn");
  // As --condition beta-0.2-0.2-0.2 ... would: beta-0.8-0.8-0.8 is not run.
  ASSERT_EQ(preset.conditions.back().name, "beta-0.8-0.8-0.8");
  preset.conditions.pop_back();
  const std::uint32_t window = preset.trials_after_change;
  // Steps after the change: default 12, beta_p = 0.8 four fewer, beta_eps = 0.8 the same,
  // beta_F = 0.8 three more; runs differ by r % 3. Before the change and in the test trials
  // after the window beta_p = 0.8 takes 1000 steps: counted, they would turn the claim around.
  const std::vector<int> shift = {0, -4, 0, 3};
  for (std::size_t c = 0; c < preset.conditions.size(); ++c) {
    for (std::uint32_t r = 1; r <= 8; ++r) {
      if (c == 1 && r == 3) continue;  // run 3 of beta-0.8-0.2-0.2 did not finish
      WriteRun(out, preset, c, r, 6 + r, window + 2, 2,
               [&](std::size_t cond, std::uint32_t run, std::uint32_t since) {
                 if (cond == 1 && (since == 0 || since > window)) return TrialCost{1000, 5.0};
                 return TrialCost{static_cast<std::uint32_t>(12 + shift[cond] + run % 3),
                                  2.0 * (12 + shift[cond] + run % 3)};
               });
    }
  }
  const ExperimentData data = CollectResults(preset, 8, kSeed, out);
  ASSERT_EQ(data.missing.size(), 1u);
  const nlohmann::json summary = SummaryJson(data);
  ASSERT_EQ(summary["claims"].size(), 4u);
  EXPECT_EQ(Verdicts(summary),
            (std::vector<std::string>{"reproduced", "no difference shown", "differs", "skipped"}));
  const auto& beta_p = summary["claims"][0];
  EXPECT_EQ(beta_p["a"], "beta-0.8-0.2-0.2");
  EXPECT_EQ(beta_p["b"], "beta-0.2-0.2-0.2");
  EXPECT_EQ(beta_p["figure"], "steps_after_change");
  EXPECT_EQ(beta_p["pairs"], 7);                                   // run 3 has no partner
  EXPECT_DOUBLE_EQ(beta_p["p_value"].get<double>(), 2.0 / 128.0);  // 7 negative differences
  EXPECT_DOUBLE_EQ(beta_p["mean_difference"]["mean"].get<double>(), -4.0);
  EXPECT_EQ(summary["claims"][1]["nonzero_pairs"], 0);
  EXPECT_EQ(summary["claims"][2]["pairs"], 8);
  EXPECT_NE(summary["claims"][3]["skipped"].get<std::string>().find("beta-0.8-0.8-0.8"),
            std::string::npos);
  // The default's runs: 12 + r % 3 for r = 1..8 is 13, 14, 12, 13, 14, 12, 13, 14: mean 13.125.
  const auto& steps = summary["conditions"]["beta-0.2-0.2-0.2"]["statistics"]["steps_after_change"];
  EXPECT_DOUBLE_EQ(steps["mean"].get<double>(), 13.125);
  EXPECT_EQ(steps["runs"], 8);
  EXPECT_GE(steps["low"].get<double>(), 12.0);
  EXPECT_LE(steps["high"].get<double>(), 14.0);
  const auto& seconds =
      summary["conditions"]["beta-0.2-0.2-0.2"]["statistics"]["seconds_after_change"];
  EXPECT_DOUBLE_EQ(seconds["mean"].get<double>(), 26.25);

  const std::string report = ReadFile(WriteReport(data, out).report);
  EXPECT_LT(report.find("## Fig. 4"), report.find("## Statistics"));
  EXPECT_NE(report.find("steps per trial after the change (trials 1..30)"), std::string::npos);
  EXPECT_NE(report.find("| `beta-0.8-0.2-0.2` | `beta-0.2-0.2-0.2` | steps_after_change | A < B | "
                        "-4.00 [-4.00, -4.00] | 0 | 7 | 0.0156 | exact | reproduced (p < 0.05) |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| no claim |"), std::string::npos);
  EXPECT_NE(report.find("differs (p < 0.05)"), std::string::npos);
  EXPECT_NE(report.find("no difference shown (p = 1.0000)"), std::string::npos);
  EXPECT_NE(report.find("Skipped `beta-0.8-0.8-0.8` vs `beta-0.2-0.2-0.2`: condition "
                        "`beta-0.8-0.8-0.8` is not in this experiment."),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("(and so the same seed)"), std::string::npos);
  std::filesystem::remove_all(out);
}

// Conditions 0 and 2 of relearn get the same records in every run, conditions 1 and 3 in run 2
// only; the rest differ everywhere. The report names exactly those pairs and runs.
TEST(ExperimentReportTest, IdenticalTrajectoriesAreNamedWithTheirRuns) {
  const auto out = TempDir("same-trajectories");
  const PresetSpec preset = MakePreset("relearn");
  ASSERT_GE(preset.conditions.size(), 4u);
  for (std::size_t c = 0; c < preset.conditions.size(); ++c) {
    for (std::uint32_t r = 1; r <= 4; ++r) {
      WriteRun(out, preset, c, r, 5, 10, 2, [](std::size_t cond, std::uint32_t run, std::uint32_t) {
        std::uint32_t steps = static_cast<std::uint32_t>(10 * cond + run);
        if (cond == 2) steps = 10 * 0 + run;              // as condition 0, every run
        if (cond == 3 && run == 2) steps = 10 * 1 + run;  // as condition 1, run 2 only
        return TrialCost{steps, 2.0 * steps};
      });
    }
  }
  const ExperimentData data = CollectResults(preset, 4, kSeed, out);
  ASSERT_TRUE(data.missing.empty()) << data.missing.front();
  const nlohmann::json found = SummaryJson(data)["identical_trajectories"];
  ASSERT_EQ(found.size(), 2u) << found.dump();
  EXPECT_EQ(found[0]["a"], preset.conditions[0].name);
  EXPECT_EQ(found[0]["b"], preset.conditions[2].name);
  EXPECT_EQ(found[0]["pairs"], 4);
  EXPECT_EQ(found[0]["runs"], (std::vector<std::uint32_t>{1, 2, 3, 4}));
  EXPECT_EQ(found[1]["a"], preset.conditions[1].name);
  EXPECT_EQ(found[1]["b"], preset.conditions[3].name);
  EXPECT_EQ(found[1]["runs"], (std::vector<std::uint32_t>{2}));

  const std::string report = ReadFile(WriteReport(data, out).report);
  EXPECT_NE(report.find("## Warning: identical trajectories"), std::string::npos) << report;
  EXPECT_NE(report.find("| `" + preset.conditions[0].name + "` | `" + preset.conditions[2].name +
                        "` | 4 | 4 | 1, 2, 3, 4 |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("the same seed"), std::string::npos);
  std::filesystem::remove_all(out);

  // Runs that differ in one trial are not identical.
  const auto other = TempDir("different-trajectories");
  for (std::size_t c = 0; c < preset.conditions.size(); ++c) {
    WriteRun(other, preset, c, 1, 5, 10, 2, [](std::size_t cond, std::uint32_t, std::uint32_t t) {
      return TrialCost{t == 3 ? static_cast<std::uint32_t>(4 + cond) : 4u, 8.0};
    });
  }
  const ExperimentData apart = CollectResults(preset, 1, kSeed, other);
  EXPECT_TRUE(SummaryJson(apart)["identical_trajectories"].empty());
  EXPECT_EQ(ReadFile(WriteReport(apart, other).report).find("identical trajectories"),
            std::string::npos);
  std::filesystem::remove_all(other);
}

// The figure's script draws every condition at its own x offset, with its own dash pattern and
// point type, and puts the legend in a strip below the panels' bottom margin.
TEST(ExperimentReportTest, FigureKeepsCoincidingCurvesAndTheLegendApart) {
  const auto out = TempDir("figure");
  const PresetSpec preset = MakePreset("relearn");
  for (std::size_t c = 0; c < preset.conditions.size(); ++c) {
    WriteRun(out, preset, c, 1, 5, 10, 2, [](std::size_t, std::uint32_t, std::uint32_t) {
      return TrialCost{4, 8.0};
    });
  }
  const ExperimentData data = CollectResults(preset, 1, kSeed, out);
  WriteReport(data, out);
  const std::string script = ReadFile(out / "plots" / "relearn-fig4.gp");
  std::set<std::string> offsets, dashes;
  std::size_t at = 0;
  while ((at = script.find("using ($1", at)) != std::string::npos) {
    const std::size_t end = script.find(')', at);
    offsets.insert(script.substr(at, end - at));
    const std::size_t dt = script.find(" dt ", at);
    dashes.insert(script.substr(dt, script.find(" pt ", dt) - dt));
    at = end;
  }
  const std::size_t n = preset.conditions.size();
  EXPECT_EQ(offsets.size(), n) << script;  // one x offset per condition (both panels reuse them)
  EXPECT_EQ(dashes.size(), n) << script;
  const std::size_t margins = script.find(" margins ");
  ASSERT_NE(margins, std::string::npos) << script;
  double left = 0, right = 0, bottom = 0;
  ASSERT_EQ(std::sscanf(script.c_str() + margins, " margins %lf,%lf,%lf", &left, &right, &bottom),
            3);
  const std::size_t key = script.find("set key at screen 0.5,");
  ASSERT_NE(key, std::string::npos) << script;
  const double key_top =
      std::stod(script.substr(key + std::string("set key at screen 0.5,").size()));
  // The x tics and label take about 70 px above the key's top edge (a 600-px-high plot area).
  EXPECT_LT(key_top + 0.08, bottom) << script;
  EXPECT_EQ(script.find("set key below"), std::string::npos);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace naoxcs::experiment
