#include "client/commands/console_command.hpp"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "client/commands/link_options.hpp"
#include "client/console/console_server.hpp"
#include "client/console/controller_learner.hpp"
#include "client/console/deferred_link.hpp"
#include "client/console/frame_monitor.hpp"
#include "client/console/session.hpp"
#include "client/console/supervised_link.hpp"
#include "client/console/terminal_console.hpp"
#include "client/controller/learning_controller.hpp"
#include "client/link/forwarding_robot_link.hpp"
#include "client/vision/red_grid_encoder.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/xcs.hpp"
#include "common/log.hpp"
#include "sim/scenario_file.hpp"

namespace naoxcs::client {
namespace {

// Between two attempts to reach a server that did not answer within the connect timeout.
constexpr std::chrono::milliseconds kReconnectPause{500};

// A link that owns what OpenLink() opened (the link and its shutdown registration).
class OwnedLink final : public ForwardingRobotLink {
 public:
  explicit OwnedLink(OpenedLink opened)
      : ForwardingRobotLink(*opened.link), opened_(std::move(opened)) {}

 private:
  OpenedLink opened_;
};

struct ConsoleOptions {
  int port = 8080;
  std::string host = "127.0.0.1";
  LinkOptions link{.link = "dds",
                   .backend = "sim",
                   .connect_timeout_ms = 10000,
                   .robot = {},
                   .lease_at_open = false,
                   .role = "console"};
  std::string scenario;
  std::string web_root = NAOXCS_CONSOLE_WEB_ROOT;
  std::string population_dir = "populations";
  std::string population;  // a file to start from
  std::string preset = "nao-paper";
  std::string strategy = "consistent";
  std::string mode = "paper";
  std::uint64_t seed = 1;
  int step_delay_ms = 100;  // about 10 steps a second on the sim: a step can be followed by eye
  double realtime = 0.0;
  std::size_t plot_trials = console::SessionConfig{}.plot_recent_trials;
  std::size_t plot_buckets = console::SessionConfig{}.plot_buckets;
  bool terminal = false;
  bool start = false;
};

int RunConsole(const ConsoleOptions& o, CommandContext& context) {
  console::SessionConfig config;
  config.population_dir = o.population_dir;
  config.step_delay = std::chrono::milliseconds(o.step_delay_ms);
  config.plot_recent_trials = o.plot_trials;
  config.plot_buckets = o.plot_buckets;
  config.scenarios = sim::ListScenarios();
  for (const std::string& name : config.scenarios) {
    try {
      config.optimal_steps[name] =
          static_cast<std::uint32_t>(sim::LoadScenario(name).solution.size());
    } catch (const sim::ScenarioError& e) {
      NAOXCS_LOG(kWarn, "console: scenario " << name << " has no known optimum: " << e.what());
    }
  }
  config.Validate();

  // The robot: naoxcs-server over DDS, or a backend in this process. The console comes up at
  // once and waits for the robot: the link opens in the background, trying again after each
  // connect timeout until a server answers (or the console is shut down).
  server::BackendOptions backend_options;
  backend_options.sim.seed = o.seed;
  backend_options.sim.scenario = o.scenario;
  backend_options.sim.realtime_factor = o.realtime;
  server::ExecutorOptions executor;
  executor.realtime_factor = o.realtime;
  // A backend in this process is there at once, or the console cannot start: opened here, so a
  // bad backend or scenario ends the command with its error.
  auto in_process = std::make_shared<std::unique_ptr<RobotLink>>();
  if (!o.link.over_dds()) {
    *in_process = std::make_unique<OwnedLink>(OpenLink(o.link, context, backend_options, executor));
  }
  console::DeferredLink robot(
      [&o, &context, backend_options, executor, in_process]() -> std::unique_ptr<RobotLink> {
        if (*in_process) return std::move(*in_process);
        if (context.shutdown.requested()) throw LinkError("the console is shutting down");
        return std::make_unique<OwnedLink>(OpenLink(o.link, context, backend_options, executor));
      },
      [&o, &config](RobotLink& opened) {
        if (!o.link.over_dds() || o.scenario.empty()) return;
        msg::EnvironmentChange change;
        change.kind = msg::EnvironmentChangeKind::kScenario;
        change.scenario = o.scenario;
        const msg::ServerStatus status =
            opened.RequestEnvironmentChange(change, config.change_timeout);
        if (status.last_change_outcome != msg::ChangeOutcome::kApplied) {
          throw std::runtime_error("the server did not switch to scenario '" + o.scenario +
                                   "': " + std::string(msg::ToString(status.last_change_outcome)) +
                                   " " + status.last_change_detail);
        }
      },
      kReconnectPause);
  console::SupervisedLink link(robot);

  // The learner, on the supervised link so the emergency stop stops it too.
  xcs::Xcs xcs = o.population.empty() ? xcs::Xcs(xcs::Preset(o.preset), 9, 4, o.seed ^ 0x9e37u)
                                      : xcs::Xcs::Load(o.population);
  controller::ControllerConfig controller_config;
  controller_config.strategy = controller::ParseExploreStrategy(o.strategy);
  controller::LearningController controller(link, std::move(xcs), vision::GridConfig{},
                                            controller_config, o.seed);
  console::ControllerLearner learner(controller);
  learner.SetMode(console::ParseRunMode(o.mode));

  console::FrameMonitor frames(link);
  console::Session session(learner, link, frames, config);

  const vision::RedGridEncoder encoder;
  console::ServerConfig server_config;
  server_config.host = o.host;
  server_config.port = o.port;
  server_config.web_root = o.web_root;
  console::ConsoleServer server(session, frames, server_config,
                                [&encoder](const msg::CameraFrame& frame) {
                                  return encoder.DebugImage(frame, encoder.Encode(frame));
                                });
  server.SetFrameEncoder(
      [&encoder](const msg::CameraFrame& frame) { return encoder.Encode(frame).ToString(); });
  server.Start();
  // Beyond loopback the URL carries the token (like a notebook server's): only who has it gets in.
  const std::string url = server.url();
  if (context.common.json) {
    cli::PrintJson({{"url", url}, {"port", server.port()}, {"token", server.token()}});
  } else {
    std::cout << "console: " << url << std::endl;
  }
  // --start starts learning once the robot is there.
  std::thread starter;
  if (o.start) {
    starter = std::thread([&] {
      while (!context.shutdown.requested()) {
        if (robot.WaitUntilOpen(std::chrono::milliseconds(100))) {
          session.Execute("start", {});
          return;
        }
      }
    });
  }

  std::mutex mutex;
  std::condition_variable done;
  bool finished = false;
  const auto finish = context.shutdown.OnShutdown([&] {
    std::lock_guard lock(mutex);
    finished = true;
    done.notify_all();
  });
  // On a terminal (stdin and stdout both: the status line moves the cursor) the line editor;
  // from a pipe or file, line by line.
  console::TerminalConsole terminal_console(session, context.common.json);
  const bool editor = o.terminal && ::isatty(STDIN_FILENO) == 1 && ::isatty(STDOUT_FILENO) == 1;
  std::thread terminal;
  if (o.terminal) {
    terminal = std::thread([&] {
      if (editor) {
        terminal_console.RunEditor(std::cout);
      } else {
        terminal_console.Run(std::cin, std::cout);
      }
      context.shutdown.RequestShutdown();
    });
  }
  {
    std::unique_lock lock(mutex);
    done.wait(lock, [&] { return finished; });
  }
  NAOXCS_LOG(kInfo, "console: shutting down");
  terminal_console.Stop();
  if (starter.joinable()) starter.join();
  server.Stop();
  session.Shutdown();
  frames.Stop();
  // The line editor gives the terminal back (out of raw mode) before the process ends; a
  // terminal blocked on a pipe ends with the process, everything it uses is stopped above.
  if (terminal.joinable()) {
    if (editor) {
      terminal.join();
    } else {
      terminal.detach();
    }
  }
  return 0;
}

}  // namespace

void AddConsoleCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ConsoleOptions>();
  CLI::App* cmd = app.add_subcommand(
      "console", "the operator console: live view, learning control, population (a web page)");
  cmd->add_option("--port", options->port, "HTTP port on 127.0.0.1 (0 picks a free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--host", options->host,
                  "address to listen on (keep it loopback; beyond it every request needs the "
                  "token printed with the URL)")
      ->capture_default_str();
  AddLinkOptions(*cmd, options->link, LinkKinds::kDdsOrInProcess);
  cmd->add_option("--scenario", options->scenario,
                  "sim scenario to start in (over DDS: asked of the server)");
  cmd->add_option("--realtime", options->realtime,
                  "in-process sim: 0 as fast as possible, 1 like the robot")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--web-root", options->web_root, "the page's files")->capture_default_str();
  cmd->add_option("--population-dir", options->population_dir, "where save and load read and write")
      ->capture_default_str();
  cmd->add_option("--population", options->population, "start from this saved population")
      ->check(CLI::ExistingFile);
  cmd->add_option("--preset", options->preset, "XCS parameter preset")->capture_default_str();
  cmd->add_option("--strategy", options->strategy, "uniform, semi-uniform or consistent")
      ->check(CLI::IsMember({"uniform", "semi-uniform", "consistent"}))
      ->capture_default_str();
  cmd->add_option("--mode", options->mode, "explore, exploit, alternate or paper")
      ->check(CLI::IsMember({"explore", "exploit", "alternate", "paper"}))
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "seeds the XCS, the controller and an in-process sim")
      ->capture_default_str();
  cmd->add_option("--step-delay-ms", options->step_delay_ms,
                  "pause between learning steps, so a fast sim can be followed by eye (0: as "
                  "fast as the robot answers)")
      ->check(CLI::Range(0, 60000))
      ->capture_default_str();
  cmd->add_option("--plot-trials", options->plot_trials,
                  "the plots show the newest N trials one by one, older ones aggregated")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--plot-buckets", options->plot_buckets,
                  "at most N aggregated points for the older trials (min, mean, max each)")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  cmd->add_flag("--terminal", options->terminal,
                "also read console commands from stdin (a line editor on a terminal; with --json "
                "the answers are the API's JSON)");
  cmd->add_flag("--start", options->start, "start learning at once");
  cmd->callback([options, &context] {
    context.run = [options, &context] { return RunConsole(*options, context); };
  });
}

}  // namespace naoxcs::client
