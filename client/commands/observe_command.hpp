#pragma once

#include <CLI/CLI.hpp>

#include "client/commands/command_context.hpp"

namespace naoxcs::client {

/// `naoxcs-client observe [--moves left,left,up] [--save-frame FILE] [--json]`: performs the given
/// head moves against a running naoxcs-server and prints, after each, the 9 bits, the reward and
/// the head pose; writes the last frame with the vision overlay (mask and grid) so a person can
/// see what the robot sees.
void AddObserveCommand(CLI::App& app, CommandContext& context);

}  // namespace naoxcs::client
