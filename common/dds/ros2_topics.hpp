#pragma once

#include <dds/dds.h>

#include <type_traits>

#include "common/dds/dds_error.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/ros2_conversion.hpp"
#include "common/dds/topic_traits.hpp"

/// The ROS 2 topics naoqi_driver uses, as naoxcs::dds topics: the mirrors of
/// common/dds/ros2_messages.hpp plug into Topic<>, Reader<> and Publish() below. Names are the
/// driver's defaults with ROS 2's "rt/" prefix; Topic<> takes another name for a namespaced driver.
namespace naoxcs::dds {

namespace qos {

/// Subscribing to a ROS 2 sensor stream: best effort matches both reliable and best-effort
/// publishers, and only the newest sample matters.
Qos RosSensor();

/// Publishing ROS 2 commands: ROS's default profile (reliable, volatile, keep-last 10).
Qos RosCommand();

}  // namespace qos

#define NAOXCS_ROS2_TOPIC(Message, CType, topic_name, profile)                  \
  template <>                                                                   \
  struct TopicTraits<ros2::Message> {                                           \
    using Wire = CType;                                                         \
    static constexpr const char* kName = topic_name;                            \
    static const dds_topic_descriptor_t* descriptor() { return &CType##_desc; } \
    static Qos DefaultQos() { return profile; }                                 \
  };

NAOXCS_ROS2_TOPIC(Image, sensor_msgs_msg_dds__Image_, "rt/camera/front/image_raw", qos::RosSensor())
NAOXCS_ROS2_TOPIC(JointState, sensor_msgs_msg_dds__JointState_, "rt/joint_states", qos::RosSensor())
NAOXCS_ROS2_TOPIC(JointAnglesWithSpeed, naoqi_bridge_msgs_msg_dds__JointAnglesWithSpeed_,
                  "rt/joint_angles", qos::RosCommand())
NAOXCS_ROS2_TOPIC(String, std_msgs_msg_dds__String_, "rt/speech", qos::RosCommand())

#undef NAOXCS_ROS2_TOPIC

/// Writes one ROS 2 message on `writer` (a Cyclone writer of its topic), converting it without
/// copying the payload.
template <typename Message>
void Publish(dds_entity_t writer, const Message& message) {
  typename TopicTraits<Message>::Wire wire{};
  WireScratch scratch;
  if constexpr (requires { ToWire(message, wire, scratch); }) {
    ToWire(message, wire, scratch);
  } else {
    ToWire(message, wire);
  }
  Check(dds_write(writer, &wire), "write ROS 2 message");
}

}  // namespace naoxcs::dds
