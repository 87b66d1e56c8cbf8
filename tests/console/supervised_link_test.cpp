#include "client/console/supervised_link.hpp"

#include <gtest/gtest.h>

#include <future>

#include "tests/console/fake_robot.hpp"

namespace naoxcs::console {
namespace {

msg::HeadCommand Step(msg::Direction d) {
  msg::HeadCommand c;
  c.direction = d;
  return c;
}

TEST(SupervisedLinkTest, PassesCommandsThroughAndMeasuresThem) {
  testing::FakeRobotLink robot;
  SupervisedLink link(robot);
  const client::StepResult r = link.Execute(Step(msg::Direction::kLeft), std::chrono::seconds(1));
  EXPECT_NEAR(r.state.pose.yaw_rad, 0.1, 1e-12);
  const LinkFigures f = link.figures();
  EXPECT_EQ(f.commands, 1u);
  EXPECT_GE(f.last_latency_ms, 0.0);
  ASSERT_TRUE(link.LatestHeadState());
  EXPECT_NEAR(link.LatestHeadState()->pose.yaw_rad, 0.1, 1e-12);
  ASSERT_TRUE(link.LatestFrame());
  EXPECT_EQ(link.LatestFrame()->seq, r.frame.seq);
}

TEST(SupervisedLinkTest, HaltBlocksEveryMoveUntilReleased) {
  testing::FakeRobotLink robot;
  SupervisedLink link(robot);
  ASSERT_TRUE(link.Halt(std::chrono::seconds(1)));
  EXPECT_TRUE(link.halted());
  EXPECT_THROW(link.Execute(Step(msg::Direction::kUp), std::chrono::seconds(1)), client::LinkError);
  EXPECT_EQ(robot.commands().size(), 1u) << "only the halt reached the robot";
  EXPECT_EQ(robot.commands()[0].kind, msg::HeadCommandKind::kHalt);
  link.Release();
  EXPECT_NO_THROW(link.Execute(Step(msg::Direction::kUp), std::chrono::seconds(1)));
}

TEST(SupervisedLinkTest, HaltFollowsTheMoveInFlightAndNothingElseDoes) {
  testing::FakeRobotLink robot;
  robot.set_delay(std::chrono::milliseconds(200));
  SupervisedLink link(robot);
  auto move = std::async(std::launch::async, [&] {
    return link.Execute(Step(msg::Direction::kUp), std::chrono::seconds(5));
  });
  ASSERT_TRUE(testing::WaitFor([&] { return robot.commands().size() == 1; }));
  auto halt = std::async(std::launch::async, [&] { return link.Halt(std::chrono::seconds(5)); });
  ASSERT_TRUE(testing::WaitFor([&] { return link.halted(); })) << "the stop engages at once";
  EXPECT_THROW(link.Execute(Step(msg::Direction::kDown), std::chrono::seconds(1)),
               client::LinkError);
  move.get();
  ASSERT_TRUE(halt.get());
  const auto commands = robot.commands();
  ASSERT_EQ(commands.size(), 2u) << "only the move in flight and the halt reached the robot";
  EXPECT_EQ(commands[1].kind, msg::HeadCommandKind::kHalt);
}

TEST(SupervisedLinkTest, ErrorsAreCountedAndRethrown) {
  testing::FakeRobotLink robot;
  robot.set_fail(true);
  SupervisedLink link(robot);
  EXPECT_THROW(link.Execute(Step(msg::Direction::kUp), std::chrono::milliseconds(10)),
               client::LinkError);
  EXPECT_EQ(link.figures().link_errors, 1u);
  EXPECT_NE(link.figures().last_error.find("no answer"), std::string::npos);
}

}  // namespace
}  // namespace naoxcs::console
