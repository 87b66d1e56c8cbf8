#include "client/experiment/experiment_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <optional>
#include <sstream>
#include <system_error>

#include "client/experiment/execute_run.hpp"
#include "client/experiment/statistics.hpp"
#include "common/atomic_file.hpp"
#include "common/child_process.hpp"

namespace naoxcs::experiment {
namespace {

bool ByChange(const PresetSpec& preset) {
  return preset.trials_after_change > 0;
}

std::string Fixed(double value, int digits = 1) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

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
      const std::uint32_t x = ByChange(preset) ? row.trials_since_change : row.record.trial;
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
      if (!ByChange(preset) || x <= preset.trials_after_change) last_x = x;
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

// Runs gnuplot on `script`; returns an empty string on success, else what went wrong.
std::string RunGnuplot(const std::filesystem::path& script, const std::filesystem::path& log) {
  int status = 0;
  try {
    ChildProcess gnuplot(
        {"gnuplot", script.string()},
        {.stdout_path = log.string(), .stderr_path = log.string(), .search_path = true});
    status = gnuplot.Wait();
  } catch (const std::system_error&) {
    return "gnuplot could not be started (install gnuplot-nox)";
  }
  if (status != 0) {
    return "gnuplot failed (see " + log.string() + ")";
  }
  return "";
}

std::string GnuplotQuote(const std::string& text) {
  std::string q = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') q += '\\';
    q += ch;
  }
  return q + "\"";
}

// One data file per figure: x, then one column per condition for every panel quantity.
std::string CurveTable(const ExperimentData& data, double CurvePoint::*field) {
  std::map<std::uint32_t, bool> xs;
  for (const ConditionData& c : data.conditions) {
    for (const auto& [x, p] : c.curve) xs[x] = true;
  }
  std::ostringstream out;
  out << "trial";
  for (const ConditionData& c : data.conditions) out << "," << c.spec->name;
  out << "\n" << std::setprecision(8);
  for (const auto& [x, unused] : xs) {
    out << x;
    for (const ConditionData& c : data.conditions) {
      const auto it = c.curve.find(x);
      out << ",";
      if (it != c.curve.end()) out << it->second.*field;
    }
    out << "\n";
  }
  return out.str();
}

std::string PlotScript(const ExperimentData& data, const std::filesystem::path& summary,
                       const std::filesystem::path& png, const std::string& title,
                       const std::string& left_file, const std::string& left_title,
                       const std::string& left_ylabel, const std::string& right_file,
                       const std::string& right_title, const std::string& right_ylabel,
                       const std::string& xlabel) {
  std::ostringstream s;
  s << "set terminal pngcairo size 1400,640 enhanced font 'Sans,11'\n"
    << "set output " << GnuplotQuote(png.string()) << "\n"
    << "set datafile separator ','\n"
    << "set datafile missing ''\n"
    << "set key below box\n"
    << "set grid\n"
    << "set multiplot layout 1,2 title " << GnuplotQuote(title) << "\n";
  const auto panel = [&](const std::string& file, const std::string& caption,
                         const std::string& ylabel) {
    s << "set xlabel " << GnuplotQuote(xlabel) << "\nset ylabel " << GnuplotQuote(ylabel)
      << "\nset title " << GnuplotQuote(caption) << "\nplot ";
    for (std::size_t i = 0; i < data.conditions.size(); ++i) {
      s << (i ? ", \\\n     " : "") << GnuplotQuote((summary / file).string())
        << " every ::1 using 1:" << (i + 2) << " with linespoints lw 2 pt " << (i + 4) << " title "
        << GnuplotQuote(data.conditions[i].spec->label);
    }
    s << "\n";
  };
  panel(left_file, left_title, left_ylabel);
  panel(right_file, right_title, right_ylabel);
  s << "unset multiplot\n";
  return s.str();
}

// ---- Statistics over runs: intervals per condition, the paper's claims as paired tests ----

constexpr double kLevel = 0.95;
constexpr std::uint32_t kResamples = 10000;
constexpr double kAlpha = 0.05;

/// A figure computed per run, over which the intervals and tests are taken.
struct RunFigure {
  std::string key;            ///< JSON name
  std::string label;          ///< report column
  bool after_change = false;  ///< only trials 1..trials_after_change after the change, else all
  bool seconds = false;       ///< robot seconds, else steps
};

std::vector<RunFigure> RunFigures(const PresetSpec& preset) {
  if (ByChange(preset)) {
    const std::string span = "trials 1.." + std::to_string(preset.trials_after_change);
    return {
        {"steps_after_change", "steps per trial after the change (" + span + ")", true, false},
        {"seconds_after_change", "robot s per trial after the change (" + span + ")", true, true}};
  }
  return {{"seconds_per_trial", "robot s per trial (all trials)", false, true},
          {"steps_per_trial", "steps per trial (all trials)", false, false}};
}

// The figure of one run; none when the run has no trial it covers (no change, say).
std::optional<double> RunValue(const RunData& run, const RunFigure& figure,
                               const PresetSpec& preset) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const TrialRow& row : run.trials) {
    if (figure.after_change &&
        (row.trials_since_change == 0 || row.trials_since_change > preset.trials_after_change)) {
      continue;
    }
    sum += figure.seconds ? row.record.robot_seconds : static_cast<double>(row.record.steps);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

// Run number -> figure, for the runs that have one.
std::map<std::uint32_t, double> RunValues(const ConditionData& c, const RunFigure& figure,
                                          const PresetSpec& preset) {
  std::map<std::uint32_t, double> values;
  for (const RunData& run : c.runs) {
    if (const auto v = RunValue(run, figure, preset)) values[run.run] = *v;
  }
  return values;
}

/// What the paper says of condition a against condition b.
enum class Claimed { kHigher, kLower, kNothing };

struct Claim {
  std::string a;
  std::string b;
  std::size_t figure = 0;  ///< index into RunFigures()
  Claimed claimed = Claimed::kNothing;
};

// The paper's orderings. Table II, seconds per trial, in the paper's order 34.2 > 30.5 > 24.4 >
// 20.2 > 19.5, adjacent pairs and the two ends; Fig. 4, steps after the change: beta_p = 0.8
// beats the default 0.2, and the other rates are compared with the default without a claim.
std::vector<Claim> PaperClaims(const PresetSpec& preset) {
  if (preset.name == "table2") {
    return {{"uniform-wilson", "semi-uniform-wilson", 0, Claimed::kHigher},
            {"semi-uniform-wilson", "semi-uniform-paper", 0, Claimed::kHigher},
            {"semi-uniform-paper", "consistent-wilson", 0, Claimed::kHigher},
            {"consistent-wilson", "consistent-paper", 0, Claimed::kHigher},
            {"consistent-paper", "uniform-wilson", 0, Claimed::kLower}};
  }
  if (preset.name == "relearn") {
    return {{"beta-0.8-0.2-0.2", "beta-0.2-0.2-0.2", 0, Claimed::kLower},
            {"beta-0.2-0.8-0.2", "beta-0.2-0.2-0.2", 0, Claimed::kNothing},
            {"beta-0.2-0.2-0.8", "beta-0.2-0.2-0.2", 0, Claimed::kNothing},
            {"beta-0.8-0.8-0.8", "beta-0.2-0.2-0.2", 0, Claimed::kNothing}};
  }
  return {};
}

struct ClaimResult {
  Claim claim;
  std::string skipped;  ///< why the claim was not tested; empty when it was
  PairedTest test;
  std::string verdict;       ///< "reproduced", "opposite", "inconclusive", "differs", ...
  std::string verdict_text;  ///< the verdict with its p-value, as report.md shows it
};

struct ReportStatistics {
  std::vector<RunFigure> figures;
  /// Parallel to ExperimentData::conditions, then to figures; none without runs.
  std::vector<std::vector<std::optional<Interval>>> intervals;
  std::vector<ClaimResult> claims;
};

std::string PValue(double p) {
  if (p < 0.0001) return "< 0.0001";
  return Fixed(p, 4);
}

// -1, 0 or +1.
int Sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

void Judge(ClaimResult& r) {
  const PairedTest& t = r.test;
  const bool significant = t.p_value < kAlpha;
  const std::string p = "p = " + PValue(t.p_value);
  if (r.claim.claimed == Claimed::kNothing) {
    r.verdict = significant ? "differs" : "no difference shown";
    r.verdict_text = significant ? "differs (p < 0.05)" : "no difference shown (" + p + ")";
    return;
  }
  // The test's own direction (W+ against its mean without a difference) must agree with the sign
  // of the mean difference the report shows.
  const int ranks = Sign(t.statistic - t.expected_statistic);
  if (!significant || ranks == 0 || ranks != Sign(t.mean_difference)) {
    r.verdict = "inconclusive";
    r.verdict_text = "inconclusive (" + p +
                     (significant ? "; the ranks and the mean difference disagree)" : ")");
    return;
  }
  const int claimed = r.claim.claimed == Claimed::kHigher ? 1 : -1;
  r.verdict = ranks == claimed ? "reproduced" : "opposite";
  r.verdict_text = r.verdict + " (p < 0.05)";
}

const ConditionData* FindCondition(const ExperimentData& data, const std::string& name) {
  for (const ConditionData& c : data.conditions) {
    if (c.spec->name == name) return &c;
  }
  return nullptr;
}

ClaimResult TestClaim(const ExperimentData& data, const std::vector<RunFigure>& figures,
                      const Claim& claim) {
  ClaimResult r;
  r.claim = claim;
  const ConditionData* a = FindCondition(data, claim.a);
  const ConditionData* b = FindCondition(data, claim.b);
  if (a == nullptr || b == nullptr) {
    r.skipped = "condition `" + (a == nullptr ? claim.a : claim.b) + "` is not in this experiment";
    return r;
  }
  const auto va = RunValues(*a, figures[claim.figure], data.preset);
  const auto vb = RunValues(*b, figures[claim.figure], data.preset);
  std::vector<double> xa, xb;
  for (const auto& [run, value] : va) {
    const auto it = vb.find(run);
    if (it == vb.end()) continue;
    xa.push_back(value);
    xb.push_back(it->second);
  }
  if (xa.empty()) {
    r.skipped = "no run number is complete in both conditions";
    return r;
  }
  r.test = WilcoxonSignedRank(xa, xb);
  Judge(r);
  return r;
}

ReportStatistics ComputeStatistics(const ExperimentData& data) {
  ReportStatistics s;
  s.figures = RunFigures(data.preset);
  for (const ConditionData& c : data.conditions) {
    std::vector<std::optional<Interval>> row;
    for (const RunFigure& figure : s.figures) {
      std::vector<double> values;
      for (const auto& [run, v] : RunValues(c, figure, data.preset)) values.push_back(v);
      row.push_back(values.empty() ? std::nullopt
                                   : std::optional(BootstrapMean(values, kLevel, kResamples)));
    }
    s.intervals.push_back(std::move(row));
  }
  for (const Claim& claim : PaperClaims(data.preset)) {
    s.claims.push_back(TestClaim(data, s.figures, claim));
  }
  return s;
}

std::string ClaimedText(Claimed claimed) {
  switch (claimed) {
    case Claimed::kHigher:
      return "A > B";
    case Claimed::kLower:
      return "A < B";
    case Claimed::kNothing:
      break;
  }
  return "no claim";
}

std::string ClaimedKey(Claimed claimed) {
  switch (claimed) {
    case Claimed::kHigher:
      return "higher";
    case Claimed::kLower:
      return "lower";
    case Claimed::kNothing:
      break;
  }
  return "none";
}

// The claimed order, with the paper's Table II values when the claim is about them.
std::string PaperText(const ExperimentData& data, const std::vector<RunFigure>& figures,
                      const Claim& claim) {
  std::string text = ClaimedText(claim.claimed);
  const ConditionData* a = FindCondition(data, claim.a);
  const ConditionData* b = FindCondition(data, claim.b);
  const RunFigure& figure = figures[claim.figure];
  if (claim.claimed != Claimed::kNothing && figure.seconds && !figure.after_change &&
      a != nullptr && b != nullptr && a->spec->paper_seconds && b->spec->paper_seconds) {
    text += " (" + Fixed(*a->spec->paper_seconds) +
            (claim.claimed == Claimed::kHigher ? " > " : " < ") + Fixed(*b->spec->paper_seconds) +
            " s)";
  }
  return text;
}

std::string IntervalText(const Interval& i, int digits) {
  return Fixed(i.mean, digits) + " [" + Fixed(i.low, digits) + ", " + Fixed(i.high, digits) + "]";
}

nlohmann::json IntervalJson(const Interval& i) {
  return {{"mean", i.mean}, {"low", i.low}, {"high", i.high}, {"runs", i.n}};
}

nlohmann::json ClaimJson(const ClaimResult& r, const std::vector<RunFigure>& figures) {
  nlohmann::json j = {{"a", r.claim.a},
                      {"b", r.claim.b},
                      {"figure", figures[r.claim.figure].key},
                      {"paper_claims_a_is", ClaimedKey(r.claim.claimed)}};
  if (!r.skipped.empty()) {
    j["verdict"] = "skipped";
    j["skipped"] = r.skipped;
    return j;
  }
  const PairedTest& t = r.test;
  j["pairs"] = t.n;
  j["nonzero_pairs"] = t.nonzero;
  j["mean_difference"] = IntervalJson(t.difference);
  j["median_difference"] = t.median_difference;
  j["w_plus"] = t.statistic;
  j["w_plus_expected"] = t.expected_statistic;
  j["p_value"] = t.p_value;
  j["p_exact"] = t.exact;
  j["verdict"] = r.verdict;
  j["verdict_text"] = r.verdict_text;
  return j;
}

// Per condition "statistics" (figure -> interval), the test's settings and the "claims" array.
void AddStatisticsJson(nlohmann::json& j, const ExperimentData& data, const ReportStatistics& s) {
  j["statistics"] = {{"interval", "percentile bootstrap over runs"},
                     {"level", kLevel},
                     {"resamples", kResamples},
                     {"test", "two-sided Wilcoxon signed-rank, paired by run number"},
                     {"alpha", kAlpha},
                     {"paired_seeds", data.preset.paired_seeds},
                     {"corrected_for_multiple_comparisons", false}};
  for (std::size_t c = 0; c < data.conditions.size(); ++c) {
    nlohmann::json per = nlohmann::json::object();
    for (std::size_t f = 0; f < s.figures.size(); ++f) {
      const auto& i = s.intervals[c][f];
      per[s.figures[f].key] = i ? IntervalJson(*i) : nlohmann::json(nullptr);
    }
    j["conditions"][data.conditions[c].spec->name]["statistics"] = per;
  }
  j["claims"] = nlohmann::json::array();
  for (const ClaimResult& r : s.claims) j["claims"].push_back(ClaimJson(r, s.figures));
}

// The "## Statistics" section of report.md.
std::string StatisticsSection(const ExperimentData& data, const ReportStatistics& s) {
  std::ostringstream md;
  md << "## Statistics\n\n"
     << "Each run gives one figure per column; the table shows the mean over runs with its "
     << Fixed(100.0 * kLevel, 0) << "% percentile bootstrap interval (" << kResamples
     << " resamples of the runs).\n\n| Condition | runs";
  for (const RunFigure& f : s.figures) md << " | " << f.label;
  md << " |\n|---|---";
  for (std::size_t i = 0; i < s.figures.size(); ++i) md << "|---";
  md << "|\n";
  for (std::size_t c = 0; c < data.conditions.size(); ++c) {
    const auto& row = s.intervals[c];
    md << "| " << data.conditions[c].spec->label << " (`" << data.conditions[c].spec->name
       << "`) | " << (row.empty() || !row[0] ? std::size_t{0} : row[0]->n);
    for (const auto& i : row) md << " | " << (i ? IntervalText(*i, 2) : std::string("-"));
    md << " |\n";
  }
  if (s.claims.empty()) return md.str() + "\n";
  md << "\n### The paper's claims, run against run\n\n"
     << "| A | B | per-run figure | paper | mean A - B [95% interval] | W+ | n | p | p from | "
        "verdict |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> skipped;
  std::size_t tested = 0;
  for (const ClaimResult& r : s.claims) {
    if (!r.skipped.empty()) {
      skipped.push_back("`" + r.claim.a + "` vs `" + r.claim.b + "`: " + r.skipped);
      continue;
    }
    ++tested;
    const PairedTest& t = r.test;
    const bool whole = t.statistic == std::floor(t.statistic);
    md << "| `" << r.claim.a << "` | `" << r.claim.b << "` | " << s.figures[r.claim.figure].key
       << " | " << PaperText(data, s.figures, r.claim) << " | " << IntervalText(t.difference, 2)
       << " | " << Fixed(t.statistic, whole ? 0 : 1) << " | " << t.nonzero << " | "
       << PValue(t.p_value) << " | " << (t.exact ? "exact" : "normal") << " | " << r.verdict_text
       << " |\n";
  }
  md << "\n";
  for (const std::string& line : skipped) md << "Skipped " << line << ".\n";
  if (!skipped.empty()) md << "\n";
  md << "Each claim is a two-sided Wilcoxon signed-rank test on the differences A - B of the "
        "runs with the same number in both conditions"
     << (data.preset.paired_seeds ? " (and so the same seed)"
                                  : " (this preset does not pair its seeds, so the pairs share "
                                    "only their number)")
     << ": zero differences are dropped (Wilcoxon's method) and n counts the others; p is exact "
        "up to 30 of them, else from the normal approximation with tie and continuity "
        "corrections. A claim is reproduced or opposite when p < "
     << Fixed(kAlpha, 2) << " in the paper's direction or against it; the " << tested
     << " p-values are not corrected for multiple comparisons.\n\n";
  return md.str();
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
  return j;
}

}  // namespace

nlohmann::json SummaryJson(const ExperimentData& data) {
  return SummaryJsonWith(data, ComputeStatistics(data));
}

ReportFiles WriteReport(const ExperimentData& data, const std::filesystem::path& out) {
  ReportFiles files;
  const PresetSpec& preset = data.preset;
  const bool by_change = ByChange(preset);
  const std::filesystem::path summary = out / "summary";
  const std::filesystem::path plots = out / "plots";
  WriteFileAtomically(summary / "steps.csv", CurveTable(data, &CurvePoint::steps));
  WriteFileAtomically(summary / "macro_population.csv",
                      CurveTable(data, &CurvePoint::macro_population));
  WriteFileAtomically(summary / "payoff.csv", CurveTable(data, &CurvePoint::payoff));
  WriteFileAtomically(summary / "robot_seconds.csv", CurveTable(data, &CurvePoint::robot_seconds));
  WriteFileAtomically(summary / "goal_rate.csv", CurveTable(data, &CurvePoint::goal_rate));
  const ReportStatistics statistics = ComputeStatistics(data);
  WriteFileAtomically(summary / "summary.json", SummaryJsonWith(data, statistics).dump(2) + "\n");

  std::error_code ec;
  std::filesystem::create_directories(plots, ec);
  const std::string fig = by_change ? "fig4" : "fig3";
  const std::filesystem::path png = plots / (preset.name + "-" + fig + ".png");
  const std::filesystem::path script = plots / (preset.name + "-" + fig + ".gp");
  // gnuplot draws into a scratch file; only a whole plot reaches `png` (atomically, fsynced), so
  // a full disk or a failed gnuplot never leaves a truncated PNG behind.
  const std::filesystem::path drawn = plots / ("." + png.filename().string() + ".drawing");
  const std::string xlabel = by_change ? "trials after the environment change" : "trials";
  const std::string text =
      by_change
          ? PlotScript(data, summary, drawn,
                       "Relearning with different learning rates {/Symbol b}({/Symbol b}_p, "
                       "{/Symbol b}_{/Symbol e}, {/Symbol b}_F)",
                       "steps.csv", "(a) Average steps in each trial", "steps", "payoff.csv",
                       "(b) Average payoff in each trial", "payoff", xlabel)
          : PlotScript(data, summary, drawn,
                       "Different action selections and explore/exploit frameworks", "steps.csv",
                       "(a) Average steps in each trial", "steps", "macro_population.csv",
                       "(b) Average population size in each trial", "macro-classifiers", xlabel);
  WriteFileAtomically(script, text);
  files.plot_problem = RunGnuplot(script, plots / "gnuplot.log");
  if (files.plot_problem.empty()) {
    WriteFileAtomically(png, ReadFile(drawn));
    files.plots.push_back(png);
  }
  std::filesystem::remove(drawn, ec);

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
      md << "| " << c.spec->label << " | " << c.runs.size() << " | " << Fixed(c.seconds_per_trial)
         << " | " << Fixed(c.seconds_with_reset_per_trial) << " | "
         << (c.spec->paper_seconds ? Fixed(*c.spec->paper_seconds) : "-") << " | "
         << (c.spec->paper_seconds ? Fixed(c.seconds_per_trial / *c.spec->paper_seconds, 2) : "-")
         << " | " << Fixed(c.steps_per_trial, 2) << " | " << Fixed(100.0 * c.test_goal_rate, 0)
         << "% | " << Fixed(c.test_steps, 2) << " | " << Fixed(c.change_trial, 1) << " | "
         << c.changes_requested_by_robot << "/" << c.runs.size() << " |\n";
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
      md << "| " << c.spec->label << " | " << c.runs.size() << " | " << Fixed(c.change_trial)
         << " | " << Fixed(n ? steps / static_cast<double>(n) : 0.0, 2) << " | "
         << Fixed(n ? payoff / static_cast<double>(n) : 0.0, 0) << " | " << converged.size() << "/"
         << c.runs.size() << " | " << (converged.empty() ? "-" : Fixed(Median(converged), 1))
         << " | " << c.curve_settles << " ("
         << Fixed(c.curve.empty() ? 0.0 : c.curve.at(c.curve_settles).steps, 2) << " steps) | "
         << Fixed(100.0 * c.test_goal_rate, 0) << "% | " << c.changes_requested_by_robot << "/"
         << c.runs.size() << " |\n";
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
  md << StatisticsSection(data, statistics);
  md << "## Figure\n\n";
  if (files.plot_problem.empty()) {
    md << "![" << fig << "](plots/" << png.filename().string() << ")\n\n";
  } else {
    md << "No plot: " << files.plot_problem << ". The averaged curves are in `summary/`.\n\n";
  }
  md << "## Averaged curves\n\n| " << (by_change ? "trial after change" : "trial");
  for (const ConditionData& c : data.conditions) md << " | " << c.spec->name << " steps";
  md << " |\n|---";
  for (std::size_t i = 0; i < data.conditions.size(); ++i) md << "|---";
  md << "|\n";
  std::map<std::uint32_t, bool> xs;
  for (const ConditionData& c : data.conditions) {
    for (const auto& [x, p] : c.curve) xs[x] = true;
  }
  for (const auto& [x, unused] : xs) {
    md << "| " << x;
    for (const ConditionData& c : data.conditions) {
      const auto it = c.curve.find(x);
      md << " | " << (it == c.curve.end() ? std::string("-") : Fixed(it->second.steps, 2));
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
