#include "client/commands/fleet_report.hpp"

#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"

namespace naoxcs::client {

void AppendFleetSection(const std::filesystem::path& report, const std::vector<std::string>& robots,
                        const FleetOutcome& fleet) {
  std::ostringstream text;
  {
    std::ifstream in(report);
    text << in.rdbuf();
  }
  text << "\n## Robots\n\nThe runs were spread over " << robots.size() << " robots over DDS, one "
       << "run per robot at a time, each with the seed of a one-server run:";
  for (std::size_t i = 0; i < robots.size(); ++i) text << (i == 0 ? " " : ", ") << robots[i];
  text << ".\n\n";
  if (fleet.reassigned.empty()) {
    text << "No run was reassigned.\n";
  } else {
    text << fleet.reassigned.size() << " runs were reassigned:\n\n";
    for (const std::string& r : fleet.reassigned) text << "- " << r << "\n";
  }
  WriteFileAtomically(report, text.str());
}

}  // namespace naoxcs::client
