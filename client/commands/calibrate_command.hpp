#pragma once

#include <CLI/CLI.hpp>

#include "client/commands/command_context.hpp"

namespace naoxcs::client {

/// `naoxcs-client calibrate --image F --rect x,y,w,h [--out vision.json] [vision flags]`: derives
/// the red thresholds from a frame and a rectangle drawn on the target, prints them with the bits
/// the frame now gives, and writes them (atomically) as a vision config file.
void AddCalibrateCommand(CLI::App& app, CommandContext& context);

}  // namespace naoxcs::client
