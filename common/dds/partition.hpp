#pragma once

#include <dds/dds.h>

#include <string>

#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"

namespace naoxcs::dds {

/// A publisher and a subscriber of one participant in one DDS partition. Writers and readers
/// created from it only match peers in the same partition, so each robot's topics (the
/// partition named after the robot, RobotPartition()) never reach the clients of another robot,
/// and discovery filters them before a byte of a camera frame is sent.
class Partition {
 public:
  /// `name` must not contain the partition wildcards '*' or '?' (throws std::invalid_argument).
  Partition(const Participant& participant, std::string name);

  dds_entity_t publisher() const { return publisher_.handle(); }
  dds_entity_t subscriber() const { return subscriber_.handle(); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Entity publisher_;
  Entity subscriber_;
};

/// The partition of one robot's topics: "naoxcs.robot.<robot_name>".
std::string RobotPartition(const std::string& robot_name);

/// The partition every server also publishes its server_status in, for clients that look for
/// robots before they chose one.
inline constexpr const char* kDirectoryPartition = "naoxcs.directory";

}  // namespace naoxcs::dds
