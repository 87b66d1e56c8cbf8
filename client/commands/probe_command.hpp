#pragma once

#include <CLI/CLI.hpp>

#include "client/commands/command_context.hpp"

namespace naoxcs::client {

/// `naoxcs-client probe --steps N`: N lockstep steps against a running naoxcs-server, checking
/// that every frame answers its command, then round-trip percentiles and steps per second.
void AddProbeCommand(CLI::App& app, CommandContext& context);

}  // namespace naoxcs::client
