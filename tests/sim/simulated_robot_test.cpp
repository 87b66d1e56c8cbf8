#include "sim/simulated_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "client/vision/red_grid_encoder.hpp"
#include "sim/scenario_file.hpp"

namespace naoxcs::sim {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

TEST(SimulatedRobotTest, ClockChargesMovesAndFrames) {
  SimulatedRobot robot(SimulatedRobotConfig{}, LoadScenario("two-left"));
  EXPECT_EQ(robot.now_ns(), 0);
  const auto outcome = robot.Step(msg::Direction::kLeft);
  EXPECT_EQ(outcome.end_ns, 2 * kSecond);
  EXPECT_EQ(robot.now_ns(), 2 * kSecond);
  const msg::CameraFrame frame = robot.Capture();
  EXPECT_EQ(frame.stamp_ns, 2 * kSecond + kSecond / 10);
  EXPECT_EQ(frame.seq, 1u);
  EXPECT_EQ(frame.width, 320u);
  EXPECT_EQ(frame.height, 240u);
  EXPECT_EQ(frame.step_bytes, 960u);
  EXPECT_EQ(frame.encoding, msg::PixelEncoding::kBgr8);
  EXPECT_EQ(frame.pixels.size(), 960u * 240u);
  EXPECT_NEAR(frame.pose.yaw_rad, 0.1, 1e-12);
  robot.Reset();
  EXPECT_EQ(robot.pose(), (msg::HeadPose{0.0, 0.0}));
  EXPECT_EQ(robot.now_ns(), 4 * kSecond + kSecond / 10);
}

TEST(SimulatedRobotTest, StepsAtTheLimitAreClamped) {
  SimulatedRobot robot(SimulatedRobotConfig{}, LoadScenario("two-left"));
  robot.MoveTo({0.0, 0.5}, 1.0);
  const auto outcome = robot.Step(msg::Direction::kDown);
  EXPECT_TRUE(outcome.clamped);
  EXPECT_DOUBLE_EQ(robot.pose().pitch_rad, 0.5149);
}

TEST(SimulatedRobotTest, PapersTwoLeftTask) {
  SimulatedRobot robot(SimulatedRobotConfig{}, LoadScenario("two-left"));
  const vision::RedGridEncoder encoder;
  EXPECT_EQ(encoder.Encode(robot.Capture()).ToString(), "000100000");
  robot.Step(msg::Direction::kLeft);
  EXPECT_FALSE(vision::IsGoal(encoder.Encode(robot.Capture())));
  robot.Step(msg::Direction::kLeft);
  const auto goal = encoder.Encode(robot.Capture());
  EXPECT_TRUE(vision::IsGoal(goal));
  EXPECT_EQ(vision::Reward(goal), 1000.0);
}

TEST(SimulatedRobotTest, EnvironmentChanges) {
  SimulatedRobot robot(SimulatedRobotConfig{}, LoadScenario("two-left"));
  const vision::RedGridEncoder encoder;
  // Turning the body left by one step's angle leaves one left step to the goal.
  msg::EnvironmentChange rotate;
  rotate.kind = msg::EnvironmentChangeKind::kRotateBody;
  rotate.yaw_rad = 0.1;
  EXPECT_EQ(robot.ApplyChange(rotate), "rotated the body by 0.100 rad (now 0.100 rad)");
  EXPECT_FALSE(vision::IsGoal(encoder.Encode(robot.RenderAt({0.0, 0.0}))));
  EXPECT_TRUE(vision::IsGoal(encoder.Encode(robot.RenderAt({0.1, 0.0}))));

  msg::EnvironmentChange move;
  move.kind = msg::EnvironmentChangeKind::kMoveTarget;
  move.yaw_rad = -0.3;
  move.pitch_rad = 0.2;
  EXPECT_NE(robot.ApplyChange(move).find("moved the target to yaw -0.300 rad"), std::string::npos);
  // Body turned 0.1 left: the target at world yaw -0.3 is centred by head yaw -0.4.
  EXPECT_EQ(encoder.Encode(robot.RenderAt({-0.4, 0.2})).ToString(), "000010000");

  msg::EnvironmentChange scenario;
  scenario.kind = msg::EnvironmentChangeKind::kScenario;
  scenario.scenario = "three-right";
  EXPECT_EQ(robot.ApplyChange(scenario), "switched to scenario three-right");
  EXPECT_EQ(robot.world().scenario().name, "three-right");
  scenario.scenario = "no-such";
  EXPECT_THROW(robot.ApplyChange(scenario), std::invalid_argument);

  msg::EnvironmentChange bad = move;
  bad.yaw_rad = std::nan("");
  EXPECT_THROW(robot.ApplyChange(bad), std::invalid_argument);
}

TEST(SimulatedRobotTest, RandomizeIsSeeded) {
  msg::EnvironmentChange randomize;
  randomize.kind = msg::EnvironmentChangeKind::kRandomize;
  randomize.seed = 17;
  SimulatedRobot a(SimulatedRobotConfig{}, LoadScenario("two-left"));
  SimulatedRobot b(SimulatedRobotConfig{}, LoadScenario("two-left"));
  EXPECT_EQ(a.ApplyChange(randomize), b.ApplyChange(randomize));
  const SceneObject& t = a.world().scenario().target;
  EXPECT_LE(std::abs(t.yaw_rad), 0.5);
  EXPECT_LE(std::abs(t.pitch_rad), 0.5);
  EXPECT_FALSE(std::abs(t.yaw_rad) < 0.3 && std::abs(t.pitch_rad) < 0.25);
  randomize.seed = 18;
  const std::string other = b.ApplyChange(randomize);
  EXPECT_NE(a.world().scenario().target, b.world().scenario().target) << other;
}

TEST(SimulatedRobotTest, SameSeedSameRun) {
  SimulatedRobotConfig config;
  config.seed = 9;
  SimulatedRobot a(config, LoadScenario("lighting-noise"));
  SimulatedRobot b(config, LoadScenario("lighting-noise"));
  for (const auto d : {msg::Direction::kRight, msg::Direction::kUp, msg::Direction::kRight}) {
    a.Step(d);
    b.Step(d);
    EXPECT_EQ(a.Capture(), b.Capture());
  }
}

TEST(SimulatedRobotTest, RefusesBadConfig) {
  SimulatedRobotConfig config;
  config.frame_rate_hz = 0.0;
  config.camera.height = 1;
  try {
    SimulatedRobot robot(config, LoadScenario("two-left"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frame_rate_hz=0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("height=1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace naoxcs::sim
