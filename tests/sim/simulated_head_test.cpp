#include "sim/simulated_head.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace naoxcs::sim {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

TEST(SimulatedHeadTest, DefaultsAreNaoLimits) {
  const HeadConfig c;
  EXPECT_DOUBLE_EQ(c.yaw_min_rad, -2.0857);
  EXPECT_DOUBLE_EQ(c.yaw_max_rad, 2.0857);
  EXPECT_DOUBLE_EQ(c.pitch_min_rad, -0.6720);
  EXPECT_DOUBLE_EQ(c.pitch_max_rad, 0.5149);
  EXPECT_DOUBLE_EQ(c.step_rad, 0.1);
  EXPECT_DOUBLE_EQ(c.speed_rad_per_s, 0.05);
}

TEST(SimulatedHeadTest, StepsFollowNaoConventions) {
  const msg::HeadPose origin{};
  EXPECT_EQ(SimulatedHead::StepFrom(origin, msg::Direction::kLeft, 0.1), (msg::HeadPose{0.1, 0}));
  EXPECT_EQ(SimulatedHead::StepFrom(origin, msg::Direction::kRight, 0.1), (msg::HeadPose{-0.1, 0}));
  EXPECT_EQ(SimulatedHead::StepFrom(origin, msg::Direction::kUp, 0.1), (msg::HeadPose{0, -0.1}));
  EXPECT_EQ(SimulatedHead::StepFrom(origin, msg::Direction::kDown, 0.1), (msg::HeadPose{0, 0.1}));
}

TEST(SimulatedHeadTest, StepTakesTwoSecondsAtPaperSpeed) {
  SimulatedHead head;
  const auto outcome = head.BeginMove({0.1, 0.0}, 0.05, 5 * kSecond);
  EXPECT_FALSE(outcome.clamped);
  EXPECT_EQ(outcome.start_ns, 5 * kSecond);
  EXPECT_EQ(outcome.end_ns, 7 * kSecond);
  EXPECT_TRUE(head.MovingAt(6 * kSecond));
  EXPECT_FALSE(head.MovingAt(7 * kSecond));
  // Halfway through, the yaw joint has done half the step.
  EXPECT_NEAR(head.PoseAt(6 * kSecond).yaw_rad, 0.05, 1e-12);
  EXPECT_EQ(head.PoseAt(8 * kSecond), (msg::HeadPose{0.1, 0.0}));
}

TEST(SimulatedHeadTest, JointsMoveTogetherEachAtTheSpeed) {
  SimulatedHead head;
  const auto outcome = head.BeginMove({0.4, -0.1}, 0.1, 0);
  EXPECT_EQ(outcome.end_ns, 4 * kSecond);  // the longer joint sets the time
  const auto at1 = head.PoseAt(1 * kSecond);
  EXPECT_NEAR(at1.yaw_rad, 0.1, 1e-12);
  EXPECT_NEAR(at1.pitch_rad, -0.1, 1e-12);  // pitch already there
  const auto at2 = head.PoseAt(2 * kSecond);
  EXPECT_NEAR(at2.pitch_rad, -0.1, 1e-12);
}

TEST(SimulatedHeadTest, ClampsToTheJointRange) {
  SimulatedHead head;
  const auto outcome = head.BeginMove({3.0, -1.0}, 1.0, 0);
  EXPECT_TRUE(outcome.clamped);
  EXPECT_DOUBLE_EQ(outcome.target.yaw_rad, 2.0857);
  EXPECT_DOUBLE_EQ(outcome.target.pitch_rad, -0.6720);
  EXPECT_TRUE(head.InRange(head.PoseAt(outcome.end_ns)));
  EXPECT_FALSE(head.InRange({0.0, 0.6}));
  EXPECT_TRUE(head.InRange({-2.0857, 0.5149}));
}

TEST(SimulatedHeadTest, HaltStopsWhereTheHeadIs) {
  SimulatedHead head;
  head.BeginMove({0.2, 0.0}, 0.05, 0);
  head.HaltAt(1 * kSecond);
  EXPECT_FALSE(head.MovingAt(1 * kSecond));
  EXPECT_NEAR(head.PoseAt(10 * kSecond).yaw_rad, 0.05, 1e-12);
  // A new move starts from there.
  const auto outcome = head.BeginMove({0.0, 0.0}, 0.05, 2 * kSecond);
  EXPECT_EQ(outcome.end_ns, 3 * kSecond);
}

TEST(SimulatedHeadTest, RefusesBadMovesAndConfig) {
  SimulatedHead head;
  EXPECT_THROW(head.BeginMove({0.0, 0.0}, 0.0, 0), std::invalid_argument);
  EXPECT_THROW(head.BeginMove({0.0, 0.0}, -1.0, 0), std::invalid_argument);
  EXPECT_THROW(head.BeginMove({std::nan(""), 0.0}, 1.0, 0), std::invalid_argument);
  HeadConfig bad;
  bad.yaw_min_rad = 1.0;
  bad.yaw_max_rad = -1.0;
  bad.speed_rad_per_s = 0.0;
  try {
    SimulatedHead h(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("yaw_min_rad"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("speed_rad_per_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace naoxcs::sim
