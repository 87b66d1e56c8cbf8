#include "client/commands/probe_command.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "client/commands/link_options.hpp"
#include "client/link/dds_robot_link.hpp"
#include "client/link/latency_summary.hpp"
#include "common/log.hpp"

namespace naoxcs::client {
namespace {

struct ProbeOptions {
  int steps = 100;
  double step_rad = 0.1;
  double speed_rad_per_s = 0.05;
  int timeout_ms = 5000;
  LinkOptions link{.link = "dds",
                   .backend = "sim",
                   .connect_timeout_ms = 5000,
                   .robot = {},
                   .lease_at_open = true,
                   .role = "probe"};
  int bad_every = 0;
};

// A walk that stays well inside NAO's head range: right, down, left, up, and back again.
constexpr std::array kWalk{msg::Direction::kRight, msg::Direction::kRight, msg::Direction::kRight,
                           msg::Direction::kDown,  msg::Direction::kDown,  msg::Direction::kLeft,
                           msg::Direction::kLeft,  msg::Direction::kLeft,  msg::Direction::kUp,
                           msg::Direction::kUp};

// Invalid commands of several kinds, each of which the server must reject and still answer.
msg::HeadCommand BadCommand(int index, const ProbeOptions& options) {
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kStep;
  command.step_rad = options.step_rad;
  command.speed_rad_per_s = options.speed_rad_per_s;
  switch (index % 4) {
    case 0:
      command.step_rad = 5.0;  // beyond any head's max_step_rad
      break;
    case 1:
      command.speed_rad_per_s = std::numeric_limits<double>::quiet_NaN();
      break;
    case 2:
      command.step_rad = std::numeric_limits<double>::infinity();
      break;
    default:
      command.speed_rad_per_s = -1.0;
      break;
  }
  return command;
}

int RunProbe(const ProbeOptions& options, CommandContext& context) {
  OpenedLink connected;
  try {
    connected = OpenLink(options.link, context);
  } catch (const LinkError&) {
    if (!context.shutdown.requested()) throw;
    std::fprintf(stderr, "probe: interrupted while waiting for naoxcs-server\n");
    return 130;
  }
  DdsRobotLink& link = *connected.dds;

  std::vector<double> round_trips_ms;
  round_trips_ms.reserve(static_cast<std::size_t>(options.steps));
  std::uint64_t ok = 0, clamped = 0, rejected = 0, injected = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto initial_status = link.LatestStatus();
  const std::int64_t robot_start_ns = initial_status ? initial_status->robot_time_ns : 0;
  const std::uint64_t received_before = initial_status ? initial_status->commands_received : 0;
  std::int64_t robot_end_ns = robot_start_ns;
  std::size_t walked = 0;  // the walk skips injected commands, so it stays balanced
  for (int i = 0; i < options.steps; ++i) {
    const bool bad = options.bad_every > 0 && (i + 1) % options.bad_every == 0;
    msg::HeadCommand command;
    if (bad) {
      command = BadCommand(static_cast<int>(injected++), options);
    } else {
      command.kind = msg::HeadCommandKind::kStep;
      command.direction = kWalk[walked++ % kWalk.size()];
      command.step_rad = options.step_rad;
      command.speed_rad_per_s = options.speed_rad_per_s;
    }
    const auto sent = std::chrono::steady_clock::now();
    StepResult result;
    try {
      result = link.Execute(command, std::chrono::milliseconds(options.timeout_ms));
    } catch (const LinkError&) {
      if (!context.shutdown.requested()) throw;
      std::fprintf(stderr, "probe: interrupted after %d of %d steps\n", i, options.steps);
      return 130;
    }
    round_trips_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count());
    if (result.frame.answers_command_seq != result.state.last_command_seq) {
      throw std::runtime_error(
          "frame answers command " + std::to_string(result.frame.answers_command_seq) +
          " but head_state reports command " + std::to_string(result.state.last_command_seq));
    }
    if (bad && result.state.status != msg::CommandStatus::kRejected) {
      throw std::runtime_error("the server executed invalid command " +
                               std::to_string(result.state.last_command_seq) +
                               " instead of "
                               "rejecting it");
    }
    robot_end_ns = result.state.stamp_ns;
    switch (result.state.status) {
      case msg::CommandStatus::kOk:
        ++ok;
        break;
      case msg::CommandStatus::kClamped:
        ++clamped;
        break;
      case msg::CommandStatus::kRejected:
        ++rejected;
        NAOXCS_LOG(kDebug, "command " << result.state.last_command_seq
                                      << " rejected: " << result.state.reason);
        break;
    }
    if (options.steps >= 1000 && (i + 1) % (options.steps / 10) == 0) {
      NAOXCS_LOG(kInfo, "probe: " << (i + 1) << "/" << options.steps << " steps");
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LatencySummary rtt = Summarize(round_trips_ms);
  // The server republishes its counters periodically; wait briefly for ones that include ours.
  auto status = link.AwaitStatus(
      [&](const msg::ServerStatus& s) {
        return s.commands_received >= received_before + static_cast<std::uint64_t>(options.steps);
      },
      std::chrono::milliseconds(2000));
  if (!status) status = link.LatestStatus();
  const double steps_per_s = seconds > 0.0 ? options.steps / seconds : 0.0;

  if (context.common.json) {
    nlohmann::json figures{
        {"steps", options.steps},
        {"ok", ok},
        {"clamped", clamped},
        {"rejected", rejected},
        {"injected_bad", injected},
        {"seconds", seconds},
        {"steps_per_s", steps_per_s},
        {"round_trip", ToJson(rtt)},
        {"robot_seconds", static_cast<double>(robot_end_ns - robot_start_ns) * 1e-9},
        {"stale_frames", link.counters().stale_frames},
        {"malformed_samples", link.counters().malformed_samples},
    };
    if (status) {
      figures["server"] = {{"backend", status->backend},
                           {"commands_received", status->commands_received},
                           {"commands_rejected", status->commands_rejected},
                           {"malformed_messages", status->malformed_messages},
                           {"frames_published", status->frames_published}};
    }
    cli::PrintJson(figures);
  } else {
    std::printf(
        "probe: %d lockstep steps in %.3f s = %.1f steps/s (%llu ok, %llu clamped, "
        "%llu rejected)\n",
        options.steps, seconds, steps_per_s, static_cast<unsigned long long>(ok),
        static_cast<unsigned long long>(clamped), static_cast<unsigned long long>(rejected));
    std::printf("round trip ms: min %.3f  p50 %.3f  p90 %.3f  p99 %.3f  max %.3f\n", rtt.min_ms,
                rtt.p50_ms, rtt.p90_ms, rtt.p99_ms, rtt.max_ms);
    if (status) {
      std::printf("server '%s': %llu commands received, %llu rejected, %llu malformed\n",
                  status->backend.c_str(),
                  static_cast<unsigned long long>(status->commands_received),
                  static_cast<unsigned long long>(status->commands_rejected),
                  static_cast<unsigned long long>(status->malformed_messages));
    }
  }
  return 0;
}

}  // namespace

void AddProbeCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ProbeOptions>();
  CLI::App* probe = app.add_subcommand(
      "probe", "run N lockstep steps against a running naoxcs-server and report round trips");
  probe->add_option("--steps", options->steps, "number of lockstep steps")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  probe->add_option("--step-rad", options->step_rad, "size of each head step (rad)")
      ->check(CLI::Range(0.001, 1.0))
      ->capture_default_str();
  probe->add_option("--speed", options->speed_rad_per_s, "head speed (rad/s)")
      ->check(CLI::Range(0.01, 8.0))
      ->capture_default_str();
  probe->add_option("--timeout-ms", options->timeout_ms, "longest wait for one answer")
      ->check(CLI::Range(1, 600000))
      ->capture_default_str();
  AddLinkOptions(*probe, options->link, LinkKinds::kDdsOnly);
  probe
      ->add_option("--bad-every", options->bad_every,
                   "send an invalid command every K steps (0: never), to exercise rejection")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  probe->callback([options, &context] {
    context.run = [options, &context] { return RunProbe(*options, context); };
  });
}

}  // namespace naoxcs::client
