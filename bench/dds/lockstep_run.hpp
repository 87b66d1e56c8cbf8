// What the DDS benchmarks share: a naoxcs-server (mock backend) started for one timed run of
// lockstep steps, the frame-size options, and the loopback DDS environment of their own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "client/link/latency_summary.hpp"
#include "common/cli.hpp"

namespace naoxcs::bench {

/// The shape of one lockstep run.
struct LockstepOptions {
  int steps = 3000;
  int warmup = 100;
  int width = 320;
  int height = 240;
  std::string server = NAOXCS_SERVER_PATH;
};

/// `--steps`, `--warmup`, `--width`, `--height` and `--server`, with their ranges.
void AddLockstepOptions(CLI::App& app, LockstepOptions& options);

struct LockstepFigures {
  double steps_per_s = 0.0;
  client::LatencySummary round_trip;
};

/// Starts naoxcs-server (mock backend, `extra_server_args` appended) on `domain`, walks the head
/// left and right for `warmup` untimed and `steps` timed lockstep steps, and stops the server.
/// The server's output goes to `<log_prefix>.out` / `.err`.
LockstepFigures RunLockstep(const LockstepOptions& options, std::uint32_t domain,
                            const std::vector<std::string>& extra_server_args,
                            const std::string& log_prefix);

/// Points CYCLONEDDS_URI at the shipped loopback config and sets a discovery tag of this process
/// (`<tag_prefix><pid>`), so a benchmark never meets another program's participants.
void UseOwnLoopbackDds(const std::string& tag_prefix);

double Median(std::vector<double> values);

}  // namespace naoxcs::bench
