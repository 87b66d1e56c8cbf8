#pragma once

#include <cstddef>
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

/// The largest scenario file read; the shipped ones are under 1 KiB.
inline constexpr std::size_t kMaxScenarioFileBytes = 1 << 20;

/// The longest scenario name.
inline constexpr std::size_t kMaxScenarioNameLength = 64;

/// Reads and parses a scenario file: a regular file of at most kMaxScenarioFileBytes (a FIFO or a
/// device is refused at once, without blocking). Errors never quote the file's first line, so a
/// file that is not a scenario does not leak its content. Throws ScenarioError.
Scenario LoadScenarioFile(const std::filesystem::path& path);

/// Where named scenarios live: $NAOXCS_SCENARIO_DIR if set, else the repository's sim/scenarios.
std::filesystem::path ScenarioDirectory();

/// True for a scenario name: 1 to kMaxScenarioNameLength characters of a-z, 0-9 and '-'.
bool IsScenarioName(std::string_view name);

/// Loads a scenario by name only ("two-left" -> <ScenarioDirectory()>/two-left.scenario); an
/// empty string means the default scenario. This is the function for names that come from
/// outside the process (an environment change over DDS or from the console): anything that is
/// not IsScenarioName() — a path, "..", a very long string — is refused without being quoted.
/// Throws ScenarioError, listing the known names when a name is not found.
Scenario LoadNamedScenario(std::string_view name);

/// Loads a scenario by name (LoadNamedScenario()) or, when `name_or_path` contains a '/' or ends
/// in ".scenario", from that file (LoadScenarioFile()). Only for the process's own command line
/// and tools: a path given here is trusted to be the operator's choice. Throws ScenarioError.
Scenario LoadScenario(const std::string& name_or_path);

/// The names of the scenarios in `directory`, sorted.
std::vector<std::string> ListScenarios(
    const std::filesystem::path& directory = ScenarioDirectory());

/// The scenario used when none is given.
inline constexpr std::string_view kDefaultScenario = "two-left";

}  // namespace naoxcs::sim
