#include "client/link/in_process_robot_link.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "server/backends/mock_backend.hpp"

namespace naoxcs::client {
namespace {

TEST(InProcessRobotLinkTest, NumbersCommandsAndAnswersEachWithItsFrame) {
  InProcessRobotLink link(std::make_unique<server::MockBackend>(server::BackendOptions{}));
  ASSERT_TRUE(link.LatestFrame().has_value());
  for (std::uint64_t seq = 1; seq <= 5; ++seq) {
    msg::HeadCommand command;
    command.kind = msg::HeadCommandKind::kStep;
    command.direction = msg::Direction::kLeft;
    const StepResult result = link.Execute(command, std::chrono::milliseconds(100));
    EXPECT_EQ(result.state.last_command_seq, seq);
    EXPECT_EQ(result.frame.answers_command_seq, seq);
    EXPECT_NEAR(result.state.pose.yaw_rad, 0.1 * static_cast<double>(seq), 1e-9);
  }
  EXPECT_EQ(link.LatestFrame()->answers_command_seq, 5u);
}

TEST(InProcessRobotLinkTest, SharesTheServersValidation) {
  InProcessRobotLink link(std::make_unique<server::MockBackend>(server::BackendOptions{}));
  msg::HeadCommand bad;
  bad.kind = static_cast<msg::HeadCommandKind>(42);
  const StepResult result = link.Execute(bad, std::chrono::milliseconds(100));
  EXPECT_EQ(result.state.status, msg::CommandStatus::kRejected);
  EXPECT_NE(result.state.reason.find("unknown command kind 42"), std::string::npos);
  EXPECT_EQ(result.frame.answers_command_seq, 1u);
  EXPECT_EQ(link.LatestStatus()->commands_rejected, 1u);
}

TEST(InProcessRobotLinkTest, SpeechAndEnvironmentChangesReachTheBackend) {
  auto backend = std::make_unique<server::MockBackend>(server::BackendOptions{});
  server::MockBackend& mock = *backend;
  InProcessRobotLink link(std::move(backend));
  link.Say("hello");
  ASSERT_EQ(mock.spoken().size(), 1u);
  const msg::ServerStatus status =
      link.RequestEnvironmentChange({0, msg::EnvironmentChangeKind::kMoveTarget, 0.5, 0.1, "", 0},
                                    std::chrono::milliseconds(100));
  EXPECT_EQ(status.last_change_seq, 1u);
  EXPECT_EQ(status.last_change_outcome, msg::ChangeOutcome::kApplied);
  EXPECT_EQ(mock.changes().size(), 1u);
}

}  // namespace
}  // namespace naoxcs::client
