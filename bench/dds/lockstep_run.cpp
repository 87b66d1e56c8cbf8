#include "bench/dds/lockstep_run.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "client/link/dds_robot_link.hpp"
#include "common/child_process.hpp"

namespace naoxcs::bench {

using namespace std::chrono_literals;

void AddLockstepOptions(CLI::App& app, LockstepOptions& options) {
  app.add_option("--steps", options.steps, "timed lockstep steps per run")
      ->check(CLI::Range(10, 10000000))
      ->capture_default_str();
  app.add_option("--warmup", options.warmup, "untimed steps first in each run")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  app.add_option("--width", options.width, "frame width")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  app.add_option("--height", options.height, "frame height")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  app.add_option("--server", options.server, "naoxcs-server executable")->capture_default_str();
}

LockstepFigures RunLockstep(const LockstepOptions& options, std::uint32_t domain,
                            const std::vector<std::string>& extra_server_args,
                            const std::string& log_prefix) {
  std::vector<std::string> argv{options.server,
                                "--backend",
                                "mock",
                                "--domain",
                                std::to_string(domain),
                                "--width",
                                std::to_string(options.width),
                                "--height",
                                std::to_string(options.height),
                                "--log-level",
                                "warn"};
  argv.insert(argv.end(), extra_server_args.begin(), extra_server_args.end());
  ChildProcess server(argv,
                      {.stdout_path = log_prefix + ".out", .stderr_path = log_prefix + ".err"});
  client::DdsRobotLink link(client::DdsLinkOptions{domain, 60s, {}});
  const msg::Direction walk[] = {msg::Direction::kLeft, msg::Direction::kRight};
  auto step = [&](int i) {
    msg::HeadCommand command;
    command.kind = msg::HeadCommandKind::kStep;
    command.direction = walk[i % 2];
    return link.Execute(command, 10s);
  };
  for (int i = 0; i < options.warmup; ++i) step(i);
  std::vector<double> round_trips_ms;
  round_trips_ms.reserve(static_cast<std::size_t>(options.steps));
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < options.steps; ++i) {
    const auto sent = std::chrono::steady_clock::now();
    step(i);
    round_trips_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  server.Signal(SIGTERM);
  server.WaitExit(10s);
  return LockstepFigures{options.steps / seconds, client::Summarize(round_trips_ms)};
}

void UseOwnLoopbackDds(const std::string& tag_prefix) {
  const std::string uri =
      std::string("file://") + NAOXCS_SOURCE_DIR + "/config/cyclonedds-loopback.xml";
  const std::string tag = tag_prefix + std::to_string(::getpid());
  ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  ::setenv("NAOXCS_DDS_TAG", tag.c_str(), 1);
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace naoxcs::bench
