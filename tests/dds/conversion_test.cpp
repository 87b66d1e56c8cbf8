#include "common/dds/conversion.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "common/dds/dds_error.hpp"

namespace naoxcs::dds {
namespace {

// Stores a value no enumerator has, as a peer could send it (casting it would be undefined).
template <typename Enum>
void StoreRaw(Enum& field, std::int32_t value) {
  static_assert(sizeof(Enum) == sizeof(value));
  std::memcpy(&field, &value, sizeof value);
}

msg::CameraFrame SmallFrame() {
  msg::CameraFrame frame;
  frame.seq = 7;
  frame.stamp_ns = -5;
  frame.width = 2;
  frame.height = 2;
  frame.encoding = msg::PixelEncoding::kRgb8;
  frame.step_bytes = 8;  // padded rows
  frame.pose = {0.25, -0.5};
  frame.answers_command_seq = 6;
  frame.pixels = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  return frame;
}

TEST(ConversionTest, CameraFrameRoundTripsAndBorrowsPixels) {
  const msg::CameraFrame frame = SmallFrame();
  naoxcs_CameraFrame wire{};
  ToWire(frame, wire);
  EXPECT_EQ(wire.pixels._buffer, frame.pixels.data());
  EXPECT_FALSE(wire.pixels._release);
  EXPECT_EQ(FromWire(wire), frame);
}

TEST(ConversionTest, FrameWhosePixelsDisagreeWithItsHeaderIsMalformed) {
  msg::CameraFrame frame = SmallFrame();
  frame.pixels.pop_back();
  naoxcs_CameraFrame wire{};
  ToWire(frame, wire);
  EXPECT_THROW(FromWire(wire), ConversionError);

  frame = SmallFrame();
  frame.step_bytes = 5;  // narrower than width * 3
  frame.pixels.resize(10);
  ToWire(frame, wire);
  EXPECT_THROW(FromWire(wire), ConversionError);
}

TEST(ConversionTest, EnumOutOfRangeIsMalformed) {
  naoxcs_HeadState state{};
  StoreRaw(state.status, 3);
  EXPECT_THROW(FromWire(state), ConversionError);

  naoxcs_ServerStatus status{};
  StoreRaw(status.clock_mode, 9);
  EXPECT_THROW(FromWire(status), ConversionError);

  naoxcs_EnvironmentChange change{};
  StoreRaw(change.kind, -1);
  EXPECT_THROW(FromWire(change), ConversionError);
}

TEST(ConversionTest, UnknownCommandKindPassesThroughForTheValidator) {
  naoxcs_HeadCommand wire{};
  wire.seq = 3;
  StoreRaw(wire.kind, 7);
  StoreRaw(wire.direction, 1000);
  const msg::HeadCommand command = FromWire(wire);
  EXPECT_EQ(static_cast<int>(command.kind), 7);
  EXPECT_EQ(static_cast<int>(command.direction), 255);  // saturated, still unknown
}

TEST(ConversionTest, NullStringsReadAsEmpty) {
  naoxcs_Speech speech{};
  speech.seq = 1;
  speech.text = nullptr;
  EXPECT_EQ(FromWire(speech).text, "");
}

TEST(ConversionTest, EveryOtherTypeRoundTrips) {
  const msg::HeadState state{12, {0.1, 0.2}, true, 44, msg::CommandStatus::kClamped, "yaw clamped"};
  naoxcs_HeadState state_wire{};
  ToWire(state, state_wire);
  EXPECT_EQ(FromWire(state_wire), state);

  msg::HeadCommand command;
  command.seq = 9;
  command.kind = msg::HeadCommandKind::kSetAngles;
  command.direction = msg::Direction::kLeft;
  command.step_rad = 0.3;
  command.speed_rad_per_s = 0.7;
  command.target = {-1.0, 0.4};
  naoxcs_HeadCommand command_wire{};
  ToWire(command, command_wire);
  EXPECT_EQ(FromWire(command_wire), command);

  const msg::EnvironmentChange change{
      5, msg::EnvironmentChangeKind::kScenario, 0.5, -0.25, "relearning", 77};
  naoxcs_EnvironmentChange change_wire{};
  ToWire(change, change_wire);
  EXPECT_EQ(FromWire(change_wire), change);

  msg::ServerStatus status;
  status.backend = "mock";
  status.capabilities = msg::kCapSpeech | msg::kCapSimulatedClock;
  status.clock_mode = msg::ClockMode::kSimulatedPaced;
  status.realtime_factor = 2.0;
  status.robot_time_ns = 123456789;
  status.frames_published = 10;
  status.commands_received = 11;
  status.commands_rejected = 2;
  status.commands_clamped = 3;
  status.malformed_messages = 4;
  status.last_change_seq = 5;
  status.last_change_outcome = msg::ChangeOutcome::kOperatorMustAct;
  status.last_change_detail = "turn the robot by 90 degrees";
  status.last_change_robot_time_ns = 99;
  status.driver = "missing: no publisher on rt/joint_states";
  naoxcs_ServerStatus status_wire{};
  ToWire(status, status_wire);
  EXPECT_EQ(FromWire(status_wire), status);

  msg::LearningProgress progress{"table2", 3, 17, true, true, 8, 1000.0, 40, 200, 36.5, "learned"};
  naoxcs_LearningProgress progress_wire{};
  ToWire(progress, progress_wire);
  EXPECT_EQ(FromWire(progress_wire), progress);
}

}  // namespace
}  // namespace naoxcs::dds
