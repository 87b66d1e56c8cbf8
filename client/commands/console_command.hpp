#pragma once

#include <CLI/CLI.hpp>

#include "client/commands/command_context.hpp"

namespace naoxcs::client {

/// `naoxcs-client console [--port P] [--scenario NAME] [--terminal]`: the operator console. Serves
/// the page and the JSON API on 127.0.0.1 (docs/console.md), runs the learning controller under its
/// control, and with --terminal reads the same commands from stdin.
void AddConsoleCommand(CLI::App& app, CommandContext& context);

}  // namespace naoxcs::client
