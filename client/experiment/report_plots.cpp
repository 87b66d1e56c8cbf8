#include "client/experiment/report_plots.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>
#include <system_error>

#include "common/atomic_file.hpp"
#include "common/child_process.hpp"

namespace naoxcs::experiment {
namespace {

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
  std::ostringstream out;
  out << "trial";
  for (const ConditionData& c : data.conditions) out << "," << c.spec->name;
  out << "\n" << std::setprecision(8);
  for (const std::uint32_t x : CurveXs(data)) {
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
  const std::size_t n = data.conditions.size();
  // The legend has its own strip under both panels, so it never covers an axis label or a
  // curve: as many columns as the longest label lets fit in the width (about 7.5 px a character
  // at this font, plus the line sample), as many rows as that needs.
  constexpr int kWidth = 1400, kPlotHeight = 600, kRowHeight = 22;
  std::size_t longest = 1;
  for (const ConditionData& c : data.conditions) longest = std::max(longest, c.spec->label.size());
  const std::size_t columns = std::clamp<std::size_t>(
      static_cast<std::size_t>((kWidth - 100) / (7.5 * static_cast<double>(longest) + 90.0)), 1,
      std::max<std::size_t>(n, 1));
  const std::size_t rows = (n + columns - 1) / columns;
  const int height = kPlotHeight + kRowHeight * static_cast<int>(rows) + 20;
  const double key_top = static_cast<double>(kRowHeight * rows + 14) / height;
  const double bottom = key_top + 70.0 / height;  // the x tics and the x label above the key
  std::ostringstream s;
  s << std::setprecision(4);
  s << "set terminal pngcairo size " << kWidth << "," << height << " enhanced font 'Sans,11'\n"
    << "set output " << GnuplotQuote(png.string()) << "\n"
    << "set datafile separator ','\n"
    << "set datafile missing ''\n"
    << "set grid\n"
    << "set multiplot layout 1,2 title " << GnuplotQuote(title) << " margins 0.06,0.98," << bottom
    << "," << 1.0 - 70.0 / height << " spacing 0.07,0\n";
  bool first_panel = true;
  const auto panel = [&](const std::string& file, const std::string& caption,
                         const std::string& ylabel) {
    if (first_panel) {
      s << "set key at screen 0.5," << key_top << " center top vertical maxrows " << rows
        << " Left reverse box width 1\n";
    } else {
      s << "unset key\n";
    }
    first_panel = false;
    s << "set xlabel " << GnuplotQuote(xlabel) << "\nset ylabel " << GnuplotQuote(ylabel)
      << "\nset title " << GnuplotQuote(caption) << "\nplot ";
    for (std::size_t i = 0; i < n; ++i) {
      const double offset =
          kConditionOffset * (static_cast<double>(i) - static_cast<double>(n - 1) / 2.0);
      s << (i ? ", \\\n     " : "") << GnuplotQuote((summary / file).string())
        << " every ::1 using ($1" << (offset < 0 ? "" : "+") << offset << "):" << (i + 2)
        << " with linespoints lw 2 dt " << (i + 1) << " pt " << (i + 4) << " title "
        << GnuplotQuote(data.conditions[i].spec->label);
    }
    s << "\n";
  };
  panel(left_file, left_title, left_ylabel);
  panel(right_file, right_title, right_ylabel);
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace

std::vector<std::uint32_t> CurveXs(const ExperimentData& data) {
  std::map<std::uint32_t, bool> xs;
  for (const ConditionData& c : data.conditions) {
    for (const auto& [x, p] : c.curve) xs[x] = true;
  }
  std::vector<std::uint32_t> out;
  for (const auto& [x, unused] : xs) out.push_back(x);
  return out;
}

void WriteCurveTables(const ExperimentData& data, const std::filesystem::path& summary) {
  WriteFileAtomically(summary / "steps.csv", CurveTable(data, &CurvePoint::steps));
  WriteFileAtomically(summary / "macro_population.csv",
                      CurveTable(data, &CurvePoint::macro_population));
  WriteFileAtomically(summary / "payoff.csv", CurveTable(data, &CurvePoint::payoff));
  WriteFileAtomically(summary / "robot_seconds.csv", CurveTable(data, &CurvePoint::robot_seconds));
  WriteFileAtomically(summary / "goal_rate.csv", CurveTable(data, &CurvePoint::goal_rate));
}

PlotResult DrawFigure(const ExperimentData& data, const std::filesystem::path& summary,
                      const std::filesystem::path& plots) {
  const PresetSpec& preset = data.preset;
  const bool by_change = preset.TrainsAfterChange();
  PlotResult result;
  std::error_code ec;
  std::filesystem::create_directories(plots, ec);
  result.figure = by_change ? "fig4" : "fig3";
  result.png = plots / (preset.name + "-" + result.figure + ".png");
  const std::filesystem::path script = plots / (preset.name + "-" + result.figure + ".gp");
  const std::filesystem::path drawn = plots / ("." + result.png.filename().string() + ".drawing");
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
  result.problem = RunGnuplot(script, plots / "gnuplot.log");
  if (result.problem.empty()) WriteFileAtomically(result.png, ReadFile(drawn));
  std::filesystem::remove(drawn, ec);
  return result;
}

}  // namespace naoxcs::experiment
