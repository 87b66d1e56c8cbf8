// The contract both RobotLinks keep, so the controller cannot tell them apart: DdsRobotLink
// against a HeadServer on this process's loopback DDS, and InProcessRobotLink, both over the mock
// backend. Moves, clamps, rejections, the frame that answers each command, halting and the
// outcome of an environment change.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include "client/link/dds_robot_link.hpp"
#include "client/link/in_process_robot_link.hpp"
#include "server/backends/mock_backend.hpp"
#include "server/head_server.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::client {
namespace {

using namespace std::chrono_literals;

// Generous for a sanitizer build on a busy machine; an answer takes milliseconds.
constexpr auto kAnswerTimeout = 10s;

// A HeadServer over the mock backend serving on its own thread, stopped and joined on
// destruction, and a DdsRobotLink connected to it.
class DdsLinkToHeadServer {
 public:
  DdsLinkToHeadServer()
      : server_((naoxcs::testing::IsolateDds(),
                 std::make_unique<server::HeadServer>(
                     std::make_unique<server::MockBackend>(server::BackendOptions{}),
                     server::HeadServerOptions{}))),
        done_(std::async(std::launch::async, [this] { server_->Run(); })),
        link_(DdsLinkOptions{0, kAnswerTimeout, {}}) {}
  ~DdsLinkToHeadServer() {
    server_->RequestStop();
    done_.get();
  }
  RobotLink& link() { return link_; }

 private:
  std::unique_ptr<server::HeadServer> server_;
  std::future<void> done_;
  DdsRobotLink link_;
};

class RobotLinkContractTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "dds") {
      dds_ = std::make_unique<DdsLinkToHeadServer>();
      link_ = &dds_->link();
    } else {
      in_process_ = std::make_unique<InProcessRobotLink>(
          std::make_unique<server::MockBackend>(server::BackendOptions{}));
      link_ = in_process_.get();
    }
  }

  StepResult Execute(msg::HeadCommand command) { return link_->Execute(command, kAnswerTimeout); }

  StepResult SetAngles(double yaw, double pitch, double speed = 2.0) {
    msg::HeadCommand command;
    command.kind = msg::HeadCommandKind::kSetAngles;
    command.target = {yaw, pitch};
    command.speed_rad_per_s = speed;
    return Execute(command);
  }

  // The newest status once it shows `rejected` rejected commands (a DDS status may trail the
  // answer by a publication); fails after a bounded wait.
  msg::ServerStatus StatusWithRejected(std::uint64_t rejected) {
    const auto deadline = std::chrono::steady_clock::now() + kAnswerTimeout;
    std::optional<msg::ServerStatus> status = link_->LatestStatus();
    while ((!status || status->commands_rejected < rejected) &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(5ms);
      status = link_->LatestStatus();
    }
    EXPECT_TRUE(status.has_value()) << GetParam() << ": no server status";
    return status.value_or(msg::ServerStatus{});
  }

  static void ExpectAnswered(const StepResult& result) {
    EXPECT_EQ(result.frame.answers_command_seq, result.state.last_command_seq);
    EXPECT_EQ(result.frame.pose, result.state.pose);
    EXPECT_EQ(result.frame.pixels.size(),
              std::size_t{result.frame.step_bytes} * result.frame.height);
  }

  std::unique_ptr<DdsLinkToHeadServer> dds_;
  std::unique_ptr<InProcessRobotLink> in_process_;
  RobotLink* link_ = nullptr;
};

TEST_P(RobotLinkContractTest, MovesAndNumbersEveryCommand) {
  const StepResult moved = SetAngles(0.2, -0.1);
  EXPECT_EQ(moved.state.status, msg::CommandStatus::kOk) << moved.state.reason;
  ExpectAnswered(moved);
  EXPECT_EQ(moved.state.pose, (msg::HeadPose{0.2, -0.1}));

  msg::HeadCommand left;
  left.kind = msg::HeadCommandKind::kStep;
  left.direction = msg::Direction::kLeft;
  const StepResult stepped = Execute(left);
  EXPECT_EQ(stepped.state.status, msg::CommandStatus::kOk) << stepped.state.reason;
  ExpectAnswered(stepped);
  EXPECT_EQ(stepped.state.last_command_seq, moved.state.last_command_seq + 1);
  EXPECT_NEAR(stepped.state.pose.yaw_rad, 0.3, 1e-9);  // left is positive yaw
  ASSERT_TRUE(link_->LatestFrame().has_value());
}

TEST_P(RobotLinkContractTest, ClampsTargetsToTheJointRange) {
  const StepResult clamped = SetAngles(5.0, -5.0);
  EXPECT_EQ(clamped.state.status, msg::CommandStatus::kClamped);
  EXPECT_FALSE(clamped.state.reason.empty());
  ExpectAnswered(clamped);
  const server::HeadLimits limits;
  EXPECT_EQ(clamped.state.pose, (msg::HeadPose{limits.yaw_max_rad, limits.pitch_min_rad}));
}

TEST_P(RobotLinkContractTest, RejectsBadCommandsWithTheUnchangedPose) {
  ASSERT_EQ(SetAngles(0.1, 0.05).state.status, msg::CommandStatus::kOk);
  const StepResult not_finite = SetAngles(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_EQ(not_finite.state.status, msg::CommandStatus::kRejected);
  EXPECT_FALSE(not_finite.state.reason.empty());
  ExpectAnswered(not_finite);
  EXPECT_EQ(not_finite.state.pose, (msg::HeadPose{0.1, 0.05}));
  const StepResult too_fast = SetAngles(0.0, 0.0, 2 * server::HeadLimits{}.max_speed_rad_per_s);
  EXPECT_EQ(too_fast.state.status, msg::CommandStatus::kRejected);
  EXPECT_NE(too_fast.state.reason.find("speed_rad_per_s"), std::string::npos)
      << too_fast.state.reason;
  ExpectAnswered(too_fast);
  EXPECT_EQ(too_fast.state.pose, (msg::HeadPose{0.1, 0.05}));
  EXPECT_EQ(StatusWithRejected(2).commands_rejected, 2u);
}

TEST_P(RobotLinkContractTest, HaltKeepsTheHeadWhereItIs) {
  ASSERT_EQ(SetAngles(-0.2, 0.1).state.status, msg::CommandStatus::kOk);
  msg::HeadCommand halt;
  halt.kind = msg::HeadCommandKind::kHalt;
  const StepResult halted = Execute(halt);
  EXPECT_EQ(halted.state.status, msg::CommandStatus::kOk) << halted.state.reason;
  ExpectAnswered(halted);
  EXPECT_FALSE(halted.state.moving);
  EXPECT_EQ(halted.state.pose, (msg::HeadPose{-0.2, 0.1}));
}

TEST_P(RobotLinkContractTest, ReportsTheOutcomeOfEachEnvironmentChange) {
  msg::EnvironmentChange rotate;
  rotate.kind = msg::EnvironmentChangeKind::kRotateBody;
  rotate.yaw_rad = 0.1;
  const msg::ServerStatus applied = link_->RequestEnvironmentChange(rotate, kAnswerTimeout);
  EXPECT_EQ(applied.last_change_outcome, msg::ChangeOutcome::kApplied)
      << applied.last_change_detail;
  EXPECT_FALSE(applied.last_change_detail.empty());
  msg::EnvironmentChange nameless;
  nameless.kind = msg::EnvironmentChangeKind::kScenario;
  const msg::ServerStatus refused = link_->RequestEnvironmentChange(nameless, kAnswerTimeout);
  EXPECT_EQ(refused.last_change_seq, applied.last_change_seq + 1);
  EXPECT_EQ(refused.last_change_outcome, msg::ChangeOutcome::kRejected);
  EXPECT_NE(refused.last_change_detail.find("scenario name is empty"), std::string::npos)
      << refused.last_change_detail;
}

INSTANTIATE_TEST_SUITE_P(BothLinks, RobotLinkContractTest,
                         ::testing::Values(std::string("dds"), std::string("in_process")),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace naoxcs::client
