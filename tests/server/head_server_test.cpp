#include "server/head_server.hpp"

#include <gtest/gtest.h>

#include <future>
#include <limits>
#include <thread>

#include "client/link/dds_robot_link.hpp"
#include "server/backends/mock_backend.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::server {
namespace {

using namespace std::chrono_literals;

constexpr auto kAnswerTimeout = 5s;

msg::HeadCommand Step(msg::Direction direction) {
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kStep;
  command.direction = direction;
  command.step_rad = 0.1;
  command.speed_rad_per_s = 0.05;
  return command;
}

// A HeadServer serving on its own thread, stopped and joined on destruction.
class RunningServer {
 public:
  explicit RunningServer(BackendOptions options = {}) {
    naoxcs::testing::IsolateDds();
    server_ =
        std::make_unique<HeadServer>(std::make_unique<MockBackend>(options), HeadServerOptions{});
    done_ = std::async(std::launch::async, [this] { server_->Run(); });
  }
  ~RunningServer() {
    server_->RequestStop();
    done_.get();
  }
  HeadServer& server() { return *server_; }
  /// Stops the server and rethrows whatever Run() threw.
  void Stop() {
    server_->RequestStop();
    done_.get();
    done_ = std::async(std::launch::deferred, [] {});
  }

 private:
  std::unique_ptr<HeadServer> server_;
  std::future<void> done_;
};

client::DdsRobotLink Connect() {
  return client::DdsRobotLink(client::DdsLinkOptions{0, 5000ms, {}});
}

TEST(HeadServerTest, AnswersEveryCommandWithItsFrameAndState) {
  RunningServer running;
  client::DdsRobotLink link = Connect();
  const msg::Direction walk[] = {msg::Direction::kLeft, msg::Direction::kLeft,
                                 msg::Direction::kDown, msg::Direction::kRight};
  msg::HeadPose expected;
  for (int i = 0; i < 40; ++i) {
    const msg::Direction direction = walk[i % 4];
    const client::StepResult result = link.Execute(Step(direction), kAnswerTimeout);
    ASSERT_EQ(result.frame.answers_command_seq, result.state.last_command_seq);
    ASSERT_EQ(result.state.last_command_seq, static_cast<std::uint64_t>(i + 1));
    if (direction == msg::Direction::kLeft) expected.yaw_rad += 0.1;
    if (direction == msg::Direction::kRight) expected.yaw_rad -= 0.1;
    if (direction == msg::Direction::kDown) expected.pitch_rad += 0.1;
    expected.pitch_rad = std::min(expected.pitch_rad, HeadLimits{}.pitch_max_rad);
    EXPECT_NEAR(result.state.pose.yaw_rad, expected.yaw_rad, 1e-9) << "step " << i;
    EXPECT_NEAR(result.frame.pose.pitch_rad, expected.pitch_rad, 1e-9) << "step " << i;
    EXPECT_EQ(result.frame.pixels.size(), 320u * 240u * 3u);
  }
}

TEST(HeadServerTest, RejectsBadCommandsAndTheSessionContinues) {
  RunningServer running;
  client::DdsRobotLink link = Connect();
  ASSERT_EQ(link.Execute(Step(msg::Direction::kLeft), kAnswerTimeout).state.status,
            msg::CommandStatus::kOk);
  msg::HeadCommand bad = Step(msg::Direction::kLeft);
  bad.speed_rad_per_s = std::numeric_limits<double>::quiet_NaN();
  const client::StepResult rejected = link.Execute(bad, kAnswerTimeout);
  EXPECT_EQ(rejected.state.status, msg::CommandStatus::kRejected);
  EXPECT_NE(rejected.state.reason.find("speed_rad_per_s"), std::string::npos);
  EXPECT_NEAR(rejected.frame.pose.yaw_rad, 0.1, 1e-9) << "rejected command moved the head";
  EXPECT_EQ(link.Execute(Step(msg::Direction::kRight), kAnswerTimeout).state.status,
            msg::CommandStatus::kOk);
  running.Stop();
  const msg::ServerStatus status = running.server().status();
  EXPECT_EQ(status.commands_received, 3u);
  EXPECT_EQ(status.commands_rejected, 1u);
  EXPECT_EQ(status.frames_published, 4u);  // the initial snapshot and one per command
}

TEST(HeadServerTest, ReportsEnvironmentChangeOutcomes) {
  RunningServer running;
  client::DdsRobotLink link = Connect();
  const msg::ServerStatus applied = link.RequestEnvironmentChange(
      {0, msg::EnvironmentChangeKind::kRotateBody, 1.57, 0.0, "", 0}, kAnswerTimeout);
  EXPECT_EQ(applied.last_change_outcome, msg::ChangeOutcome::kApplied);
  const msg::ServerStatus refused = link.RequestEnvironmentChange(
      {0, msg::EnvironmentChangeKind::kScenario, 0.0, 0.0, "", 0}, kAnswerTimeout);
  EXPECT_EQ(refused.last_change_outcome, msg::ChangeOutcome::kRejected);
  EXPECT_EQ(refused.last_change_seq, applied.last_change_seq + 1);
  EXPECT_EQ(refused.backend, "mock");
}

TEST(HeadServerTest, ALaterClientContinuesTheNumbering) {
  RunningServer running;
  {
    client::DdsRobotLink first = Connect();
    for (int i = 0; i < 3; ++i) first.Execute(Step(msg::Direction::kLeft), kAnswerTimeout);
  }
  client::DdsRobotLink second = Connect();
  // The transient-local frame answering command 3 must not pass as the answer to a new command.
  EXPECT_EQ(second.Execute(Step(msg::Direction::kRight), kAnswerTimeout).state.last_command_seq,
            4u);
}

TEST(HeadServerTest, StoppedServerEndsAPendingWaitWithLinkError) {
  auto running = std::make_unique<RunningServer>();
  client::DdsRobotLink link = Connect();
  link.Execute(Step(msg::Direction::kLeft), kAnswerTimeout);
  running.reset();  // deletes the server's entities: the client sees the matches go
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(link.Execute(Step(msg::Direction::kLeft), 30s), client::LinkError);
  // Far below the 30 s answer timeout: the link noticed the server leave.
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
}

TEST(HeadServerTest, ConstructorWithoutServerFailsWithinItsBound) {
  naoxcs::testing::IsolateDds();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(client::DdsRobotLink(client::DdsLinkOptions{0, 200ms, {}}), client::LinkError);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
}

TEST(HeadServerOptionsTest, ZeroStatusPeriodIsRefusedNamingTheField) {
  EXPECT_NO_THROW(HeadServerOptions{}.Validate());
  HeadServerOptions options;
  options.status_period = 0ms;
  options.executor.frame_timeout = 0ms;
  try {
    options.Validate();
    FAIL() << "a zero status period (a busy loop) was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("status_period_ms = 0"), std::string::npos) << e.what();
  }
  naoxcs::testing::IsolateDds();
  EXPECT_THROW(HeadServer(std::make_unique<MockBackend>(BackendOptions{}), options),
               std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::server
