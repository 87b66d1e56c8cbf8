// The contract every registered backend keeps, driven through the command core the way
// naoxcs-server drives it: moves, clamps, rejections, the frame that answers each command,
// halting and the outcome of an environment change. The naoqi-ros2 backend runs against the
// stand-in driver of fake_naoqi_driver.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "server/backend_registry.hpp"
#include "server/command_executor.hpp"
#include "server/command_validator.hpp"
#include "server/fake_naoqi/fake_naoqi_driver.hpp"
#include "tests/dds/dds_test_environment.hpp"
#include "tests/server/backends/head_commands.hpp"
#include "tests/server/backends/small_fake_naoqi.hpp"

namespace naoxcs::server {
namespace {

std::vector<std::string> BackendNames() {
  std::vector<std::string> names;
  for (const BackendInfo& info : RegisteredBackends()) names.push_back(info.name);
  return names;
}

class BackendContractTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    // naoqi-ros2 refuses a tagged discovery config, so this process gets a domain of its own.
    FakeNaoqiOptions driver = SmallFakeNaoqi();
    if (GetParam() == "naoqi-ros2") {
      // The contract is about clamping, not NAO's servos stalling near the pitch limit
      // (naoqi_backend_test.cpp covers that).
      driver.stall_band_rad = 0;
      driver_ = std::make_unique<FakeNaoqiDriver>(driver);
    }
    BackendOptions options;
    options.naoqi.domain = driver.domain;
    backend_ = MakeBackend(GetParam(), options);
    backend_->Start();
    limits_ = backend_->limits();
    // A streaming robot reports joint states that settle near a target; simulated heads arrive
    // exactly. 0.02 rad is the stand-in driver's settling band (see naoqi_backend_test.cpp).
    tolerance_ = (backend_->capabilities() & msg::kCapStreaming) ? 0.02 : 1e-9;
    speed_ = std::min(2.0, limits_.max_speed_rad_per_s);
    executor_ = std::make_unique<CommandExecutor>(*backend_);
  }

  void TearDown() override {
    executor_.reset();
    backend_->Stop();
  }

  // The state and the frame both answer `seq` and show the same pose.
  void ExpectAnswered(const CommandOutcome& outcome, std::uint64_t seq) const {
    EXPECT_EQ(outcome.state.last_command_seq, seq);
    ASSERT_TRUE(outcome.frame.has_value()) << GetParam() << ": no frame answers command " << seq;
    EXPECT_EQ(outcome.frame->answers_command_seq, seq);
    EXPECT_GT(outcome.frame->width, 0u);
    EXPECT_EQ(outcome.frame->pixels.size(),
              std::size_t{outcome.frame->step_bytes} * outcome.frame->height);
    EXPECT_NEAR(outcome.frame->pose.yaw_rad, outcome.state.pose.yaw_rad, tolerance_);
    EXPECT_NEAR(outcome.frame->pose.pitch_rad, outcome.state.pose.pitch_rad, tolerance_);
  }

  void ExpectPose(const CommandOutcome& outcome, double yaw, double pitch) const {
    EXPECT_NEAR(outcome.state.pose.yaw_rad, yaw, tolerance_) << GetParam();
    EXPECT_NEAR(outcome.state.pose.pitch_rad, pitch, tolerance_) << GetParam();
  }

  std::unique_ptr<FakeNaoqiDriver> driver_;
  std::unique_ptr<RobotBackend> backend_;
  std::unique_ptr<CommandExecutor> executor_;
  HeadLimits limits_;
  double tolerance_ = 0.0;
  double speed_ = 0.0;
};

TEST_P(BackendContractTest, MovesToTheCommandedAnglesAndStepsFromThere) {
  const CommandOutcome moved = executor_->Execute(SetAngles(1, 0.2, -0.1, speed_));
  EXPECT_EQ(moved.state.status, msg::CommandStatus::kOk) << moved.state.reason;
  ExpectAnswered(moved, 1);
  ExpectPose(moved, 0.2, -0.1);
  EXPECT_FALSE(moved.state.moving) << "the answer comes once the head has arrived";

  msg::HeadCommand left;
  left.seq = 2;
  left.kind = msg::HeadCommandKind::kStep;
  left.direction = msg::Direction::kLeft;
  left.step_rad = 0.1;
  left.speed_rad_per_s = speed_;
  const CommandOutcome stepped = executor_->Execute(left);
  EXPECT_EQ(stepped.state.status, msg::CommandStatus::kOk) << stepped.state.reason;
  ExpectAnswered(stepped, 2);
  ExpectPose(stepped, 0.3, -0.1);  // left is positive yaw
  EXPECT_EQ(executor_->Status().backend, GetParam());
}

TEST_P(BackendContractTest, ClampsTargetsToTheJointRange) {
  const CommandOutcome outcome = executor_->Execute(SetAngles(1, 5.0, -5.0, speed_));
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kClamped);
  EXPECT_FALSE(outcome.state.reason.empty());
  ExpectAnswered(outcome, 1);
  // The pitch range may narrow with yaw (NAO's head anti-collision table).
  ExpectPose(outcome, limits_.yaw_max_rad, PitchRangeAt(limits_, limits_.yaw_max_rad).first);
  EXPECT_EQ(executor_->Status().commands_clamped, 1u);
}

TEST_P(BackendContractTest, RejectsBadCommandsAndAnswersWithTheUnchangedPose) {
  ASSERT_EQ(executor_->Execute(SetAngles(1, 0.1, 0.05, speed_)).state.status,
            msg::CommandStatus::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const CommandOutcome not_finite = executor_->Execute(SetAngles(2, nan, 0.0, speed_));
  EXPECT_EQ(not_finite.state.status, msg::CommandStatus::kRejected);
  EXPECT_FALSE(not_finite.state.reason.empty());
  ExpectAnswered(not_finite, 2);
  ExpectPose(not_finite, 0.1, 0.05);

  const CommandOutcome too_fast =
      executor_->Execute(SetAngles(3, 0.0, 0.0, 2 * limits_.max_speed_rad_per_s));
  EXPECT_EQ(too_fast.state.status, msg::CommandStatus::kRejected);
  ExpectAnswered(too_fast, 3);
  ExpectPose(too_fast, 0.1, 0.05);
  EXPECT_EQ(executor_->Status().commands_rejected, 2u);
}

TEST_P(BackendContractTest, HaltKeepsTheHeadWhereItIs) {
  ASSERT_EQ(executor_->Execute(SetAngles(1, -0.2, 0.1, speed_)).state.status,
            msg::CommandStatus::kOk);
  msg::HeadCommand halt;
  halt.seq = 2;
  halt.kind = msg::HeadCommandKind::kHalt;
  const CommandOutcome halted = executor_->Execute(halt);
  EXPECT_EQ(halted.state.status, msg::CommandStatus::kOk) << halted.state.reason;
  ExpectAnswered(halted, 2);
  EXPECT_FALSE(halted.state.moving);
  ExpectPose(halted, -0.2, 0.1);
}

TEST_P(BackendContractTest, ReportsTheOutcomeOfAnEnvironmentChange) {
  msg::EnvironmentChange rotate;
  rotate.seq = 5;
  rotate.kind = msg::EnvironmentChangeKind::kRotateBody;
  rotate.yaw_rad = 0.1;
  const msg::ChangeOutcome outcome = executor_->ApplyEnvironmentChange(rotate);
  // A backend that changes its world says it did; a real robot hands the change to a person.
  const bool applies = backend_->capabilities() & msg::kCapAppliesEnvironmentChanges;
  EXPECT_EQ(outcome, applies ? msg::ChangeOutcome::kApplied : msg::ChangeOutcome::kOperatorMustAct);
  const msg::ServerStatus status = executor_->Status();
  EXPECT_EQ(status.last_change_seq, 5u);
  EXPECT_EQ(status.last_change_outcome, outcome);
  EXPECT_FALSE(status.last_change_detail.empty());
}

std::string ParamName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredBackend, BackendContractTest,
                         ::testing::ValuesIn(BackendNames()), ParamName);

}  // namespace
}  // namespace naoxcs::server
