#pragma once

#include <CLI/CLI.hpp>

#include "client/commands/command_context.hpp"

namespace naoxcs::client {

/// `naoxcs-client experiment --preset NAME --runs N --out DIR [--seed S] [--jobs J]
/// [--link dds|inprocess]`: reruns one of the paper's experiments (table2: Table II and Fig. 3;
/// relearn: Fig. 4), writing every run's records, the averaged curves, PNG plots and report.md.
void AddExperimentCommand(CLI::App& app, CommandContext& context);

}  // namespace naoxcs::client
