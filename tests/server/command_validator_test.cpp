#include "server/command_validator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace naoxcs::server {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

msg::HeadCommand Step(msg::Direction direction, double step = 0.1, double speed = 0.05) {
  msg::HeadCommand command;
  command.seq = 1;
  command.kind = msg::HeadCommandKind::kStep;
  command.direction = direction;
  command.step_rad = step;
  command.speed_rad_per_s = speed;
  return command;
}

TEST(CommandValidatorTest, StepsFollowNaoConventions) {
  const HeadLimits limits;
  const msg::HeadPose origin;
  EXPECT_DOUBLE_EQ(ValidateCommand(Step(msg::Direction::kUp), origin, limits).target.pitch_rad,
                   -0.1);
  EXPECT_DOUBLE_EQ(ValidateCommand(Step(msg::Direction::kDown), origin, limits).target.pitch_rad,
                   0.1);
  EXPECT_DOUBLE_EQ(ValidateCommand(Step(msg::Direction::kLeft), origin, limits).target.yaw_rad,
                   0.1);
  EXPECT_DOUBLE_EQ(ValidateCommand(Step(msg::Direction::kRight), origin, limits).target.yaw_rad,
                   -0.1);
  const Validation v = ValidateCommand(Step(msg::Direction::kUp), origin, limits);
  EXPECT_EQ(v.status, msg::CommandStatus::kOk);
  EXPECT_TRUE(v.reason.empty());
  EXPECT_DOUBLE_EQ(v.speed_rad_per_s, 0.05);
}

TEST(CommandValidatorTest, RejectsWhatMustNeverBeExecuted) {
  const HeadLimits limits;
  const msg::HeadPose origin;
  struct Case {
    msg::HeadCommand command;
    const char* reason_part;
  };
  msg::HeadCommand zero_seq = Step(msg::Direction::kUp);
  zero_seq.seq = 0;
  msg::HeadCommand unknown_kind = Step(msg::Direction::kUp);
  unknown_kind.kind = static_cast<msg::HeadCommandKind>(9);
  msg::HeadCommand unknown_direction = Step(static_cast<msg::Direction>(4));
  msg::HeadCommand nan_target;
  nan_target.seq = 2;
  nan_target.kind = msg::HeadCommandKind::kSetAngles;
  nan_target.target = {kNaN, 0.0};
  const Case cases[] = {
      {zero_seq, "seq"},
      {unknown_kind, "unknown command kind 9"},
      {unknown_direction, "unknown direction 4"},
      {Step(msg::Direction::kUp, kNaN), "step_rad is not finite"},
      {Step(msg::Direction::kUp, kInf), "step_rad is not finite"},
      {Step(msg::Direction::kUp, 0.0), "step_rad 0 outside"},
      {Step(msg::Direction::kUp, -0.1), "step_rad -0.1 outside"},
      {Step(msg::Direction::kUp, 1.5), "step_rad 1.5 outside"},
      {Step(msg::Direction::kUp, 0.1, kNaN), "speed_rad_per_s is not finite"},
      {Step(msg::Direction::kUp, 0.1, -kInf), "speed_rad_per_s is not finite"},
      {Step(msg::Direction::kUp, 0.1, 0.0), "speed_rad_per_s 0 outside"},
      {Step(msg::Direction::kUp, 0.1, 9.0), "speed_rad_per_s 9 outside"},
      // Below the minimum speed a paced move would hold the server for hours.
      {Step(msg::Direction::kUp, 1.0, 1e-6), "speed_rad_per_s 1e-06 outside [0.01, 8]"},
      {nan_target, "target angles are not finite"},
  };
  for (const Case& c : cases) {
    const Validation v = ValidateCommand(c.command, origin, limits);
    EXPECT_EQ(v.status, msg::CommandStatus::kRejected) << c.reason_part;
    EXPECT_NE(v.reason.find(c.reason_part), std::string::npos)
        << "reason '" << v.reason << "' should mention '" << c.reason_part << "'";
  }
}

TEST(CommandValidatorTest, ClampsTargetsToTheJointRange) {
  const HeadLimits limits;
  const msg::HeadPose near_top{0.0, limits.pitch_min_rad + 0.05};
  const Validation up = ValidateCommand(Step(msg::Direction::kUp), near_top, limits);
  EXPECT_EQ(up.status, msg::CommandStatus::kClamped);
  EXPECT_DOUBLE_EQ(up.target.pitch_rad, limits.pitch_min_rad);
  EXPECT_NE(up.reason.find("pitch"), std::string::npos);

  msg::HeadCommand far;
  far.seq = 3;
  far.kind = msg::HeadCommandKind::kSetAngles;
  far.target = {3.0, -3.0};
  const Validation v = ValidateCommand(far, {}, limits);
  EXPECT_EQ(v.status, msg::CommandStatus::kClamped);
  EXPECT_DOUBLE_EQ(v.target.yaw_rad, limits.yaw_max_rad);
  EXPECT_DOUBLE_EQ(v.target.pitch_rad, limits.pitch_min_rad);
  EXPECT_NE(v.reason.find("yaw"), std::string::npos);
  EXPECT_NE(v.reason.find("pitch"), std::string::npos);
}

TEST(CommandValidatorTest, NarrowsThePitchRangeByAYawTable) {
  HeadLimits limits;
  limits.pitch_range_by_yaw = {{-1.0, -0.2, 0.1}, {0.0, -0.6, 0.5}, {1.0, -0.2, 0.1}};
  // Interpolated between rows, held beyond the ends, and never wider than the fixed range.
  EXPECT_DOUBLE_EQ(PitchRangeAt(limits, 0.5).second, 0.3);
  EXPECT_DOUBLE_EQ(PitchRangeAt(limits, -0.5).first, -0.4);
  EXPECT_DOUBLE_EQ(PitchRangeAt(limits, 2.0).second, 0.1);
  EXPECT_DOUBLE_EQ(PitchRangeAt(limits, 0.0).first, std::max(-0.6, limits.pitch_min_rad));
  EXPECT_DOUBLE_EQ(PitchRangeAt(HeadLimits{}, 1.0).second, HeadLimits{}.pitch_max_rad);

  msg::HeadCommand command;
  command.seq = 4;
  command.kind = msg::HeadCommandKind::kSetAngles;
  command.target = {1.5, 0.3};
  command.speed_rad_per_s = 1.0;
  const Validation v = ValidateCommand(command, {}, limits);
  EXPECT_EQ(v.status, msg::CommandStatus::kClamped);
  EXPECT_DOUBLE_EQ(v.target.pitch_rad, 0.1);
  EXPECT_NE(v.reason.find("pitch 0.3 clamped to 0.1"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("at yaw 1.5"), std::string::npos) << v.reason;
}

TEST(CommandValidatorTest, ResetGoesHomeAndHaltStaysPut) {
  const HeadLimits limits;
  const msg::HeadPose pose{0.5, 0.2};
  msg::HeadCommand reset;
  reset.seq = 4;
  reset.kind = msg::HeadCommandKind::kReset;
  EXPECT_EQ(ValidateCommand(reset, pose, limits).target, msg::HeadPose{});
  msg::HeadCommand halt;
  halt.seq = 5;
  halt.kind = msg::HeadCommandKind::kHalt;
  halt.speed_rad_per_s = kNaN;  // irrelevant to a halt
  const Validation v = ValidateCommand(halt, pose, limits);
  EXPECT_EQ(v.status, msg::CommandStatus::kOk);
  EXPECT_EQ(v.target, pose);
}

}  // namespace
}  // namespace naoxcs::server
