#include "client/link/robot_selection.hpp"

#include <thread>

#include "client/link/robot_link.hpp"
#include "common/dds/robot_directory.hpp"

namespace naoxcs::client {
namespace {

// After the first robot answers, how long to listen for others before using it alone.
constexpr std::chrono::milliseconds kSettle{300};
constexpr std::chrono::milliseconds kSlice{100};

}  // namespace

std::string SelectRobot(const dds::Participant& participant, const std::string& wanted,
                        std::chrono::milliseconds timeout,
                        const std::function<bool()>& should_stop) {
  dds::RobotDirectory directory(participant);
  const std::uint32_t domain = participant.domain_id();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline -
                                                                 std::chrono::steady_clock::now());
  };
  for (;;) {
    if (should_stop && should_stop()) throw LinkError("interrupted while looking for robots");
    const auto slice = std::clamp(left(), std::chrono::milliseconds(0), kSlice);
    if (!wanted.empty()) {
      if (directory.Find(wanted, slice)) return wanted;
    } else {
      const auto robots = directory.Discover(kSettle, std::max(slice, kSettle));
      if (robots.size() == 1) return robots.front().robot_name;
      if (robots.size() > 1) {
        throw LinkError(dds::DescribeRobots(robots, domain) + "; choose one with --robot");
      }
    }
    if (left().count() <= 0) break;
  }
  const auto robots = directory.Present();
  if (!wanted.empty()) {
    throw LinkError("no robot named '" + wanted + "' answered within " +
                    std::to_string(timeout.count()) + " ms; " +
                    dds::DescribeRobots(robots, domain));
  }
  throw LinkError("no naoxcs-server answered on DDS domain " + std::to_string(domain) + " within " +
                  std::to_string(timeout.count()) +
                  " ms (is it running, on the same domain, with the same CYCLONEDDS_URI and "
                  "NAOXCS_DDS_TAG?)");
}

}  // namespace naoxcs::client
