// libFuzzer harness: the scenario parser (sim/scenario_file.hpp). Any text either parses or throws
// ScenarioError; what parses formats to text that parses back to the same scenario.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sim/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using naoxcs::sim::FormatScenario;
  using naoxcs::sim::ParseScenario;
  naoxcs::sim::Scenario scenario;
  try {
    scenario = ParseScenario({reinterpret_cast<const char*>(data), size}, "fuzz.scenario");
  } catch (const naoxcs::sim::ScenarioError&) {
    return 0;
  }
  // Outside the try: a scenario that was accepted but does not survive its own format is a bug.
  const std::string once = FormatScenario(scenario);
  if (FormatScenario(ParseScenario(once, "formatted.scenario")) != once) std::abort();
  return 0;
}
