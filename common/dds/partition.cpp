#include "common/dds/partition.hpp"

#include <stdexcept>

#include "common/dds/dds_error.hpp"
#include "common/dds/qos.hpp"

namespace naoxcs::dds {
namespace {

Qos PartitionQos(const std::string& name) {
  if (name.find_first_of("*?") != std::string::npos) {
    throw std::invalid_argument("DDS partition '" + name + "' must not contain '*' or '?'");
  }
  Qos qos;
  dds_qset_partition1(qos.get(), name.c_str());
  return qos;
}

}  // namespace

Partition::Partition(const Participant& participant, std::string name)
    : name_(std::move(name)),
      publisher_(
          Check(dds_create_publisher(participant.handle(), PartitionQos(name_).get(), nullptr),
                "create publisher in partition " + name_)),
      subscriber_(
          Check(dds_create_subscriber(participant.handle(), PartitionQos(name_).get(), nullptr),
                "create subscriber in partition " + name_)) {}

std::string RobotPartition(const std::string& robot_name) {
  return "naoxcs.robot." + robot_name;
}

}  // namespace naoxcs::dds
