#include "common/dds/ros2_conversion.hpp"

#include <cstdint>
#include <string>

#include "common/dds/dds_error.hpp"
#include "common/dds/wire_strings.hpp"

namespace naoxcs::dds {
namespace {

using wire::Borrow;
using wire::Copy;

std_msgs_msg_dds__Header_ ToWireHeader(const ros2::Header& in) {
  std_msgs_msg_dds__Header_ out{};
  out.stamp.sec = in.stamp.sec;
  out.stamp.nanosec = in.stamp.nanosec;
  out.frame_id = Borrow(in.frame_id);
  return out;
}

ros2::Header FromWireHeader(const std_msgs_msg_dds__Header_& in) {
  return ros2::Header{ros2::Time{in.stamp.sec, in.stamp.nanosec}, Copy(in.frame_id)};
}

// Points a generated sequence at a vector's storage without copying or releasing it.
template <typename Sequence, typename T>
void BorrowSequence(const std::vector<T>& in, Sequence& out) {
  out._maximum = static_cast<std::uint32_t>(in.size());
  out._length = static_cast<std::uint32_t>(in.size());
  out._buffer = const_cast<T*>(in.data());
  out._release = false;
}

template <typename Sequence>
void BorrowStrings(const std::vector<std::string>& in, Sequence& out, WireScratch& scratch) {
  scratch.strings.clear();
  for (const std::string& text : in) scratch.strings.push_back(Borrow(text));
  BorrowSequence(scratch.strings, out);
}

template <typename T, typename Sequence>
std::vector<T> CopySequence(const Sequence& in) {
  if (in._length > 0 && in._buffer == nullptr) throw ConversionError("sequence without a buffer");
  return std::vector<T>(in._buffer, in._buffer + in._length);
}

template <typename Sequence>
std::vector<std::string> CopyStrings(const Sequence& in) {
  std::vector<std::string> out;
  out.reserve(in._length);
  for (std::uint32_t i = 0; i < in._length; ++i) out.push_back(Copy(in._buffer[i]));
  return out;
}

}  // namespace

void ToWire(const ros2::String& in, std_msgs_msg_dds__String_& out) {
  out.data = Borrow(in.data);
}

ros2::String FromWire(const std_msgs_msg_dds__String_& in) {
  return ros2::String{Copy(in.data)};
}

void ToWire(const ros2::Image& in, sensor_msgs_msg_dds__Image_& out) {
  out.header = ToWireHeader(in.header);
  out.height = in.height;
  out.width = in.width;
  out.encoding = Borrow(in.encoding);
  out.is_bigendian = in.is_bigendian;
  out.step = in.step;
  BorrowSequence(in.data, out.data);
}

ros2::Image FromWire(const sensor_msgs_msg_dds__Image_& in) {
  ros2::Image out;
  out.header = FromWireHeader(in.header);
  out.height = in.height;
  out.width = in.width;
  out.encoding = Copy(in.encoding);
  out.is_bigendian = in.is_bigendian;
  out.step = in.step;
  const std::uint64_t expected = std::uint64_t{in.step} * in.height;
  if (in.step < in.width || in.data._length != expected) {
    throw ConversionError("image " + std::to_string(in.width) + "x" + std::to_string(in.height) +
                          " with step " + std::to_string(in.step) + " carries " +
                          std::to_string(in.data._length) + " bytes");
  }
  out.data = CopySequence<std::uint8_t>(in.data);
  return out;
}

void ToWire(const ros2::JointState& in, sensor_msgs_msg_dds__JointState_& out,
            WireScratch& scratch) {
  out.header = ToWireHeader(in.header);
  BorrowStrings(in.name, out.name, scratch);
  BorrowSequence(in.position, out.position);
  BorrowSequence(in.velocity, out.velocity);
  BorrowSequence(in.effort, out.effort);
}

ros2::JointState FromWire(const sensor_msgs_msg_dds__JointState_& in) {
  ros2::JointState out;
  out.header = FromWireHeader(in.header);
  out.name = CopyStrings(in.name);
  out.position = CopySequence<double>(in.position);
  out.velocity = CopySequence<double>(in.velocity);
  out.effort = CopySequence<double>(in.effort);
  if (out.position.size() != out.name.size()) {
    throw ConversionError("joint_states has " + std::to_string(out.name.size()) + " names but " +
                          std::to_string(out.position.size()) + " positions");
  }
  return out;
}

void ToWire(const ros2::JointAnglesWithSpeed& in,
            naoqi_bridge_msgs_msg_dds__JointAnglesWithSpeed_& out, WireScratch& scratch) {
  out.header = ToWireHeader(in.header);
  BorrowStrings(in.joint_names, out.joint_names, scratch);
  BorrowSequence(in.joint_angles, out.joint_angles);
  out.speed = in.speed;
  out.relative = in.relative;
}

ros2::JointAnglesWithSpeed FromWire(const naoqi_bridge_msgs_msg_dds__JointAnglesWithSpeed_& in) {
  ros2::JointAnglesWithSpeed out;
  out.header = FromWireHeader(in.header);
  out.joint_names = CopyStrings(in.joint_names);
  out.joint_angles = CopySequence<float>(in.joint_angles);
  out.speed = in.speed;
  out.relative = in.relative;
  if (out.joint_angles.size() != out.joint_names.size()) {
    throw ConversionError("joint_angles has " + std::to_string(out.joint_names.size()) +
                          " names but " + std::to_string(out.joint_angles.size()) + " angles");
  }
  return out;
}

}  // namespace naoxcs::dds
