// Lockstep over DDS against naoxcs-server (mock backend), beside ddsperf ping/pong at the same
// payload in the same run: ddsperf is the physical limit of this path on this machine, so the
// figures that matter are the ratios.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "bench/dds/lockstep_run.hpp"
#include "common/child_process.hpp"
#include "common/log.hpp"

namespace {

using namespace std::chrono_literals;
using naoxcs::ChildProcess;
using naoxcs::bench::Median;

// Output to `<prefix>.out` and `.err`; programs without a '/' are looked up on PATH.
naoxcs::ChildProcessOptions OutputTo(const std::string& prefix) {
  return {.stdout_path = prefix + ".out", .stderr_path = prefix + ".err", .search_path = true};
}

struct BenchOptions {
  naoxcs::bench::LockstepOptions lockstep;
  int ddsperf_seconds = 4;
  std::string ddsperf = "ddsperf";
  std::string scratch = "/tmp";
};

struct DdsperfFigures {
  double round_trips_per_s = 0.0;
  double p50_ms = 0.0;
  double p90_ms = 0.0;
  double p99_ms = 0.0;
  int intervals = 0;
};

// ddsperf ping prints one line per second: "... size S mean Xus min Xus 50% Xus 90% Xus 99% Xus
// max Xus cnt N". The first interval includes discovery and is dropped.
DdsperfFigures ParseDdsperf(const std::string& text) {
  std::vector<double> p50, p90, p99, counts;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t at = line.find(" size ");
    if (at == std::string::npos || line.find(" cnt ") == std::string::npos) continue;
    unsigned long size = 0, count = 0;
    double mean = 0, min = 0, q50 = 0, q90 = 0, q99 = 0, max = 0;
    if (std::sscanf(
            line.c_str() + at,
            " size %lu mean %lfus min %lfus 50%% %lfus 90%% %lfus 99%% %lfus max %lfus cnt %lu",
            &size, &mean, &min, &q50, &q90, &q99, &max, &count) != 8) {
      continue;
    }
    p50.push_back(q50 / 1000.0);
    p90.push_back(q90 / 1000.0);
    p99.push_back(q99 / 1000.0);
    counts.push_back(static_cast<double>(count));
  }
  DdsperfFigures figures;
  if (p50.size() > 1) {
    p50.erase(p50.begin());
    p90.erase(p90.begin());
    p99.erase(p99.begin());
    counts.erase(counts.begin());
  }
  figures.intervals = static_cast<int>(p50.size());
  figures.p50_ms = Median(p50);
  figures.p90_ms = Median(p90);
  figures.p99_ms = Median(p99);
  figures.round_trips_per_s = Median(counts);
  return figures;
}

DdsperfFigures RunDdsperf(const BenchOptions& options) {
  const std::string prefix =
      options.scratch + "/naoxcs-bench-ddsperf-" + std::to_string(::getpid());
  const std::string size = std::to_string(options.lockstep.width * options.lockstep.height * 3);
  const std::string seconds = std::to_string(options.ddsperf_seconds);
  ChildProcess pong(
      {options.ddsperf, "-D", std::to_string(options.ddsperf_seconds + 5), "pong", "waitset"},
      OutputTo(prefix + "-pong"));
  ChildProcess ping({options.ddsperf, "-D", seconds, "-Qminmatch:1", "-Qinitwait:10", "ping",
                     "size", size, "waitset"},
                    OutputTo(prefix + "-ping"));
  const auto code = ping.WaitExit(std::chrono::seconds(options.ddsperf_seconds + 20));
  if (!code) throw std::runtime_error("ddsperf ping did not finish");
  pong.Signal(SIGTERM);
  pong.WaitExit(5s);
  const DdsperfFigures figures = ParseDdsperf(ping.ReadStdout() + ping.ReadStderr());
  if (figures.intervals == 0) {
    throw std::runtime_error("no round trips in ddsperf's output (exit " + std::to_string(*code) +
                             "):\n" + ping.ReadStdout() + ping.ReadStderr());
  }
  return figures;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "naoxcs DDS benchmark: lockstep steps/s and round trips against naoxcs-server, beside "
      "ddsperf ping/pong at the same payload",
      "naoxcs-bench-dds"};
  naoxcs::cli::CommonOptions common;
  naoxcs::cli::AddCommonOptions(app, common);
  BenchOptions options;
  naoxcs::bench::AddLockstepOptions(app, options.lockstep);
  app.add_option("--ddsperf-seconds", options.ddsperf_seconds, "how long ddsperf pings")
      ->check(CLI::Range(2, 600))
      ->capture_default_str();
  app.add_option("--ddsperf", options.ddsperf, "ddsperf executable")->capture_default_str();
  bool keep_environment = false;
  app.add_flag("--keep-dds-environment", keep_environment,
               "use CYCLONEDDS_URI and NAOXCS_DDS_TAG as set (default: loopback config, own tag)");

  return naoxcs::cli::Run(app, argc, argv, common, [&] {
    if (!keep_environment) naoxcs::bench::UseOwnLoopbackDds("naoxcs-bench-");
    const naoxcs::bench::LockstepOptions& shape = options.lockstep;
    NAOXCS_LOG(kInfo, "lockstep: " << shape.steps << " steps of " << shape.width << "x"
                                   << shape.height << "x3 frames");
    const naoxcs::bench::LockstepFigures lockstep = naoxcs::bench::RunLockstep(
        shape, static_cast<std::uint32_t>(common.domain), {},
        options.scratch + "/naoxcs-bench-server-" + std::to_string(::getpid()));
    NAOXCS_LOG(kInfo, "ddsperf ping/pong: " << options.ddsperf_seconds << " s at "
                                            << shape.width * shape.height * 3 << " bytes");
    const DdsperfFigures limit = RunDdsperf(options);

    const double rate_ratio = lockstep.steps_per_s / limit.round_trips_per_s;
    const double p50_ratio = lockstep.round_trip.p50_ms / limit.p50_ms;
    if (common.json) {
      naoxcs::cli::PrintJson({{"payload_bytes", shape.width * shape.height * 3},
                              {"lockstep",
                               {{"steps_per_s", lockstep.steps_per_s},
                                {"round_trip", naoxcs::client::ToJson(lockstep.round_trip)}}},
                              {"ddsperf",
                               {{"round_trips_per_s", limit.round_trips_per_s},
                                {"p50_ms", limit.p50_ms},
                                {"p90_ms", limit.p90_ms},
                                {"p99_ms", limit.p99_ms},
                                {"intervals", limit.intervals}}},
                              {"ratio", {{"steps_per_s", rate_ratio}, {"p50", p50_ratio}}}});
    } else {
      std::printf("payload %d bytes (%dx%dx3)\n", shape.width * shape.height * 3, shape.width,
                  shape.height);
      std::printf("%-22s %12s %10s %10s %10s\n", "", "per second", "p50 ms", "p90 ms", "p99 ms");
      std::printf("%-22s %12.0f %10.3f %10.3f %10.3f\n", "naoxcs lockstep", lockstep.steps_per_s,
                  lockstep.round_trip.p50_ms, lockstep.round_trip.p90_ms,
                  lockstep.round_trip.p99_ms);
      std::printf("%-22s %12.0f %10.3f %10.3f %10.3f\n", "ddsperf ping/pong",
                  limit.round_trips_per_s, limit.p50_ms, limit.p90_ms, limit.p99_ms);
      std::printf(
          "lockstep / ddsperf: %.2fx the round trips per second, %.2fx the median round trip\n",
          rate_ratio, p50_ratio);
    }
    return 0;
  });
}
