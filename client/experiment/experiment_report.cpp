#include "client/experiment/experiment_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <optional>
#include <sstream>
#include <system_error>

#include "client/experiment/execute_run.hpp"
#include "client/experiment/report_checks.hpp"
#include "client/experiment/report_plots.hpp"
#include "client/experiment/report_statistics.hpp"
#include "client/experiment/report_text.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::experiment {
namespace {

double Median(std::vector<std::uint32_t> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::uint32_t ConvergenceTrial(const std::vector<TrialRow>& trials) {
  std::uint32_t first = 0;
  for (const TrialRow& row : trials) {
    if (row.trials_since_change == 0) continue;
    if (row.record.outcome == controller::TrialOutcome::kGoal) {
      if (first == 0) first = row.trials_since_change;
    } else {
      first = 0;
    }
  }
  return first;
}

void Summarize(ConditionData& c, const PresetSpec& preset) {
  std::map<std::uint32_t, std::vector<const TrialRow*>> by_x;
  double seconds = 0.0, resets = 0.0, steps = 0.0, test_goals = 0.0, test_steps = 0.0, change = 0.0;
  std::size_t trials = 0, tests = 0, changed_runs = 0;
  for (const RunData& run : c.runs) {
    for (const TrialRow& row : run.trials) {
      const std::uint32_t x =
          preset.TrainsAfterChange() ? row.trials_since_change : row.record.trial;
      if (x > 0) by_x[x].push_back(&row);
      seconds += row.record.robot_seconds;
      resets += row.record.reset_seconds;
      steps += row.record.steps;
      ++trials;
      if (row.record.kind == controller::TrialKind::kTest) {
        ++tests;
        test_steps += row.record.steps;
        if (row.record.outcome == controller::TrialOutcome::kGoal) test_goals += 1.0;
      }
    }
    const auto& ch = run.info["change"];
    if (ch.value("after_trial", -1) >= 0) {
      change += ch.value("after_trial", 0);
      ++changed_runs;
    }
    if (ch.value("requested_by_robot", false)) ++c.changes_requested_by_robot;
    c.convergence.push_back(ConvergenceTrial(run.trials));
  }
  for (const auto& [x, rows] : by_x) {
    CurvePoint p;
    p.runs = rows.size();
    for (const TrialRow* row : rows) {
      p.steps += row->record.steps;
      p.macro_population += row->record.macro_population;
      p.payoff += row->record.payoff;
      p.robot_seconds += row->record.robot_seconds;
      p.goal_rate += row->record.outcome == controller::TrialOutcome::kGoal ? 1.0 : 0.0;
    }
    const double n = static_cast<double>(rows.size());
    p.steps /= n;
    p.macro_population /= n;
    p.payoff /= n;
    p.robot_seconds /= n;
    p.goal_rate /= n;
    c.curve[x] = p;
  }
  {
    std::uint32_t last_x = 0;
    for (const auto& [x, p] : c.curve) {
      if (!preset.TrainsAfterChange() || x <= preset.trials_after_change) last_x = x;
    }
    if (last_x > 0) {
      const double final_steps = c.curve.at(last_x).steps;
      c.curve_settles = last_x;
      for (auto it = c.curve.rbegin(); it != c.curve.rend(); ++it) {
        if (it->first > last_x) continue;
        if (std::abs(it->second.steps - final_steps) > 0.25) break;
        c.curve_settles = it->first;
      }
    }
  }
  if (trials > 0) {
    c.seconds_per_trial = seconds / static_cast<double>(trials);
    c.seconds_with_reset_per_trial = (seconds + resets) / static_cast<double>(trials);
    c.steps_per_trial = steps / static_cast<double>(trials);
  }
  if (tests > 0) {
    c.test_goal_rate = test_goals / static_cast<double>(tests);
    c.test_steps = test_steps / static_cast<double>(tests);
  }
  if (changed_runs > 0) c.change_trial = change / static_cast<double>(changed_runs);
}

}  // namespace

ExperimentData CollectResults(const PresetSpec& preset, std::uint32_t runs, std::uint64_t seed,
                              const std::filesystem::path& out) {
  ExperimentData data;
  data.preset = preset;
  data.runs_planned = runs;
  data.seed = seed;
  data.conditions.resize(preset.conditions.size());
  for (std::size_t i = 0; i < preset.conditions.size(); ++i) {
    ConditionData& c = data.conditions[i];
    c.spec = &data.preset.conditions[i];
    for (std::uint32_t r = 1; r <= runs; ++r) {
      const std::filesystem::path dir = RunFolder(out, c.spec->name, r);
      const std::string name = c.spec->name + " run " + std::to_string(r);
      std::error_code ec;
      if (!std::filesystem::exists(dir / "run.json", ec)) {
        data.missing.push_back(name + ": not finished (no " + (dir / "run.json").string() + ")");
        continue;
      }
      try {
        RunData run;
        run.run = r;
        run.info = nlohmann::json::parse(ReadFile(dir / "run.json"));
        if (run.info.value("status", "") != "complete") throw std::runtime_error("not complete");
        if (run.info.value("seed", std::uint64_t{0}) !=
            ConditionRunSeed(preset, seed, c.spec->name, r)) {
          throw std::runtime_error("it was run with another --seed");
        }
        run.trials = ParseTrialsCsv(ReadFile(dir / "trials.csv"), (dir / "trials.csv").string());
        c.runs.push_back(std::move(run));
      } catch (const std::exception& e) {
        data.missing.push_back(name + ": " + e.what());
      }
    }
    Summarize(c, preset);
  }
  return data;
}

namespace {

nlohmann::json SummaryJsonWith(const ExperimentData& data, const ReportStatistics& s) {
  nlohmann::json j = {{"preset", data.preset.name},
                      {"runs_planned", data.runs_planned},
                      {"seed", data.seed},
                      {"missing_runs", data.missing}};
  for (const ConditionData& c : data.conditions) {
    nlohmann::json cj = {{"label", c.spec->label},
                         {"runs", c.runs.size()},
                         {"seconds_per_trial", c.seconds_per_trial},
                         {"seconds_with_reset_per_trial", c.seconds_with_reset_per_trial},
                         {"steps_per_trial", c.steps_per_trial},
                         {"test_goal_rate", c.test_goal_rate},
                         {"test_steps", c.test_steps},
                         {"change_after_trial_mean", c.change_trial},
                         {"changes_requested_by_robot", c.changes_requested_by_robot},
                         {"convergence_trials", c.convergence},
                         {"curve_settles_at", c.curve_settles}};
    if (c.spec->paper_seconds) cj["paper_seconds_per_trial"] = *c.spec->paper_seconds;
    j["conditions"][c.spec->name] = cj;
  }
  AddStatisticsJson(j, data, s);
  j["identical_trajectories"] = IdenticalTrajectoriesJson(FindIdenticalTrajectories(data));
  return j;
}

}  // namespace

nlohmann::json SummaryJson(const ExperimentData& data) {
  return SummaryJsonWith(data, ComputeStatistics(data));
}

ReportFiles WriteReport(const ExperimentData& data, const std::filesystem::path& out) {
  ReportFiles files;
  const PresetSpec& preset = data.preset;
  const bool by_change = preset.TrainsAfterChange();
  const std::filesystem::path summary = out / "summary";
  WriteCurveTables(data, summary);
  const ReportStatistics statistics = ComputeStatistics(data);
  WriteFileAtomically(summary / "summary.json", SummaryJsonWith(data, statistics).dump(2) + "\n");
  const PlotResult plot = DrawFigure(data, summary, out / "plots");
  files.plot_problem = plot.problem;
  if (plot.problem.empty()) files.plots.push_back(plot.png);

  std::ostringstream md;
  md << "# naoxcs experiment `" << preset.name << "`\n\n"
     << preset.description << ".\n\n"
     << "- runs per condition: " << data.runs_planned << ", base seed " << data.seed << "\n"
     << "- task: scenario `" << preset.initial_scenario
     << "`; change: " << preset.change_description << "\n";
  if (by_change) {
    md << "- trials: until the robot asks for the change (at most "
       << preset.trials_before_change_max << "), then " << preset.trials_after_change
       << " after it, then " << preset.test_trials << " test trials\n";
  } else {
    md << "- trials: " << preset.training_trials << " explore/exploit trials and "
       << preset.test_trials << " test trials\n";
  }
  md << "- robot seconds come from the simulated robot clock (frame stamps): 2 s per 0.1 rad "
        "move plus one frame period\n\n";
  if (!data.missing.empty()) {
    md << "**Runs that did not finish** (not counted below):\n\n";
    for (const std::string& m : data.missing) md << "- " << m << "\n";
    md << "\n";
  }
  md << "The paper: " << preset.paper_reference << "\n\n";
  if (!by_change) {
    md << "## Table II: average time spent in one trial\n\n"
       << "| Condition | runs | ours (robot s) | ours with the reset (robot s) | paper (s) | "
          "ours / paper | steps per trial | test trials at goal | test steps | change after trial "
          "| asked by robot (else forced) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ConditionData& c : data.conditions) {
      md << "| " << c.spec->label << " | " << c.runs.size() << " | "
         << FixedDigits(c.seconds_per_trial) << " | " << FixedDigits(c.seconds_with_reset_per_trial)
         << " | " << (c.spec->paper_seconds ? FixedDigits(*c.spec->paper_seconds) : "-") << " | "
         << (c.spec->paper_seconds ? FixedDigits(c.seconds_per_trial / *c.spec->paper_seconds, 2)
                                   : "-")
         << " | " << FixedDigits(c.steps_per_trial, 2) << " | "
         << FixedDigits(100.0 * c.test_goal_rate, 0) << "% | " << FixedDigits(c.test_steps, 2)
         << " | " << FixedDigits(c.change_trial, 1) << " | " << c.changes_requested_by_robot << "/"
         << c.runs.size() << " |\n";
    }
    md << "\n";
  } else {
    md << "## Fig. 4: relearning after the change\n\n"
       << "| Learning rates | runs | change after trial | mean steps after change | mean payoff "
          "after change | converged runs | median convergence trial | mean curve settles at | "
          "test trials at goal | asked by robot (else forced) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ConditionData& c : data.conditions) {
      double steps = 0.0, payoff = 0.0;
      std::size_t n = 0;
      for (const auto& [x, p] : c.curve) {
        if (x > preset.trials_after_change) continue;
        steps += p.steps;
        payoff += p.payoff;
        ++n;
      }
      std::vector<std::uint32_t> converged;
      for (std::uint32_t t : c.convergence) {
        if (t > 0) converged.push_back(t);
      }
      md << "| " << c.spec->label << " | " << c.runs.size() << " | " << FixedDigits(c.change_trial)
         << " | " << FixedDigits(n ? steps / static_cast<double>(n) : 0.0, 2) << " | "
         << FixedDigits(n ? payoff / static_cast<double>(n) : 0.0, 0) << " | " << converged.size()
         << "/" << c.runs.size() << " | "
         << (converged.empty() ? "-" : FixedDigits(Median(converged), 1)) << " | "
         << c.curve_settles << " ("
         << FixedDigits(c.curve.empty() ? 0.0 : c.curve.at(c.curve_settles).steps, 2)
         << " steps) | " << FixedDigits(100.0 * c.test_goal_rate, 0) << "% | "
         << c.changes_requested_by_robot << "/" << c.runs.size() << " |\n";
    }
    md << "\nA forced change (the robot had not learned by trial "
       << preset.trials_before_change_max
       << ") starts relearning with the condition's rates as well.\n";
    md << "\nThe convergence trial of a run is the first trial after the change from which every "
          "trial, test trials included, reached the goal; the mean curve settles where the "
          "averaged steps stay within 0.25 of their value at the last training trial. The paper "
          "reports convergence around "
          "the 15th trial for beta_p = 0.8.\n\n";
  }
  md << IdenticalTrajectoriesSection(data, FindIdenticalTrajectories(data));
  md << StatisticsSection(data, statistics);
  md << "## Figure\n\n";
  if (files.plot_problem.empty()) {
    md << "![" << plot.figure << "](plots/" << plot.png.filename().string() << ")\n\n"
       << "Each condition has its own colour, dash pattern and point type, and its points are "
          "drawn "
       << FixedDigits(kConditionOffset, 2)
       << " trial apart from the next condition's, so that curves which coincide stay visible; "
          "the tables below have the exact values.\n\n";
  } else {
    md << "No plot: " << files.plot_problem << ". The averaged curves are in `summary/`.\n\n";
  }
  md << "## Averaged curves\n\n| " << (by_change ? "trial after change" : "trial");
  for (const ConditionData& c : data.conditions) md << " | " << c.spec->name << " steps";
  md << " |\n|---";
  for (std::size_t i = 0; i < data.conditions.size(); ++i) md << "|---";
  md << "|\n";
  for (const std::uint32_t x : CurveXs(data)) {
    md << "| " << x;
    for (const ConditionData& c : data.conditions) {
      const auto it = c.curve.find(x);
      md << " | " << (it == c.curve.end() ? std::string("-") : FixedDigits(it->second.steps, 2));
    }
    md << " |\n";
  }
  md << "\nPer-run files: `<condition>/run-NN/` holds trials.csv, steps.csv, population.xcs (the "
        "final population, loadable), population.txt (printed like the paper's Table III) and "
        "run.json (parameters and seed).\n";
  files.report = out / "report.md";
  WriteFileAtomically(files.report, md.str());
  return files;
}

}  // namespace naoxcs::experiment
