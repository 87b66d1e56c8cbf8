#pragma once

#include <string>
#include <string_view>

namespace naoxcs::msg {

/// The scenario name of an EnvironmentChange (kind kScenario) that takes a simulated robot back to
/// the photograph it was started with (naoxcs-server --world-image), the body turned back to its
/// initial orientation. A sim backend without a photograph rejects it.
inline constexpr std::string_view kWorldImageScenario = "world-image";

/// How a server started with the photograph `file` names its world in ServerStatus::scenario:
/// "world-image:FILE".
inline std::string WorldImageScenarioName(std::string_view file) {
  return std::string(kWorldImageScenario) + ":" + std::string(file);
}

/// A ServerStatus::scenario read back: whether it names a photograph world ("world-image" or
/// "world-image:FILE"), and the file when it is given.
struct WorldImageName {
  bool photo = false;
  std::string file;
};

inline WorldImageName ParseWorldImageScenario(std::string_view scenario) {
  if (!scenario.starts_with(kWorldImageScenario)) return {};
  const std::string_view rest = scenario.substr(kWorldImageScenario.size());
  if (rest.empty()) return {true, {}};
  if (rest.front() != ':') return {};
  return {true, std::string(rest.substr(1))};
}

}  // namespace naoxcs::msg
