#pragma once

#include <vector>

#include "common/dds/ros2_messages.hpp"
#include "ros2_naoqi.h"

/// Conversion between the ROS 2 mirrors (common/dds/ros2_messages.hpp) and their generated C
/// structs, with the same contract as common/dds/conversion.hpp. Sequences of strings need an array
/// of pointers that outlives the C struct: ToWire() takes a `scratch` vector for it.
namespace naoxcs::dds {

/// Storage a ToWire() of a message with string sequences borrows; keep it alive with the struct.
struct WireScratch {
  std::vector<char*> strings;
};

void ToWire(const ros2::String& in, std_msgs_msg_dds__String_& out);
void ToWire(const ros2::Image& in, sensor_msgs_msg_dds__Image_& out);
void ToWire(const ros2::JointState& in, sensor_msgs_msg_dds__JointState_& out,
            WireScratch& scratch);
void ToWire(const ros2::JointAnglesWithSpeed& in,
            naoqi_bridge_msgs_msg_dds__JointAnglesWithSpeed_& out, WireScratch& scratch);

ros2::String FromWire(const std_msgs_msg_dds__String_& in);
ros2::Image FromWire(const sensor_msgs_msg_dds__Image_& in);
ros2::JointState FromWire(const sensor_msgs_msg_dds__JointState_& in);
ros2::JointAnglesWithSpeed FromWire(const naoqi_bridge_msgs_msg_dds__JointAnglesWithSpeed_& in);

}  // namespace naoxcs::dds
