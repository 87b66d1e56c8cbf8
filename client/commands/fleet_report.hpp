#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "client/commands/fleet_runner.hpp"

namespace naoxcs::client {

/// Appends a "Robots" section to report.md (rewritten atomically): which robots ran the runs and
/// every run that was reassigned because its robot vanished.
void AppendFleetSection(const std::filesystem::path& report, const std::vector<std::string>& robots,
                        const FleetOutcome& fleet);

}  // namespace naoxcs::client
