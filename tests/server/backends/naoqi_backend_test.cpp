#include "server/backends/naoqi_backend.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "server/command_executor.hpp"
#include "tests/dds/dds_test_environment.hpp"
#include "tests/server/backends/fake_naoqi_driver.hpp"

namespace naoxcs::server {
namespace {

using namespace std::chrono_literals;

using naoxcs::testing::FakeNaoqiDriver;

class NaoqiBackendTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { naoxcs::testing::IsolateDds(); }

  void SetUp() override { backend_.Start(); }
  void TearDown() override { backend_.Stop(); }

  // Polls the head until it arrives; false after `timeout`.
  bool WaitUntilStill(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (!backend_.ReadHead().moving) return true;
      std::this_thread::sleep_for(2ms);
    }
    return false;
  }

  FakeNaoqiDriver driver_;
  NaoqiBackend backend_{BackendOptions{}, NaoqiBackendOptions{}};
};

TEST_F(NaoqiBackendTest, MovesTheHeadThroughJointAnglesAndReportsArrival) {
  backend_.MoveHeadTo({0.3, -0.2}, NaoqiBackend::kMaxJointSpeedRadPerS / 2);
  EXPECT_TRUE(backend_.ReadHead().moving)
      << "a streaming robot has not arrived the moment it is told";
  ASSERT_TRUE(WaitUntilStill(5000ms)) << "the head never reached its target";
  const HeadReading reading = backend_.ReadHead();
  EXPECT_NEAR(reading.pose.yaw_rad, 0.3, 0.02);
  EXPECT_NEAR(reading.pose.pitch_rad, -0.2, 0.02);
  const ros2::JointAnglesWithSpeed command = driver_.last_command();
  ASSERT_EQ(command.joint_names, (std::vector<std::string>{"HeadYaw", "HeadPitch"}));
  EXPECT_FLOAT_EQ(command.joint_angles[0], 0.3f);
  EXPECT_FLOAT_EQ(command.joint_angles[1], -0.2f);
  EXPECT_NEAR(command.speed, 0.5f, 1e-6);
  EXPECT_EQ(command.relative, 0);
}

TEST_F(NaoqiBackendTest, FrameAnswersOnlyAfterTheRequestedTime) {
  const std::int64_t asked_ns = backend_.NowNs();
  const auto frame = backend_.CaptureFrame(asked_ns, 3000ms);
  ASSERT_TRUE(frame.has_value()) << "no frame from the driver within 3 s";
  EXPECT_EQ(frame->encoding, msg::PixelEncoding::kRgb8);
  EXPECT_EQ(frame->width, FakeNaoqiDriver::kWidth);
  EXPECT_EQ(frame->height, FakeNaoqiDriver::kHeight);
  EXPECT_EQ(frame->pixels.size(),
            std::size_t{FakeNaoqiDriver::kWidth} * FakeNaoqiDriver::kHeight * 3);
  EXPECT_EQ(frame->pixels[0], 200);
  // Frames stream at 50 Hz and the backend waits out its settle time, so the frame it hands over
  // was taken after the request.
  EXPECT_GE(frame->stamp_ns, asked_ns);
}

TEST_F(NaoqiBackendTest, DropsImagesItCannotUseAndCountsThem) {
  driver_.publish_mono = true;
  // Let the mono stream replace any colour frame still in flight.
  std::this_thread::sleep_for(100ms);
  const auto frame = backend_.CaptureFrame(backend_.NowNs(), 400ms);
  EXPECT_FALSE(frame.has_value()) << "a mono8 image must not be passed on as a colour frame";
  EXPECT_GT(backend_.rejected_images(), 0u);
}

TEST_F(NaoqiBackendTest, EstimatesThePoseOpenLoopWithoutJointStates) {
  driver_.publish_joint_states = false;
  // Wait out the freshness of joint states already received.
  std::this_thread::sleep_for(NaoqiBackendOptions{}.feedback_timeout + 100ms);
  backend_.MoveHeadTo({0.1, 0.0}, 1.0);
  EXPECT_TRUE(backend_.ReadHead().moving);
  ASSERT_TRUE(WaitUntilStill(3000ms)) << "open-loop estimate never arrived";
  EXPECT_NEAR(backend_.ReadHead().pose.yaw_rad, 0.1, 1e-9);
}

TEST_F(NaoqiBackendTest, HaltCommandsThePresentPoseAtFullSpeed) {
  backend_.MoveHeadTo({1.5, 0.0}, 0.5);
  std::this_thread::sleep_for(100ms);
  const std::size_t before = driver_.commands();
  backend_.HaltHead();
  EXPECT_FALSE(backend_.ReadHead().moving);
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  while (driver_.commands() == before && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(2ms);
  }
  const ros2::JointAnglesWithSpeed halt = driver_.last_command();
  ASSERT_GT(driver_.commands(), before) << "the halt never reached the driver";
  EXPECT_FLOAT_EQ(halt.speed, 1.0f);
  EXPECT_LT(halt.joint_angles[0], 1.0f) << "halted near where it was, not at the old target";
}

TEST_F(NaoqiBackendTest, SaysTextOnTheSpeechTopic) {
  backend_.Say("Please move the target");
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  while (driver_.spoken().empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_EQ(driver_.spoken(), (std::vector<std::string>{"Please move the target"}));
}

TEST_F(NaoqiBackendTest, EnvironmentChangesAreLeftToTheOperator) {
  msg::EnvironmentChange change;
  change.kind = msg::EnvironmentChangeKind::kRotateBody;
  change.yaw_rad = 0.5;
  const ChangeResult result = backend_.ApplyEnvironmentChange(change);
  EXPECT_EQ(result.outcome, msg::ChangeOutcome::kOperatorMustAct);
  EXPECT_NE(result.detail.find("turn the robot's body"), std::string::npos) << result.detail;
  EXPECT_NE(result.detail.find("confirm"), std::string::npos) << result.detail;
}

TEST_F(NaoqiBackendTest, CommandCoreStepsTheRealHeadAndAnswersWithANewFrame) {
  CommandExecutor executor(backend_);
  msg::HeadCommand command;
  command.seq = 7;
  command.kind = msg::HeadCommandKind::kStep;
  command.direction = msg::Direction::kLeft;
  command.step_rad = 0.1;
  command.speed_rad_per_s = 2.0;
  const CommandOutcome outcome = executor.Execute(command);
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kOk) << outcome.state.reason;
  EXPECT_EQ(outcome.state.last_command_seq, 7u);
  EXPECT_NEAR(outcome.state.pose.yaw_rad, 0.1, 0.02);
  ASSERT_TRUE(outcome.frame.has_value());
  EXPECT_EQ(outcome.frame->answers_command_seq, 7u);
  EXPECT_NEAR(outcome.frame->pose.yaw_rad, 0.1, 0.02);
  EXPECT_EQ(executor.Status().backend, "naoqi-ros2");
}

TEST(NaoqiBackendNamingTest, NamespacesTheDriverTopics) {
  BackendOptions options;
  options.ros_namespace = "/nao_robot/";
  NaoqiBackend backend(options);
  EXPECT_EQ(backend.TopicName("joint_states"), "rt/nao_robot/joint_states");
  EXPECT_EQ(NaoqiBackend(BackendOptions{}).TopicName("camera/front/image_raw"),
            "rt/camera/front/image_raw");
  EXPECT_EQ(backend.name(), "naoqi-ros2");
  EXPECT_EQ(backend.limits().max_speed_rad_per_s, NaoqiBackend::kMaxJointSpeedRadPerS);
  EXPECT_EQ(backend.clock_mode(), msg::ClockMode::kRobot);
  EXPECT_TRUE(backend.capabilities() & msg::kCapStreaming);
  EXPECT_FALSE(backend.capabilities() & msg::kCapSimulatedClock);
}

TEST(NaoqiBackendOptionsTest, ValidateNamesEveryBadField) {
  EXPECT_NO_THROW(NaoqiBackendOptions{}.Validate());
  NaoqiBackendOptions bad;
  bad.settle = std::chrono::milliseconds(-5);
  bad.arrival_tolerance_rad = 0;
  bad.feedback_timeout = std::chrono::milliseconds(0);
  try {
    bad.Validate();
    FAIL() << "bad naoqi-ros2 options were accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (const char* field :
         {"settle_ms = -5", "arrival_tolerance_rad = 0", "feedback_timeout_ms = 0"}) {
      EXPECT_NE(message.find(field), std::string::npos) << field << " missing in " << message;
    }
  }
  EXPECT_THROW(NaoqiBackend(BackendOptions{}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::server
