#include "client/xcs/tools/xcs_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "client/xcs/learning_curve.hpp"
#include "client/xcs/maze.hpp"
#include "client/xcs/multiplexer.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/population_printer.hpp"
#include "client/xcs/xcs.hpp"
#include "common/atomic_file.hpp"
#include "common/log.hpp"

namespace naoxcs::xcs {

namespace {

using Clock = std::chrono::steady_clock;

// The problem's inputs come from a generator of their own so that changing a learning parameter
// does not change the sequence of problems.
constexpr std::uint64_t kProblemSeedMix = 0x9e3779b97f4a7c15ULL;

void AddRunOptions(CLI::App& sub, CommandOptions& o) {
  sub.add_option("--problems", o.problems, "explore problems, each followed by an exploit problem")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--seed", o.seed, "seed of the run")->capture_default_str();
  sub.add_option("--preset", o.preset,
                 "parameter preset: butz-wilson, wilson-woods2, nao-paper, mux20, mux37 (default: "
                 "butz-wilson with N sized for the problem; for mazes without action-set "
                 "subsumption, with Specify and mu = 0.01)");
  sub.add_option("--set", o.set, "override a parameter, key=value (repeatable), e.g. beta_p=0.8")
      ->take_all();
  sub.add_option("--csv", o.csv, "write the learning curve to this CSV file");
  sub.add_option("--summary-json", o.summary_json, "write the final figures to this JSON file");
  sub.add_option("--save", o.save, "save the final population to this file");
  sub.add_option("--load", o.load, "start from a saved population (its parameters, then --set)");
  sub.add_option("--window", o.window, "exploit problems per curve point")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--explore", o.explore, "explore action selection")
      ->check(CLI::IsMember({"random", "semi-uniform"}))
      ->capture_default_str();
  sub.add_option("--exploit", o.exploit,
                 "maze exploit problems: frozen (no change at all), update (reinforcement, no "
                 "GA) or learn (GA too); default frozen for mux (always), update for maze")
      ->check(CLI::IsMember({"frozen", "update", "learn"}));
  sub.add_option("--progress", o.progress_seconds, "seconds between progress lines, 0 for none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

Parameters BuildParameters(const CommandOptions& o, int default_n, bool multi_step) {
  Parameters parameters = !o.preset.empty() ? Preset(o.preset)
                          : multi_step      ? MultiStepDefaults()
                                            : Preset("butz-wilson");
  if (o.preset.empty()) {
    parameters.population_size = default_n;
  }
  for (const std::string& item : o.set) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--set expects key=value, got \"" + item + "\"");
    }
    SetParameter(parameters, item.substr(0, eq), item.substr(eq + 1));
  }
  parameters.Validate();
  return parameters;
}

int DefaultMuxN(int bits) {
  static const std::map<int, int> kSizes = {{3, 200},   {6, 400},   {11, 800},
                                            {20, 2000}, {37, 5000}, {70, 20000}};
  const auto it = kSizes.find(bits);
  return it != kSizes.end() ? it->second : 20000;
}

int RunLearning(const CommandOptions& o) {
  std::optional<Multiplexer> mux;
  std::optional<Maze> maze;
  std::size_t input_length = 0;
  int actions = 0;
  int default_n = 0;
  if (o.command == "mux") {
    mux.emplace(static_cast<std::size_t>(o.bits));
    input_length = mux->bits();
    actions = 2;
    default_n = DefaultMuxN(o.bits);
  } else {
    maze.emplace(Maze::FromFile(o.map, o.cell_bits));
    input_length = maze->input_length();
    actions = Maze::kActionCount;
    // Woods maps (3 bits per cell) as Wilson 1995; the 2-bit mazes with 2500: at 1600 Maze5 and
    // Maze6 stay 0.03-0.3 step above the optimum in some seeds (docs/xcs-validation.md).
    default_n = maze->cell_bits() == 3 ? 800 : 2500;
  }
  std::optional<Xcs> loaded;
  if (!o.load.empty()) {
    loaded.emplace(Xcs::Load(o.load));
    if (loaded->input_length() != input_length || loaded->action_count() != actions) {
      throw std::invalid_argument(
          o.load + " holds a population for " + std::to_string(loaded->input_length()) +
          " bits and " + std::to_string(loaded->action_count()) + " actions, the problem has " +
          std::to_string(input_length) + " and " + std::to_string(actions));
    }
    if (!o.set.empty() || !o.preset.empty()) {
      CommandOptions with_loaded = o;
      Parameters p = o.preset.empty() ? loaded->parameters() : Preset(o.preset);
      for (const std::string& item : o.set) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0) {
          throw std::invalid_argument("--set expects key=value, got \"" + item + "\"");
        }
        SetParameter(p, item.substr(0, eq), item.substr(eq + 1));
      }
      loaded->set_parameters(p);
    }
  }
  Xcs xcs = loaded ? std::move(*loaded)
                   : Xcs(BuildParameters(o, default_n, !mux), input_length, actions, o.seed);
  Random problem_random(o.seed ^ kProblemSeedMix);
  LearningCurveOptions options;
  options.problems = o.problems;
  options.window = o.window;
  options.max_steps = o.max_steps;
  options.explore_semi_uniform = o.explore == "semi-uniform";
  const std::string exploit = !o.exploit.empty() ? o.exploit : (mux ? "frozen" : "update");
  options.exploit_mode = exploit == "learn"    ? LearningMode::kLearn
                         : exploit == "update" ? LearningMode::kUpdate
                                               : LearningMode::kFrozen;
  options.step_limit = o.step_limit == "terminal" ? StepLimitEnd::kTerminal
                       : o.step_limit == "carry"  ? StepLimitEnd::kCarry
                                                  : StepLimitEnd::kDrop;

  const std::string name = mux ? std::to_string(o.bits) + "-multiplexer" : o.map;
  NAOXCS_LOG(kInfo, "learning " << name << ": " << o.problems << " explore problems, N = "
                                << xcs.parameters().population_size << ", seed " << o.seed);
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  auto last_progress = start;
  auto on_point = [&](const CurvePoint& point) {
    const auto now = Clock::now();
    const bool last = point.explore_problems >= o.problems;
    if (o.progress_seconds > 0 &&
        (last ||
         std::chrono::duration<double>(now - last_progress).count() >= o.progress_seconds)) {
      last_progress = now;
      const double seconds = std::chrono::duration<double>(now - start).count();
      char line[256];
      std::snprintf(line, sizeof line,
                    "%lld/%lld problems  %s %.3f  error %.1f  macro %zu  %.1f s  %.0f problems/s",
                    static_cast<long long>(point.explore_problems), o.problems,
                    mux ? "correct" : "steps", point.performance, point.system_error,
                    point.macro_size, seconds,
                    seconds > 0 ? static_cast<double>(point.explore_problems) / seconds : 0.0);
      NAOXCS_LOG(kInfo, line);
    }
    return true;
  };
  const LearningCurve result = mux ? RunMultiplexer(xcs, *mux, problem_random, options, on_point)
                                   : RunMaze(xcs, *maze, problem_random, options, on_point);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  if (!o.csv.empty()) {
    std::string text = "explore_problems,performance,system_error,macro_size,micro_size,optimal\n";
    for (const CurvePoint& p : result.curve) {
      char line[192];
      std::snprintf(line, sizeof line, "%lld,%.6g,%.6g,%zu,%lld,%.6g\n",
                    static_cast<long long>(p.explore_problems), p.performance, p.system_error,
                    p.macro_size, static_cast<long long>(p.micro_size), p.optimal);
      text += line;
    }
    WriteFileAtomically(o.csv, text);
  }
  if (!o.save.empty()) {
    xcs.Save(o.save);
  }

  nlohmann::json summary;
  summary["problem"] = mux ? "mux" : "maze";
  if (mux) {
    summary["bits"] = o.bits;
  } else {
    summary["map"] = o.map;
    summary["optimal_steps"] = maze->OptimalMeanSteps();
    summary["cell_bits"] = maze->cell_bits();
  }
  summary["seed"] = o.seed;
  summary["exploit"] = exploit;
  if (!mux) {
    summary["step_limit"] = o.step_limit;
  }
  summary["explore_problems"] = result.explore_problems;
  summary["exploit_problems"] = result.exploit_problems;
  summary["steps"] = result.steps;
  summary["wall_seconds"] = seconds;
  summary["problems_per_second"] =
      seconds > 0 ? static_cast<double>(result.explore_problems) / seconds : 0.0;
  // CPU time of this single-threaded process: the fair figure on a shared machine.
  summary["cpu_seconds"] = cpu_seconds;
  summary["problems_per_cpu_second"] =
      cpu_seconds > 0 ? static_cast<double>(result.explore_problems) / cpu_seconds : 0.0;
  if (!result.curve.empty()) {
    const CurvePoint& final_point = result.curve.back();
    summary["final_performance"] = final_point.performance;
    summary["final_system_error"] = final_point.system_error;
    summary["final_optimal"] = final_point.optimal;
    // First point of the curve at the usual "solved" level: 99 % correct, or within 10 % of the
    // optimum steps.
    for (const CurvePoint& p : result.curve) {
      const bool reached =
          mux ? p.performance >= 0.99 : p.performance <= 1.1 * maze->OptimalMeanSteps();
      if (reached) {
        summary["first_solved_at"] = p.explore_problems;
        break;
      }
    }
  }
  summary["macro_size"] = xcs.macro_size();
  summary["micro_size"] = xcs.micro_size();
  summary["ga_count"] = xcs.ga_count();
  summary["time_step"] = xcs.time_step();
  nlohmann::json parameters;
  for (const auto& [key, value] : ParameterValues(xcs.parameters())) {
    parameters[key] = value;
  }
  summary["parameters"] = parameters;
  if (!o.summary_json.empty()) {
    WriteFileAtomically(o.summary_json, summary.dump(2) + "\n");
  }
  if (o.common.json) {
    cli::PrintJson(summary);
  }
  return 0;
}

int RunPrint(const CommandOptions& o) {
  const Xcs xcs = Xcs::Load(o.population);
  PrintOptions options;
  options.sort = ParseSortKey(o.sort);
  options.descending = !o.ascending;
  options.limit = o.limit;
  options.action_bits = o.action_bits;
  PrintPopulation(std::cout, xcs.population(), options);
  return 0;
}

// Reads one learning-curve CSV written by RunLearning: rows of numbers after a header line.
std::vector<std::vector<double>> ReadCurve(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot open " + path);
  }
  std::string line;
  std::getline(in, line);
  if (line.rfind("explore_problems,", 0) != 0) {
    throw std::runtime_error(path + ":1: not a naoxcs-xcs learning curve");
  }
  std::vector<std::vector<double>> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) {
      continue;
    }
    std::vector<double> row;
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      try {
        row.push_back(std::stod(line.substr(start, end - start)));
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": not a number");
      }
      start = end + 1;
    }
    // Curves written before the optimal column have 5 columns; aggregate reads both.
    if (row.size() != 5 && row.size() != 6) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 5 or 6 columns");
    }
    rows.push_back(row);
  }
  return rows;
}

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto low = static_cast<std::size_t>(position);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (position - static_cast<double>(low)) * (values[high] - values[low]);
}

// Median and range over seeds, row by row, of curves that share their x values.
int RunAggregate(const CommandOptions& o) {
  std::vector<std::vector<std::vector<double>>> curves;
  for (const std::string& path : o.curves) {
    curves.push_back(ReadCurve(path));
  }
  std::size_t rows = curves.front().size();
  for (const auto& c : curves) {
    rows = std::min(rows, c.size());
  }
  std::string text =
      "explore_problems,median,min,max,median_system_error,median_macro_size,seeds\n";
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> performance;
    std::vector<double> error;
    std::vector<double> macro;
    for (const auto& c : curves) {
      if (c[r][0] != curves.front()[r][0]) {
        throw std::runtime_error("curves disagree on the x value of row " + std::to_string(r + 2));
      }
      performance.push_back(c[r][1]);
      error.push_back(c[r][2]);
      macro.push_back(c[r][3]);
    }
    char line[200];
    std::snprintf(line, sizeof line, "%.0f,%.6g,%.6g,%.6g,%.6g,%.6g,%zu\n", curves.front()[r][0],
                  Quantile(performance, 0.5), Quantile(performance, 0), Quantile(performance, 1),
                  Quantile(error, 0.5), Quantile(macro, 0.5), curves.size());
    text += line;
  }
  WriteFileAtomically(o.output, text);
  return 0;
}

}  // namespace

void AddCommandOptions(CLI::App& app, CommandOptions& o) {
  app.require_subcommand(1);
  app.fallthrough();
  CLI::App* mux = app.add_subcommand("mux", "learn the k-multiplexer (single-step)");
  mux->add_option("--bits", o.bits, "input length: 6, 11, 20, 37, 70, ...")->capture_default_str();
  AddRunOptions(*mux, o);
  mux->callback([&o] { o.command = "mux"; });

  CLI::App* maze = app.add_subcommand("maze", "learn a maze or woods map (multi-step)");
  maze->add_option("--map", o.map, "map file (O/Q/T obstacles, F/G food, * or . empty)")
      ->required()
      ->check(CLI::ExistingFile);
  maze->add_option("--cell-bits", o.cell_bits, "bits per sensed cell: 2, 3, or 0 for automatic")
      ->check(CLI::IsMember({0, 2, 3}))
      ->capture_default_str();
  maze->add_option("--max-steps", o.max_steps, "step limit per problem")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  maze->add_option("--step-limit", o.step_limit,
                   "a problem that reaches the step limit: drop (no last update), terminal (last "
                   "step updated as a terminal state with reward 0) or carry ([A]-1 updated in "
                   "the next problem)")
      ->check(CLI::IsMember({"drop", "terminal", "carry"}))
      ->capture_default_str();
  AddRunOptions(*maze, o);
  maze->callback([&o] { o.command = "maze"; });

  CLI::App* print = app.add_subcommand("print", "print a saved population like Table III");
  print->add_option("population", o.population, "population file")
      ->required()
      ->check(CLI::ExistingFile);
  print
      ->add_option("--sort", o.sort,
                   "none, condition, action, prediction, error, fitness, experience, numerosity")
      ->capture_default_str();
  print->add_flag("--ascending", o.ascending, "smallest first");
  print->add_option("--limit", o.limit, "rows to show (0 = all)");
  print->add_option("--action-bits", o.action_bits,
                    "print actions in binary with this many digits");
  print->callback([&o] { o.command = "print"; });

  CLI::App* aggregate =
      app.add_subcommand("aggregate", "median and range over seeds of learning-curve CSV files");
  aggregate->add_option("curves", o.curves, "learning-curve CSV files")
      ->required()
      ->check(CLI::ExistingFile);
  aggregate->add_option("--output", o.output, "output CSV file")->required();
  aggregate->callback([&o] { o.command = "aggregate"; });
}

int RunCommand(const CommandOptions& options) {
  if (options.command == "print") {
    return RunPrint(options);
  }
  if (options.command == "aggregate") {
    return RunAggregate(options);
  }
  return RunLearning(options);
}

}  // namespace naoxcs::xcs
