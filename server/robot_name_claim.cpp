#include "server/robot_name_claim.hpp"

#include <unistd.h>

#include <algorithm>
#include <stdexcept>

#include "common/dds/participant.hpp"
#include "common/dds/robot_directory.hpp"
#include "server/robot_identity.hpp"

namespace naoxcs::server {

std::string ClaimRobotName(std::uint32_t domain, const std::string& requested,
                           std::string_view backend, std::chrono::milliseconds wait) {
  if (!requested.empty()) ValidateRobotName(requested);
  const dds::Participant participant(domain);
  dds::RobotDirectory directory(participant);
  const auto robots = directory.Discover(wait, wait);
  auto holder = [&](const std::string& name) {
    return std::find_if(robots.begin(), robots.end(),
                        [&](const msg::ServerStatus& s) { return s.robot_name == name; });
  };
  if (!requested.empty()) {
    if (const auto it = holder(requested); it != robots.end()) {
      throw std::runtime_error("robot name '" + requested + "' is taken on domain " +
                               std::to_string(domain) + " by the naoxcs-server on " + it->host +
                               " (backend " + it->backend +
                               (it->scenario.empty() ? "" : ", scenario " + it->scenario) +
                               "); choose another --robot-name");
    }
    return requested;
  }
  const std::string name = DefaultRobotName(backend);
  if (holder(name) == robots.end()) return name;
  const std::string suffix = "-" + std::to_string(getpid());
  return name.substr(0, 63 - suffix.size()) + suffix;
}

}  // namespace naoxcs::server
