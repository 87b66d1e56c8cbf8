#include "server/command_executor.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "server/backends/mock_backend.hpp"

namespace naoxcs::server {
namespace {

msg::HeadCommand Step(std::uint64_t seq, msg::Direction direction) {
  msg::HeadCommand command;
  command.seq = seq;
  command.kind = msg::HeadCommandKind::kStep;
  command.direction = direction;
  command.step_rad = 0.1;
  command.speed_rad_per_s = 0.05;
  return command;
}

class CommandExecutorTest : public ::testing::Test {
 protected:
  CommandExecutorTest() { backend_.Start(); }
  MockBackend backend_{BackendOptions{}};
  CommandExecutor executor_{backend_};
};

TEST_F(CommandExecutorTest, ExecutesAndAnswersWithATaggedFrame) {
  const CommandOutcome outcome = executor_.Execute(Step(1, msg::Direction::kLeft));
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kOk);
  EXPECT_EQ(outcome.state.last_command_seq, 1u);
  EXPECT_DOUBLE_EQ(outcome.state.pose.yaw_rad, 0.1);
  ASSERT_TRUE(outcome.frame.has_value());
  EXPECT_EQ(outcome.frame->answers_command_seq, 1u);
  EXPECT_EQ(outcome.frame->pose, outcome.state.pose);
  // 0.1 rad at 0.05 rad/s is 2 s of robot time, then one frame period.
  EXPECT_GE(outcome.state.stamp_ns, 2'000'000'000);
}

TEST_F(CommandExecutorTest, RejectedCommandIsCountedNotExecutedButAnswered) {
  executor_.Execute(Step(1, msg::Direction::kLeft));
  msg::HeadCommand bad = Step(2, msg::Direction::kLeft);
  bad.speed_rad_per_s = std::numeric_limits<double>::quiet_NaN();
  const CommandOutcome outcome = executor_.Execute(bad);
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kRejected);
  EXPECT_FALSE(outcome.state.reason.empty());
  EXPECT_DOUBLE_EQ(outcome.state.pose.yaw_rad, 0.1) << "a rejected command must not move";
  ASSERT_TRUE(outcome.frame.has_value());
  EXPECT_EQ(outcome.frame->answers_command_seq, 2u);
  const msg::ServerStatus status = executor_.Status();
  EXPECT_EQ(status.commands_received, 2u);
  EXPECT_EQ(status.commands_rejected, 1u);
  // The session goes on.
  EXPECT_EQ(executor_.Execute(Step(3, msg::Direction::kRight)).state.status,
            msg::CommandStatus::kOk);
}

TEST_F(CommandExecutorTest, ClampsAndCounts) {
  msg::HeadCommand far;
  far.seq = 1;
  far.kind = msg::HeadCommandKind::kSetAngles;
  far.speed_rad_per_s = 1.0;
  far.target = {5.0, 0.0};
  const CommandOutcome outcome = executor_.Execute(far);
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kClamped);
  EXPECT_DOUBLE_EQ(outcome.state.pose.yaw_rad, backend_.limits().yaw_max_rad);
  EXPECT_EQ(executor_.Status().commands_clamped, 1u);
}

TEST_F(CommandExecutorTest, RecordsEnvironmentChangesAndSpeech) {
  msg::EnvironmentChange change{7, msg::EnvironmentChangeKind::kRotateBody, 1.57, 0.0, "", 0};
  EXPECT_EQ(executor_.ApplyEnvironmentChange(change), msg::ChangeOutcome::kApplied);
  msg::ServerStatus status = executor_.Status();
  EXPECT_EQ(status.last_change_seq, 7u);
  EXPECT_EQ(status.last_change_outcome, msg::ChangeOutcome::kApplied);
  EXPECT_FALSE(status.last_change_detail.empty());

  change.seq = 8;
  change.kind = msg::EnvironmentChangeKind::kScenario;  // with no scenario name
  EXPECT_EQ(executor_.ApplyEnvironmentChange(change), msg::ChangeOutcome::kRejected);
  EXPECT_EQ(executor_.Status().last_change_seq, 8u);

  executor_.Say(msg::Speech{1, "please move the target"});
  ASSERT_EQ(backend_.spoken().size(), 1u);
  EXPECT_EQ(backend_.spoken()[0], "please move the target");
}

TEST_F(CommandExecutorTest, SnapshotAnswersTheLastExecutedCommand) {
  EXPECT_EQ(executor_.Snapshot().frame->answers_command_seq, 0u);
  executor_.Execute(Step(5, msg::Direction::kDown));
  EXPECT_EQ(executor_.Snapshot().state.last_command_seq, 5u);
}

}  // namespace
}  // namespace naoxcs::server

namespace naoxcs::server {
namespace {

// A robot whose joints refuse to move.
class StuckBackend final : public RobotBackend {
 public:
  std::string_view name() const override { return "stuck"; }
  std::uint32_t capabilities() const override { return 0; }
  HeadLimits limits() const override { return {}; }
  msg::ClockMode clock_mode() const override { return msg::ClockMode::kRobot; }
  void Start() override { ++starts; }
  void Stop() override { ++stops; }
  void MoveHeadTo(const msg::HeadPose&, double) override {
    throw std::runtime_error("joint stiffness is off");
  }
  void HaltHead() override {}
  HeadReading ReadHead() override { return {}; }
  std::optional<msg::CameraFrame> CaptureFrame(std::int64_t, std::chrono::milliseconds) override {
    msg::CameraFrame frame;
    frame.width = 1;
    frame.height = 1;
    frame.step_bytes = 3;
    frame.pixels.assign(3, 0);
    return frame;
  }
  std::int64_t NowNs() override { return 0; }
  void Say(std::string_view) override {}
  ChangeResult ApplyEnvironmentChange(const msg::EnvironmentChange&) override {
    return {msg::ChangeOutcome::kOperatorMustAct, "move the target by hand"};
  }
  int starts = 0;
  int stops = 0;
};

TEST(CommandExecutorFailureTest, BackendFailureIsAnsweredAsRejected) {
  StuckBackend backend;
  CommandExecutor executor(backend);
  const CommandOutcome outcome = executor.Execute(Step(1, msg::Direction::kUp));
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kRejected);
  EXPECT_NE(outcome.state.reason.find("joint stiffness is off"), std::string::npos);
  ASSERT_TRUE(outcome.frame.has_value());
  EXPECT_EQ(outcome.frame->answers_command_seq, 1u);
  EXPECT_EQ(executor.Status().commands_rejected, 1u);
}

TEST(CommandExecutorLifecycleTest, StopsWhatItStartedOnceAndNothingElse) {
  StuckBackend backend;
  { CommandExecutor never_started(backend); }
  EXPECT_EQ(backend.stops, 0) << "an executor stopped a backend it did not start";
  {
    CommandExecutor executor(backend);
    executor.StartBackend();
    executor.StartBackend();
    EXPECT_EQ(backend.starts, 1);
    executor.StopBackend();
    executor.StopBackend();
    EXPECT_EQ(backend.stops, 1);
    executor.StartBackend();
  }
  EXPECT_EQ(backend.starts, 2);
  EXPECT_EQ(backend.stops, 2) << "the destructor did not stop the started backend";
}

TEST(ExecutorOptionsTest, ValidateNamesEveryBadField) {
  EXPECT_NO_THROW(ExecutorOptions{}.Validate());
  ExecutorOptions bad;
  bad.motion_margin = std::chrono::milliseconds(-1);
  bad.frame_timeout = std::chrono::milliseconds(0);
  bad.realtime_factor = -2;
  try {
    bad.Validate();
    FAIL() << "bad executor options were accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (const char* field :
         {"motion_margin_ms = -1", "frame_timeout_ms = 0", "realtime_factor = -2"}) {
      EXPECT_NE(message.find(field), std::string::npos) << field << " missing in " << message;
    }
  }
  StuckBackend backend;
  EXPECT_THROW(CommandExecutor(backend, bad), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::server
