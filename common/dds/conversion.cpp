#include "common/dds/conversion.hpp"

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "common/dds/dds_error.hpp"
#include "common/dds/wire_strings.hpp"

namespace naoxcs::dds {
namespace {

using wire::Borrow;
using wire::Copy;

naoxcs_HeadPose ToWirePose(const msg::HeadPose& pose) {
  return naoxcs_HeadPose{pose.yaw_rad, pose.pitch_rad};
}

msg::HeadPose FromWirePose(const naoxcs_HeadPose& pose) {
  return msg::HeadPose{pose.yaw_rad, pose.pitch_rad};
}

// The value an enum field actually holds. A sample from the wire (or a peer's bug) may carry a
// value beyond the enumerators, which must not be loaded as the enum type itself.
template <typename Wire>
std::int64_t RawValue(const Wire& field) {
  static_assert(sizeof(Wire) == sizeof(std::int32_t));
  std::int32_t raw = 0;
  std::memcpy(&raw, &field, sizeof raw);
  return raw;
}

// Writes a domain enum into a generated enum field without forming an out-of-range enum value.
template <typename Wire, typename Enum>
void StoreEnum(Wire& field, Enum value) {
  static_assert(sizeof(Wire) == sizeof(std::int32_t));
  const auto raw = static_cast<std::int32_t>(value);
  std::memcpy(&field, &raw, sizeof raw);
}

// Enums travel as 32-bit values; anything beyond the last enumerator is malformed.
template <typename Enum, typename Wire>
Enum CheckedEnum(const Wire& field, Enum last, const char* field_name) {
  const std::int64_t raw = RawValue(field);
  if (raw < 0 || raw > static_cast<std::int64_t>(last)) {
    throw ConversionError(std::string(field_name) + " has unknown value " + std::to_string(raw));
  }
  return static_cast<Enum>(raw);
}

// Passes a raw enum through, saturating at the domain type's range, for the validator to judge.
template <typename Enum, typename Wire>
Enum RawEnum(const Wire& field) {
  const std::int64_t raw = RawValue(field);
  using Underlying = std::underlying_type_t<Enum>;
  constexpr auto kMax = static_cast<std::int64_t>(std::numeric_limits<Underlying>::max());
  return static_cast<Enum>(raw < 0 || raw > kMax ? kMax : raw);
}

}  // namespace

void ToWire(const msg::CameraFrame& in, naoxcs_CameraFrame& out) {
  out.seq = in.seq;
  out.stamp_ns = in.stamp_ns;
  out.width = in.width;
  out.height = in.height;
  StoreEnum(out.encoding, in.encoding);
  out.step_bytes = in.step_bytes;
  out.pose = ToWirePose(in.pose);
  out.answers_command_seq = in.answers_command_seq;
  out.pixels._maximum = static_cast<std::uint32_t>(in.pixels.size());
  out.pixels._length = static_cast<std::uint32_t>(in.pixels.size());
  out.pixels._buffer = const_cast<std::uint8_t*>(in.pixels.data());
  out.pixels._release = false;
}

msg::CameraFrame FromWire(const naoxcs_CameraFrame& in) {
  msg::CameraFrame out;
  out.seq = in.seq;
  out.stamp_ns = in.stamp_ns;
  out.width = in.width;
  out.height = in.height;
  out.encoding = CheckedEnum(in.encoding, msg::PixelEncoding::kRgb8, "camera.encoding");
  out.step_bytes = in.step_bytes;
  out.pose = FromWirePose(in.pose);
  out.answers_command_seq = in.answers_command_seq;
  const std::uint64_t row_bytes = std::uint64_t{in.width} * 3;
  const std::uint64_t expected = std::uint64_t{in.step_bytes} * in.height;
  if (in.step_bytes < row_bytes || in.pixels._length != expected) {
    throw ConversionError("camera frame " + std::to_string(in.seq) + " is " +
                          std::to_string(in.width) + "x" + std::to_string(in.height) +
                          " with step " + std::to_string(in.step_bytes) + " but carries " +
                          std::to_string(in.pixels._length) + " bytes");
  }
  out.pixels.assign(in.pixels._buffer, in.pixels._buffer + in.pixels._length);
  return out;
}

void ToWire(const msg::HeadState& in, naoxcs_HeadState& out) {
  out.stamp_ns = in.stamp_ns;
  out.pose = ToWirePose(in.pose);
  out.moving = in.moving;
  out.last_command_seq = in.last_command_seq;
  StoreEnum(out.status, in.status);
  out.reason = Borrow(in.reason);
}

msg::HeadState FromWire(const naoxcs_HeadState& in) {
  msg::HeadState out;
  out.stamp_ns = in.stamp_ns;
  out.pose = FromWirePose(in.pose);
  out.moving = in.moving;
  out.last_command_seq = in.last_command_seq;
  out.status = CheckedEnum(in.status, msg::CommandStatus::kRejected, "head_state.status");
  out.reason = Copy(in.reason);
  return out;
}

void ToWire(const msg::HeadCommand& in, naoxcs_HeadCommand& out) {
  out.seq = in.seq;
  StoreEnum(out.kind, in.kind);
  StoreEnum(out.direction, in.direction);
  out.step_rad = in.step_rad;
  out.speed_rad_per_s = in.speed_rad_per_s;
  out.target = ToWirePose(in.target);
  out.session_id = in.session_id;
}

msg::HeadCommand FromWire(const naoxcs_HeadCommand& in) {
  msg::HeadCommand out;
  out.seq = in.seq;
  out.kind = RawEnum<msg::HeadCommandKind>(in.kind);
  out.direction = RawEnum<msg::Direction>(in.direction);
  out.step_rad = in.step_rad;
  out.speed_rad_per_s = in.speed_rad_per_s;
  out.target = FromWirePose(in.target);
  out.session_id = in.session_id;
  return out;
}

void ToWire(const msg::Speech& in, naoxcs_Speech& out) {
  out.seq = in.seq;
  out.text = Borrow(in.text);
}

msg::Speech FromWire(const naoxcs_Speech& in) {
  return msg::Speech{in.seq, Copy(in.text)};
}

void ToWire(const msg::EnvironmentChange& in, naoxcs_EnvironmentChange& out) {
  out.seq = in.seq;
  StoreEnum(out.kind, in.kind);
  out.yaw_rad = in.yaw_rad;
  out.pitch_rad = in.pitch_rad;
  out.scenario = Borrow(in.scenario);
  out.seed = in.seed;
}

msg::EnvironmentChange FromWire(const naoxcs_EnvironmentChange& in) {
  msg::EnvironmentChange out;
  out.seq = in.seq;
  out.kind =
      CheckedEnum(in.kind, msg::EnvironmentChangeKind::kRandomize, "environment_change.kind");
  out.yaw_rad = in.yaw_rad;
  out.pitch_rad = in.pitch_rad;
  out.scenario = Copy(in.scenario);
  out.seed = in.seed;
  return out;
}

void ToWire(const msg::ServerStatus& in, naoxcs_ServerStatus& out) {
  out.backend = Borrow(in.backend);
  out.capabilities = in.capabilities;
  StoreEnum(out.clock_mode, in.clock_mode);
  out.realtime_factor = in.realtime_factor;
  out.robot_time_ns = in.robot_time_ns;
  out.frames_published = in.frames_published;
  out.commands_received = in.commands_received;
  out.commands_rejected = in.commands_rejected;
  out.commands_clamped = in.commands_clamped;
  out.malformed_messages = in.malformed_messages;
  out.last_change_seq = in.last_change_seq;
  StoreEnum(out.last_change_outcome, in.last_change_outcome);
  out.last_change_detail = Borrow(in.last_change_detail);
  out.last_change_robot_time_ns = in.last_change_robot_time_ns;
  out.robot_name = Borrow(in.robot_name);
  out.busy = in.busy;
  out.lease_holder = Borrow(in.lease_holder);
  out.scenario = Borrow(in.scenario);
  out.host = Borrow(in.host);
  out.commands_unleased = in.commands_unleased;
  out.commands_out_of_order = in.commands_out_of_order;
  out.commands_rate_limited = in.commands_rate_limited;
  out.texts_too_long = in.texts_too_long;
  out.samples_rejected = in.samples_rejected;
  out.samples_lost = in.samples_lost;
  out.incarnation = in.incarnation;
  out.driver = Borrow(in.driver);
}

msg::ServerStatus FromWire(const naoxcs_ServerStatus& in) {
  msg::ServerStatus out;
  out.backend = Copy(in.backend);
  out.capabilities = in.capabilities;
  out.clock_mode = CheckedEnum(in.clock_mode, msg::ClockMode::kRobot, "server_status.clock_mode");
  out.realtime_factor = in.realtime_factor;
  out.robot_time_ns = in.robot_time_ns;
  out.frames_published = in.frames_published;
  out.commands_received = in.commands_received;
  out.commands_rejected = in.commands_rejected;
  out.commands_clamped = in.commands_clamped;
  out.malformed_messages = in.malformed_messages;
  out.last_change_seq = in.last_change_seq;
  out.last_change_outcome = CheckedEnum(in.last_change_outcome, msg::ChangeOutcome::kRejected,
                                        "server_status.last_change_outcome");
  out.last_change_detail = Copy(in.last_change_detail);
  out.last_change_robot_time_ns = in.last_change_robot_time_ns;
  out.robot_name = Copy(in.robot_name);
  out.busy = in.busy;
  out.lease_holder = Copy(in.lease_holder);
  out.scenario = Copy(in.scenario);
  out.host = Copy(in.host);
  out.commands_unleased = in.commands_unleased;
  out.commands_out_of_order = in.commands_out_of_order;
  out.commands_rate_limited = in.commands_rate_limited;
  out.texts_too_long = in.texts_too_long;
  out.samples_rejected = in.samples_rejected;
  out.samples_lost = in.samples_lost;
  out.incarnation = in.incarnation;
  out.driver = Copy(in.driver);
  return out;
}

void ToWire(const msg::Lease& in, naoxcs_Lease& out) {
  out.session_id = in.session_id;
  out.holder = Borrow(in.holder);
}

msg::Lease FromWire(const naoxcs_Lease& in) {
  return msg::Lease{in.session_id, Copy(in.holder)};
}

void ToWire(const msg::LearningProgress& in, naoxcs_LearningProgress& out) {
  out.experiment = Borrow(in.experiment);
  out.run = in.run;
  out.trial = in.trial;
  out.exploit = in.exploit;
  out.reached_goal = in.reached_goal;
  out.steps = in.steps;
  out.payoff = in.payoff;
  out.macro_population = in.macro_population;
  out.micro_population = in.micro_population;
  out.robot_seconds = in.robot_seconds;
  out.framework_state = Borrow(in.framework_state);
}

msg::LearningProgress FromWire(const naoxcs_LearningProgress& in) {
  msg::LearningProgress out;
  out.experiment = Copy(in.experiment);
  out.run = in.run;
  out.trial = in.trial;
  out.exploit = in.exploit;
  out.reached_goal = in.reached_goal;
  out.steps = in.steps;
  out.payoff = in.payoff;
  out.macro_population = in.macro_population;
  out.micro_population = in.micro_population;
  out.robot_seconds = in.robot_seconds;
  out.framework_state = Copy(in.framework_state);
  return out;
}

}  // namespace naoxcs::dds
