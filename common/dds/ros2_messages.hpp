#pragma once

#include <cstdint>
#include <string>
#include <vector>

/// Plain C++ mirrors of the ROS 2 messages naoqi_driver speaks (idl/ros2_naoqi.idl), for the
/// naoqi-ros2 backend. Field names follow the ROS .msg definitions.
namespace naoxcs::ros2 {

struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  friend bool operator==(const Time&, const Time&) = default;
};

struct Header {
  Time stamp;
  std::string frame_id;
  friend bool operator==(const Header&, const Header&) = default;
};

/// std_msgs/String.
struct String {
  std::string data;
  friend bool operator==(const String&, const String&) = default;
};

/// sensor_msgs/Image.
struct Image {
  Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string encoding;  ///< "rgb8", "bgr8", ...
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  ///< bytes per row
  std::vector<std::uint8_t> data;
  friend bool operator==(const Image&, const Image&) = default;
};

/// sensor_msgs/JointState.
struct JointState {
  Header header;
  std::vector<std::string> name;
  std::vector<double> position;
  std::vector<double> velocity;
  std::vector<double> effort;
  friend bool operator==(const JointState&, const JointState&) = default;
};

/// naoqi_bridge_msgs/JointAnglesWithSpeed.
struct JointAnglesWithSpeed {
  Header header;
  std::vector<std::string> joint_names;
  std::vector<float> joint_angles;
  float speed = 0.0f;  ///< fraction of the maximum joint velocity, (0, 1]
  std::uint8_t relative = 0;
  friend bool operator==(const JointAnglesWithSpeed&, const JointAnglesWithSpeed&) = default;
};

}  // namespace naoxcs::ros2
