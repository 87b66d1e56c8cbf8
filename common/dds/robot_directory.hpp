#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topic.hpp"
#include "common/messages.hpp"

namespace naoxcs::dds {

/// The robots on a domain, as their servers announce themselves: every naoxcs-server publishes
/// its server_status in the directory partition as well as in its own, so a client can list the
/// robots before it chose one, and a server can see whether its name is taken.
///
/// A robot counts as present while its status keeps arriving (servers republish it every 250 ms;
/// one silent for longer than qos::kStatusLease is gone).
class RobotDirectory {
 public:
  explicit RobotDirectory(const Participant& participant);

  /// Waits until every server whose status writer is matched has been heard from, at least
  /// `settle` (time for discovery to find the others) and at most `timeout`; returns the robots
  /// present, ordered by name.
  std::vector<msg::ServerStatus> Discover(std::chrono::milliseconds settle,
                                          std::chrono::milliseconds timeout);

  /// Waits at most `timeout` for the robot named `name`.
  std::optional<msg::ServerStatus> Find(const std::string& name, std::chrono::milliseconds timeout);

  /// Takes what arrived and returns the robots present now, ordered by name.
  std::vector<msg::ServerStatus> Present();

 private:
  struct Entry {
    msg::ServerStatus status;
    std::chrono::steady_clock::time_point heard;
  };
  void Poll();

  Partition partition_;
  Topic<msg::ServerStatus> topic_;
  Reader<msg::ServerStatus> reader_;
  std::map<std::string, Entry> robots_;
};

/// "3 robots on domain 0: nao-lab-1 (naoqi-ros2), sim-a (sim), sim-b (sim)".
std::string DescribeRobots(const std::vector<msg::ServerStatus>& robots, std::uint32_t domain);

}  // namespace naoxcs::dds
