#include "client/commands/experiment_command.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include "client/commands/fleet_report.hpp"
#include "client/commands/fleet_runner.hpp"
#include "client/commands/link_options.hpp"
#include "client/commands/operator_link.hpp"
#include "client/commands/reconnecting_link.hpp"
#include "client/experiment/experiment_report.hpp"
#include "client/experiment/experiment_runner.hpp"
#include "client/experiment/progress_bar.hpp"
#include "client/vision/vision_options.hpp"
#include "common/atomic_file.hpp"
#include "common/child_process.hpp"
#include "common/cli_checks.hpp"
#include "common/log.hpp"
#include "common/world_image_scenario.hpp"
#include "server/backend_registry.hpp"

namespace naoxcs::client {
namespace {

struct ExperimentOptions {
  std::string preset;
  std::uint32_t runs = 10;
  std::string out;
  std::uint64_t seed = 1;
  int jobs = 1;
  LinkOptions link{.link = "dds",
                   .backend = "sim",
                   .connect_timeout_ms = 10000,
                   .robot = {},
                   .lease_at_open = true,
                   .role = "experiment"};
  int reconnect_timeout_s = 60;
  std::vector<std::string> conditions;
  std::string learned_rule;      // --learned-rule: replaces every paper-framework condition's rule
  std::string explore_start;     // --explore-start: every consistent-action condition's first move
  std::string scenario;          // --scenario: the initial world instead of the preset's
  std::string change;            // --change: the environment change instead of the preset's
  std::string world_image;       // --world-image: in-process sim backends wrap this photo around
  vision::VisionOptions vision;  // --vision-config and the per-field overrides
  bool report_only = false;
  bool no_progress = false;
  std::string worker;       // "K/J": run every J-th task starting at K (set by the parent process)
  std::string robots;       // --robots: all | N | name,name (fan-out over DDS)
  double head_speed = 0.0;  // --head-speed: rad/s of every move (0: the preset's)
  std::string operator_command;  // --operator-command: makes the changes a person must make
  int operator_timeout_s = 600;  // --operator-timeout
};

// The operator's step: --operator-command, else a prompt when stdin is a terminal.
OperatorOptions Operator(const ExperimentOptions& options, const std::string& robot) {
  return OperatorOptions{.command = options.operator_command,
                         .prompt = options.operator_command.empty() && ::isatty(STDIN_FILENO),
                         .timeout = std::chrono::seconds(options.operator_timeout_s),
                         .robot = robot};
}

experiment::PresetSpec SelectedPreset(const ExperimentOptions& options) {
  experiment::PresetSpec preset = experiment::MakePreset(options.preset);
  if (!options.conditions.empty()) {
    std::vector<experiment::ConditionSpec> kept;
    for (const auto& c : preset.conditions) {
      for (const auto& wanted : options.conditions) {
        if (c.name == wanted) kept.push_back(c);
      }
    }
    preset.conditions = kept;
  }
  if (!options.learned_rule.empty()) {
    const controller::LearnedRule rule = controller::ParseLearnedRule(options.learned_rule);
    for (auto& c : preset.conditions) c.controller.learned_rule = rule;
  }
  if (!options.explore_start.empty()) {
    const controller::ExploreStart start = controller::ParseExploreStart(options.explore_start);
    for (auto& c : preset.conditions) {
      if (c.controller.strategy == controller::ExploreStrategy::kConsistent) {
        c.controller.explore_start = start;
      }
    }
  }
  if (options.head_speed > 0.0) {
    for (auto& c : preset.conditions) c.controller.trial.speed_rad_per_s = options.head_speed;
  }
  const std::string scenario =
      options.world_image.empty() ? options.scenario : std::string(msg::kWorldImageScenario);
  experiment::UseWorld(preset, scenario,
                       options.change.empty() ? std::nullopt
                                              : std::optional<experiment::ChangeSpec>(
                                                    experiment::ParseChange(options.change)));
  preset.Validate();
  return preset;
}

std::vector<experiment::RunTask> WorkerShare(const std::vector<experiment::RunTask>& tasks,
                                             const std::string& worker) {
  if (worker.empty()) return tasks;
  int k = 0, j = 0;
  char slash = 0;
  std::istringstream in(worker);
  if (!(in >> k >> slash >> j) || slash != '/' || j < 1 || k < 0 || k >= j) {
    throw std::invalid_argument("bad --worker '" + worker + "' (expected K/J with 0 <= K < J)");
  }
  std::vector<experiment::RunTask> share;
  for (std::size_t i = static_cast<std::size_t>(k); i < tasks.size();
       i += static_cast<std::size_t>(j)) {
    share.push_back(tasks[i]);
  }
  return share;
}

int Report(const experiment::PresetSpec& preset, const ExperimentOptions& options,
           CommandContext& context, const std::optional<FleetOutcome>& fleet = std::nullopt,
           const std::vector<std::string>& robots = {}) {
  const experiment::ExperimentData data =
      experiment::CollectResults(preset, options.runs, options.seed, options.out);
  const experiment::ReportFiles files = experiment::WriteReport(data, options.out);
  if (fleet) AppendFleetSection(files.report, robots, *fleet);
  if (!files.plot_problem.empty()) NAOXCS_LOG(kWarn, "no plots: " << files.plot_problem);
  for (const std::string& m : data.missing) NAOXCS_LOG(kWarn, "not finished: " << m);
  if (context.common.json) {
    nlohmann::json figures = experiment::SummaryJson(data);
    figures["report"] = files.report.string();
    if (fleet) {
      figures["robots"] = robots;
      figures["reassigned"] = fleet->reassigned;
    }
    cli::PrintJson(figures);
  }
  // The last line a person reads; with --json the figures above carry it.
  if (!context.common.json) std::cout << "report: " << files.report.string() << "\n";
  return data.missing.empty() ? 0 : 1;
}

// Runs this process's share of the runs over one link kind.
experiment::TasksOutcome RunHere(const experiment::PresetSpec& preset,
                                 const std::vector<experiment::RunTask>& tasks,
                                 const ExperimentOptions& options, CommandContext& context,
                                 bool show_progress) {
  experiment::LinkFactory factory;
  experiment::RecoverLink recover;
  std::unique_ptr<ReconnectingLink> dds;
  if (options.link.over_dds()) {
    try {
      dds = std::make_unique<ReconnectingLink>(options.link, context,
                                               std::chrono::seconds(options.reconnect_timeout_s));
    } catch (const LinkError& e) {
      // The hint only where no server answered: a robot leased by another client, or one of
      // several to choose from, has its own advice in the message.
      const std::string what = e.what();
      if (what.rfind("no naoxcs-server answered", 0) != 0) throw;
      throw LinkError(what + " (start naoxcs-server --backend sim first, or use --link inprocess)");
    }
    // The one DDS link of this process, lent to each run through the operator's step.
    factory = [&dds, &context, op = Operator(options, options.link.robot)] {
      return std::make_unique<OperatorLink>(dds->link(), op,
                                            [&context] { return context.shutdown.requested(); });
    };
    recover = [&dds](const LinkError& e) { return dds->Recover(e); };
  } else {
    // A fresh backend for every run, so runs do not depend on each other.
    server::BackendOptions backend;
    backend.sim.world_image = options.world_image;
    factory = [&options, &context, backend, op = Operator(options, "")] {
      return std::make_unique<OperatorLink>(OpenLink(options.link, context, backend).link, op,
                                            [&context] { return context.shutdown.requested(); });
    };
  }
  std::unique_ptr<experiment::ProgressBar> bar;
  if (show_progress) {
    bar = std::make_unique<experiment::ProgressBar>(std::cerr, tasks.size(), "runs",
                                                    experiment::ProgressBar::StderrIsTerminal());
  }
  const auto outcome = experiment::RunTasks(
      preset, tasks, factory, options.vision.Resolve(), options.out,
      [&context] { return context.shutdown.requested(); },
      [&bar, &preset](std::size_t done, const std::string& detail) {
        if (bar) bar->Update(done, preset.name + " " + detail);
      },
      recover);
  if (bar) bar->Finish();
  for (const std::string& f : outcome.failed) NAOXCS_LOG(kError, "run failed: " << f);
  return outcome;
}

// Starts `jobs` copies of this program, each running every jobs-th run, and shows their progress.
bool RunInWorkers(const experiment::PresetSpec& preset,
                  const std::vector<experiment::RunTask>& tasks, const ExperimentOptions& options,
                  CommandContext& context) {
  const std::filesystem::path logs = std::filesystem::path(options.out) / "logs";
  std::filesystem::create_directories(logs);
  const vision::GridConfig grid = options.vision.Resolve();
  std::vector<std::unique_ptr<ChildProcess>> children;
  std::ostringstream speed;
  speed.precision(17);
  if (options.head_speed > 0.0) speed << options.head_speed;
  const std::string head_speed = speed.str();
  for (int k = 0; k < options.jobs; ++k) {
    std::vector<std::string> args = {
        "/proc/self/exe", "experiment",
        "--preset",       options.preset,
        "--runs",         std::to_string(options.runs),
        "--out",          options.out,
        "--seed",         std::to_string(options.seed),
        "--link",         "inprocess",
        "--backend",      options.link.backend,
        "--log-level",    context.common.log_level,
        "--worker",       std::to_string(k) + "/" + std::to_string(options.jobs)};
    for (const auto& c : options.conditions) {
      args.push_back("--condition");
      args.push_back(c);
    }
    for (const auto& [flag, value] :
         {std::pair<const char*, const std::string&>{"--learned-rule", options.learned_rule},
          {"--explore-start", options.explore_start},
          {"--scenario", options.scenario},
          {"--change", options.change},
          {"--world-image", options.world_image},
          {"--head-speed", head_speed}}) {
      if (value.empty()) continue;
      args.push_back(flag);
      args.push_back(value);
    }
    const std::vector<std::string> vision = options.vision.Arguments();
    args.insert(args.end(), vision.begin(), vision.end());
    const std::string log = (logs / ("worker-" + std::to_string(k) + ".log")).string();
    try {
      // A worker still running when this scope ends is asked to stop (SIGTERM) and reaped.
      children.push_back(std::make_unique<ChildProcess>(
          std::move(args),
          ChildProcessOptions{.stdout_path = log, .stderr_path = log, .stop_signal = SIGTERM}));
    } catch (const std::system_error& e) {
      throw std::runtime_error("cannot start worker process: " + std::string(e.what()));
    }
  }
  const auto stop_workers = context.shutdown.OnShutdown([&children] {
    for (const auto& child : children) child->Signal(SIGTERM);
  });
  experiment::ProgressBar bar(std::cerr, tasks.size(), "runs",
                              experiment::ProgressBar::StderrIsTerminal() && !options.no_progress);
  std::set<ChildProcess*> running;
  for (const auto& child : children) running.insert(child.get());
  bool all_ok = true;
  while (!running.empty()) {
    for (auto it = running.begin(); it != running.end();) {
      if (const std::optional<int> code = (*it)->WaitExit(std::chrono::milliseconds(0))) {
        if (*code != 0) all_ok = false;
        it = running.erase(it);
      } else {
        ++it;
      }
    }
    std::size_t done = 0;
    for (const auto& t : tasks)
      done += experiment::RunIsComplete(options.out, preset, t, grid) ? 1 : 0;
    if (!options.no_progress) {
      bar.Update(done, preset.name + " with " + std::to_string(options.jobs) + " workers");
    }
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  bar.Finish();
  if (!all_ok) NAOXCS_LOG(kWarn, "a worker did not finish cleanly; see " << logs.string());
  return all_ok;
}

// Refuses an --out folder that holds runs of another preset: their report.md would be replaced.
void CheckOutFolder(const experiment::PresetSpec& preset, const std::string& out) {
  std::error_code ec;
  if (!std::filesystem::is_directory(out, ec)) return;
  for (const auto& condition : std::filesystem::directory_iterator(out, ec)) {
    if (!condition.is_directory(ec)) continue;
    for (const auto& run : std::filesystem::directory_iterator(condition.path(), ec)) {
      const std::filesystem::path file = run.path() / "run.json";
      if (!std::filesystem::is_regular_file(file, ec)) continue;
      std::string other;
      try {
        other = nlohmann::json::parse(ReadFile(file)).value("preset", "");
      } catch (const std::exception&) {
        continue;  // an unreadable run is redone, not a reason to refuse
      }
      if (!other.empty() && other != preset.name) {
        throw std::invalid_argument("--out " + out + " holds runs of the " + other +
                                    " experiment (" + file.string() + "); its report.md would be " +
                                    "replaced: give " + preset.name + " a folder of its own");
      }
    }
  }
}

int RunExperiment(const ExperimentOptions& options, CommandContext& context) {
  const experiment::PresetSpec preset = SelectedPreset(options);
  CheckOutFolder(preset, options.out);
  const std::vector<experiment::RunTask> tasks =
      experiment::PlanRuns(preset, options.runs, options.seed);
  if (!options.robots.empty() && !options.report_only) {
    const dds::Participant participant(static_cast<std::uint32_t>(context.common.domain));
    const auto timeout = std::chrono::milliseconds(options.link.connect_timeout_ms);
    const std::vector<std::string> robots = ChooseRobots(participant, options.robots, timeout);
    NAOXCS_LOG(kInfo, "experiment " << preset.name << ": " << tasks.size() << " runs over "
                                    << robots.size() << " robots, into " << options.out);
    const FleetOutcome fleet = RunOverFleet(
        preset, tasks, robots, participant.domain_id(), timeout, options.out,
        [&context] { return context.shutdown.requested(); }, options.vision.Resolve(),
        [&options, &context](RobotLink& link, const std::string& robot) {
          return std::make_unique<OperatorLink>(
              link, Operator(options, robot), [&context] { return context.shutdown.requested(); });
        });
    for (const std::string& f : fleet.failed) NAOXCS_LOG(kError, "run failed: " << f);
    return Report(preset, options, context, fleet, robots);
  }
  if (!options.worker.empty()) {
    // A worker stops (SIGTERM: the run in flight is abandoned, the finished ones are kept) when
    // the process that started it dies, however it dies. Reparented already: it died first.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() == 1) {
      NAOXCS_LOG(kError, "the experiment process that started this worker is gone");
      return 1;
    }
    const auto outcome =
        RunHere(preset, WorkerShare(tasks, options.worker), options, context, false);
    return outcome.failed.empty() && !outcome.stopped ? 0 : 1;
  }
  if (!options.report_only) {
    NAOXCS_LOG(kInfo, "experiment " << preset.name << ": " << preset.conditions.size()
                                    << " conditions x " << options.runs << " runs over the "
                                    << options.link.link << " link, into " << options.out);
    if (options.jobs > 1) {
      RunInWorkers(preset, tasks, options, context);
    } else {
      RunHere(preset, tasks, options, context, !options.no_progress);
    }
    if (context.shutdown.requested()) NAOXCS_LOG(kWarn, "interrupted; reporting the finished runs");
  }
  return Report(preset, options, context);
}

}  // namespace

void AddExperimentCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ExperimentOptions>();
  CLI::App* cmd = app.add_subcommand(
      "experiment", "rerun one of the paper's experiments and write records, plots and a report");
  std::vector<std::string> presets = experiment::PresetNames();
  cmd->add_option("--preset", options->preset, "table2 (Table II, Fig. 3) or relearn (Fig. 4)")
      ->required()
      ->check(CLI::IsMember(presets));
  cmd->add_option("--runs", options->runs, "runs per condition")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "output folder (created; finished runs are kept)")
      ->required()
      ->check(cli::NonEmpty());
  cmd->add_option("--seed", options->seed, "base seed; every run's seed derives from it")
      ->capture_default_str();
  cmd->add_option("--jobs", options->jobs, "parallel worker processes (needs --link inprocess)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  AddLinkOptions(*cmd, options->link, LinkKinds::kDdsOrInProcess);
  AddReconnectOption(*cmd, options->reconnect_timeout_s);
  cmd->add_option("--condition", options->conditions,
                  "run only this condition (repeatable; default: all of the preset)");
  cmd->add_option("--learned-rule", options->learned_rule,
                  "when the paper's framework has learned: one-exploit (the paper's text, the "
                  "default) or repeated-exploit (the same goal in the same steps twice)")
      ->check(CLI::IsMember({"one-exploit", "repeated-exploit"}));
  cmd->add_option("--explore-start", options->explore_start,
                  "the first move of every consistent-action explore trial: uniform (the "
                  "default) or fresh (a move not yet started with from that view since the run "
                  "began or the environment last changed)")
      ->check(CLI::IsMember({"uniform", "fresh"}));
  cmd->add_option("--scenario", options->scenario,
                  "run in this world instead of the preset's: a scenario name or file, or "
                  "world-image for the photograph naoxcs-server was started with");
  cmd->add_option("--change", options->change,
                  "the environment change instead of the preset's: scenario:NAME, rotate:YAW or "
                  "move:YAW,PITCH (rad)");
  cmd->add_option("--world-image", options->world_image,
                  "with --link inprocess: a photograph wrapped around the simulated robot, the "
                  "world of every run (over DDS, start naoxcs-server with it and use --scenario "
                  "world-image)")
      ->check(CLI::ExistingFile);
  options->vision.AddTo(*cmd);
  cmd->add_flag("--report-only", options->report_only,
                "only rebuild report.md and the plots from the runs already in --out");
  cmd->add_flag("--no-progress", options->no_progress, "no progress bar on stderr");
  cmd->add_option("--robots", options->robots,
                  "over DDS, spread the runs over several servers, one run each at a time: all "
                  "(every sim server), N (N sim servers) or name,name (those named, any backend)");
  cmd->add_option("--head-speed", options->head_speed,
                  "head speed of every move in rad/s (default: the preset's, 0.05, the paper's); "
                  "a finished run made at another speed is redone")
      ->check(CLI::Range(0.001, 10.0));
  cmd->add_option(
      "--operator-command", options->operator_command,
      "for a real robot (naoqi-ros2): run this through /bin/sh whenever a person must make "
      "a change (NAOXCS_CHANGE_KIND, _SCENARIO, _YAW, _PITCH, _DETAIL set; exit 0 = "
      "done); without it a terminal is prompted");
  cmd->add_option("--operator-timeout", options->operator_timeout_s,
                  "seconds the operator may take for one change")
      ->check(CLI::Range(1, 86400))
      ->capture_default_str();
  cmd->add_option("--worker", options->worker, "internal: run one worker's share")->group("");
  cmd->callback([options, &context] {
    if (!options->robots.empty() && (!options->link.over_dds() || !options->link.robot.empty())) {
      throw CLI::ValidationError("--robots", "needs --link dds and no --robot");
    }
    if (options->jobs > 1 && options->link.over_dds()) {
      throw CLI::ValidationError("--jobs",
                                 "parallel runs need --link inprocess (one naoxcs-server serves "
                                 "one client in lockstep)");
    }
    if (!options->world_image.empty() && options->link.over_dds()) {
      throw CLI::ValidationError("--world-image",
                                 "needs --link inprocess; over DDS start naoxcs-server with "
                                 "--world-image and pass --scenario world-image");
    }
    if (!options->world_image.empty() && !options->scenario.empty()) {
      throw CLI::ValidationError("--scenario", "--world-image already chooses the world");
    }
    if (!options->change.empty()) {
      try {
        experiment::ParseChange(options->change);
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--change", e.what());
      }
    }
    if (!options->conditions.empty()) {
      const auto preset = experiment::MakePreset(options->preset);
      for (const auto& wanted : options->conditions) {
        bool known = false;
        std::string names;
        for (const auto& c : preset.conditions) {
          known = known || c.name == wanted;
          names += (names.empty() ? "" : ", ") + c.name;
        }
        if (!known) {
          throw CLI::ValidationError("--condition", "'" + wanted + "' is not a condition of " +
                                                        options->preset + " (" + names + ")");
        }
      }
    }
    context.run = [options, &context] { return RunExperiment(*options, context); };
  });
}

}  // namespace naoxcs::client
