#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario.hpp"

namespace naoxcs::sim {

/// A scenario file could not be read or is malformed. what() names the file and, where there is
/// one, the line: "sim/scenarios/x.scenario:12: unknown key 'radius' in [target]".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a scenario in the format of docs/scenarios.md. `source` names the text in errors
/// (usually the file path). Throws ScenarioError.
Scenario ParseScenario(std::string_view text, const std::string& source);

/// Writes `scenario` in the same format (ParseScenario() reads it back unchanged).
std::string FormatScenario(const Scenario& scenario);

/// Reads and parses a scenario file. Throws ScenarioError.
Scenario LoadScenarioFile(const std::filesystem::path& path);

/// Where named scenarios live: $NAOXCS_SCENARIO_DIR if set, else the repository's sim/scenarios.
std::filesystem::path ScenarioDirectory();

/// Loads a scenario by name ("two-left" -> <ScenarioDirectory()>/two-left.scenario) or, when
/// `name_or_path` contains a '/' or ends in ".scenario", from that file. An empty string means
/// the default scenario, "two-left". Throws ScenarioError, listing the known names when a name is
/// not found.
Scenario LoadScenario(const std::string& name_or_path);

/// The names of the scenarios in `directory`, sorted.
std::vector<std::string> ListScenarios(
    const std::filesystem::path& directory = ScenarioDirectory());

/// The scenario used when none is given.
inline constexpr std::string_view kDefaultScenario = "two-left";

}  // namespace naoxcs::sim
