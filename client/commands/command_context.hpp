#pragma once

#include <functional>

#include "common/cli.hpp"
#include "common/shutdown_signal.hpp"

namespace naoxcs::client {

/// What every naoxcs-client subcommand shares: the common options, the shutdown signal, and the
/// slot where the chosen subcommand leaves the function main() runs once parsing succeeded.
struct CommandContext {
  cli::CommonOptions& common;
  ShutdownSignal& shutdown;
  std::function<int()> run;
};

}  // namespace naoxcs::client
