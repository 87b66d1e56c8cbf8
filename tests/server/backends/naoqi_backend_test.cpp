#include "server/backends/naoqi_backend.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <thread>

#include "server/backends/naoqi_head_limits.hpp"
#include "server/command_executor.hpp"
#include "server/command_validator.hpp"
#include "server/fake_naoqi/fake_naoqi_driver.hpp"
#include "tests/dds/dds_test_environment.hpp"
#include "tests/server/backends/head_commands.hpp"
#include "tests/server/backends/small_fake_naoqi.hpp"

namespace naoxcs::server {
namespace {

using namespace std::chrono_literals;

BackendOptions Backend(std::string ros_namespace = {}) {
  BackendOptions options;
  options.naoqi.domain = naoxcs::testing::IsolateDdsByDomain();
  options.naoqi.ros_namespace = std::move(ros_namespace);
  return options;
}

// Polls the head until it arrives; false after `timeout`.
bool WaitUntilStill(NaoqiBackend& backend, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!backend.ReadHead().moving) return true;
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

template <typename Condition>
bool WaitFor(Condition condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

class NaoqiBackendTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { naoxcs::testing::IsolateDdsByDomain(); }

  // Starts the stand-in with `driver` and a backend on it.
  void Start(FakeNaoqiOptions driver = SmallFakeNaoqi(), BackendOptions options = Backend()) {
    driver_ = std::make_unique<FakeNaoqiDriver>(std::move(driver));
    backend_ = std::make_unique<NaoqiBackend>(options);
    backend_->Start();
  }
  void TearDown() override {
    if (backend_) backend_->Stop();
  }

  std::unique_ptr<FakeNaoqiDriver> driver_;
  std::unique_ptr<NaoqiBackend> backend_;
};

TEST_F(NaoqiBackendTest, MovesTheHeadThroughJointAnglesAndReportsArrival) {
  Start();
  backend_->MoveHeadTo({0.3, -0.2}, NaoqiBackend::kMaxJointSpeedRadPerS / 2);
  EXPECT_TRUE(backend_->ReadHead().moving)
      << "a streaming robot has not arrived the moment it is told";
  ASSERT_TRUE(WaitUntilStill(*backend_, 5000ms)) << "the head never reached its target";
  const HeadReading reading = backend_->ReadHead();
  EXPECT_NEAR(reading.pose.yaw_rad, 0.3, 0.02);
  EXPECT_NEAR(reading.pose.pitch_rad, -0.2, 0.02);
  EXPECT_EQ(backend_->LastMoveNote(), "") << "a head that reached its target has nothing to say";
  const ros2::JointAnglesWithSpeed command = driver_->last_command();
  ASSERT_EQ(command.joint_names, (std::vector<std::string>{"HeadYaw", "HeadPitch"}));
  EXPECT_FLOAT_EQ(command.joint_angles[0], 0.3f);
  EXPECT_FLOAT_EQ(command.joint_angles[1], -0.2f);
  EXPECT_NEAR(command.speed, 0.5f, 1e-6);
  EXPECT_EQ(command.relative, 0);
}

TEST_F(NaoqiBackendTest, FrameAnswersOnlyAfterTheRequestedTime) {
  Start();
  const std::int64_t asked_ns = backend_->NowNs();
  const auto frame = backend_->CaptureFrame(asked_ns, 3000ms);
  ASSERT_TRUE(frame.has_value()) << "no frame from the driver within 3 s";
  EXPECT_EQ(frame->encoding, msg::PixelEncoding::kRgb8);
  EXPECT_EQ(frame->width, 32u);
  EXPECT_EQ(frame->height, 24u);
  EXPECT_EQ(frame->pixels.size(), std::size_t{32} * 24 * 3);
  EXPECT_EQ(frame->pixels[0], 200);
  // The driver stamps at fetch time; a frame handed over for `asked_ns` was fetched after it.
  EXPECT_GE(frame->stamp_ns, asked_ns);
}

TEST_F(NaoqiBackendTest, DropsImagesItCannotUseAndCountsThem) {
  FakeNaoqiOptions driver = SmallFakeNaoqi();
  driver.encoding = "mono8";
  Start(driver);
  const auto frame = backend_->CaptureFrame(backend_->NowNs(), 600ms);
  EXPECT_FALSE(frame.has_value()) << "a mono8 image must not be passed on as a colour frame";
  EXPECT_GT(backend_->rejected_images(), 0u);
}

// Defect 8: the warning named a driver setting ("camera colour space") that does not exist.
TEST_F(NaoqiBackendTest, DroppedEncodingWarningNamesWhatToCheck) {
  FakeNaoqiOptions driver = SmallFakeNaoqi();
  driver.encoding = "16UC1";
  Start(driver);
  ::testing::internal::CaptureStderr();
  const auto frame = backend_->CaptureFrame(backend_->NowNs(), 600ms);
  const std::string log = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(frame.has_value());
  EXPECT_NE(log.find("always publishes rgb8"), std::string::npos) << log;
  EXPECT_NE(log.find("--naoqi-namespace"), std::string::npos) << log;
  EXPECT_NE(log.find("depth or infrared"), std::string::npos) << log;
  EXPECT_EQ(log.find("colour space to RGB"), std::string::npos) << log;
}

TEST_F(NaoqiBackendTest, EstimatesThePoseOpenLoopWithoutJointStates) {
  Start();
  driver_->publish_joint_states = false;
  // The backend stamps a joint state when it takes it from the reader, so states still queued
  // would count as fresh: let one in flight arrive, take them all, then wait out their freshness.
  std::this_thread::sleep_for(100ms);
  backend_->ReadHead();
  std::this_thread::sleep_for(NaoqiBackendOptions{}.feedback_timeout + 100ms);
  backend_->MoveHeadTo({0.1, 0.0}, 1.0);
  EXPECT_TRUE(backend_->ReadHead().moving);
  ASSERT_TRUE(WaitUntilStill(*backend_, 3000ms)) << "open-loop estimate never arrived";
  EXPECT_NEAR(backend_->ReadHead().pose.yaw_rad, 0.1, 1e-9);
}

// Defect 5: halting sent a stale estimate at full speed, which snaps the head.
TEST_F(NaoqiBackendTest, HaltCommandsTheMeasuredPoseAtModerateSpeed) {
  Start();
  backend_->MoveHeadTo({1.5, 0.0}, 0.5);
  std::this_thread::sleep_for(300ms);
  const std::size_t before = driver_->commands();
  backend_->HaltHead();
  const double measured_yaw = backend_->ReadHead().pose.yaw_rad;
  EXPECT_FALSE(backend_->ReadHead().moving);
  ASSERT_TRUE(WaitFor([&] { return driver_->commands() > before; }, 3000ms))
      << "the halt never reached the driver";
  const ros2::JointAnglesWithSpeed halt = driver_->last_command();
  EXPECT_LE(halt.speed, 0.3f) << "a halt at full speed snaps the head";
  EXPECT_GT(halt.speed, 0.0f);
  EXPECT_GT(halt.joint_angles[0], 0.05f) << "the head had moved; the halt holds it there";
  // Joint states arrive at 50 Hz and the head moves at 0.5 rad/s: the halt target is at most one
  // joint-state period (0.02 s, 0.01 rad) behind the pose the backend measured.
  EXPECT_NEAR(halt.joint_angles[0], measured_yaw, 0.02);
}

TEST_F(NaoqiBackendTest, SaysTextOnTheSpeechTopic) {
  Start();
  backend_->Say("Please move the target");
  EXPECT_TRUE(WaitFor([&] { return !driver_->spoken().empty(); }, 3000ms));
  EXPECT_EQ(driver_->spoken(), (std::vector<std::string>{"Please move the target"}));
}

TEST_F(NaoqiBackendTest, EnvironmentChangesAreLeftToTheOperator) {
  Start();
  msg::EnvironmentChange change;
  change.kind = msg::EnvironmentChangeKind::kRotateBody;
  change.yaw_rad = 0.5;
  const ChangeResult result = backend_->ApplyEnvironmentChange(change);
  EXPECT_EQ(result.outcome, msg::ChangeOutcome::kOperatorMustAct);
  EXPECT_NE(result.detail.find("turn the robot's body"), std::string::npos) << result.detail;
  EXPECT_NE(result.detail.find("confirm"), std::string::npos) << result.detail;
}

TEST_F(NaoqiBackendTest, CommandCoreStepsTheRealHeadAndAnswersWithANewFrame) {
  Start();
  CommandExecutor executor(*backend_);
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
  EXPECT_EQ(executor.Status().driver, "present");
}

// Defect 3: a head that stops short near NAO's pitch limit was waited for until the nominal time
// plus 2 s, halted, and reported as arrived.
TEST_F(NaoqiBackendTest, ReportsAHeadThatStopsShortOfItsTarget) {
  Start();
  CommandExecutor executor(*backend_);
  // At yaw 2.0 NAO's pitch range is [-0.43, 0.31]: 0.30 is allowed, but the stand-in's servo
  // stalls 0.03 rad short of it, beyond the 0.02 rad arrival tolerance.
  const CommandOutcome outcome = executor.Execute(SetAngles(3, 2.0, 0.30, 4.0));
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kClamped) << outcome.state.reason;
  EXPECT_NE(outcome.state.reason.find("stopped short"), std::string::npos)
      << "reason: '" << outcome.state.reason << "'";
  EXPECT_EQ(outcome.state.reason.find("halted"), std::string::npos) << outcome.state.reason;
  EXPECT_NEAR(outcome.state.pose.pitch_rad, 0.27, 0.01);
  EXPECT_FALSE(outcome.state.moving);
}

// Defect 6: the first frame after the head stopped can have been exposed before it stopped
// (naoqi_driver stamps at fetch); at a 4 fps camera the 120 ms settle rule handed such frames
// over about half the time (exposure up to one 250 ms period before the fetch).
TEST_F(NaoqiBackendTest, AnswersWithAFrameExposedAfterTheHeadStopped) {
  FakeNaoqiOptions driver = SmallFakeNaoqi();
  driver.frame_rate_hz = 4.0;
  Start(driver);
  ExecutorOptions timing;
  timing.frame_timeout = 3000ms;
  CommandExecutor executor(*backend_, timing);
  for (std::uint64_t seq = 1; seq <= 8; ++seq) {
    msg::HeadCommand command;
    command.seq = seq;
    command.kind = msg::HeadCommandKind::kStep;
    command.direction = seq % 2 == 1 ? msg::Direction::kLeft : msg::Direction::kRight;
    command.step_rad = 0.2;
    command.speed_rad_per_s = 2.0;
    const CommandOutcome outcome = executor.Execute(command);
    ASSERT_TRUE(outcome.frame.has_value()) << "step " << seq;
    const msg::HeadPose shown = FakeNaoqiDriver::ExposedPose(outcome.frame->pixels);
    EXPECT_NEAR(shown.yaw_rad, outcome.state.pose.yaw_rad, 0.025)
        << "step " << seq << ": the frame shows the head before it stopped";
  }
}

// Defect 7: the camera reader was best effort, which loses a whole frame for one lost fragment.
TEST_F(NaoqiBackendTest, SubscribesToTheCameraReliably) {
  Start();
  ASSERT_TRUE(WaitFor([&] { return driver_->images_published() > 0; }, 3000ms));
  EXPECT_TRUE(driver_->image_readers_reliable());
}

TEST_F(NaoqiBackendTest, SubscribesBestEffortWhenAsked) {
  BackendOptions options = Backend();
  options.naoqi.reliable_images = false;
  Start(SmallFakeNaoqi(), options);
  ASSERT_TRUE(WaitFor([&] { return driver_->images_published() > 0; }, 3000ms));
  EXPECT_FALSE(driver_->image_readers_reliable());
}

// Defect 2: the namespace prefixed every topic, but only the camera's name is relative.
TEST_F(NaoqiBackendTest, ReachesANamespacedDriver) {
  FakeNaoqiOptions driver = SmallFakeNaoqi();
  driver.ros_namespace = "nao_robot";
  Start(driver, Backend("/nao_robot/"));
  EXPECT_EQ(backend_->DriverStatus(), "present");
  ASSERT_TRUE(backend_->CaptureFrame(backend_->NowNs(), 3000ms).has_value());
  backend_->MoveHeadTo({-0.2, 0.1}, 2.0);
  ASSERT_TRUE(WaitUntilStill(*backend_, 3000ms));
  EXPECT_NEAR(driver_->pose().yaw_rad, -0.2, 0.02);
}

TEST(NaoqiBackendNamingTest, NamespacesOnlyTheCameraTopic) {
  BackendOptions options;
  options.naoqi.ros_namespace = "/nao_robot/";
  NaoqiBackend backend(options);
  EXPECT_EQ(backend.TopicName("camera/front/image_raw"), "rt/nao_robot/camera/front/image_raw");
  EXPECT_EQ(backend.TopicName("/joint_states"), "rt/joint_states");
  EXPECT_EQ(backend.TopicName("/joint_angles"), "rt/joint_angles");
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
  bad.settle_frames = 0;
  bad.arrival_tolerance_rad = 0;
  bad.halt_speed_fraction = 1.5;
  bad.feedback_timeout = std::chrono::milliseconds(0);
  try {
    bad.Validate();
    FAIL() << "bad naoqi-ros2 options were accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (const char* field : {"settle_frames = 0", "arrival_tolerance_rad = 0",
                              "halt_speed_fraction = 1.5", "feedback_timeout_ms = 0"}) {
      EXPECT_NE(message.find(field), std::string::npos) << field << " missing in " << message;
    }
  }
  BackendOptions options;
  options.naoqi = bad;
  EXPECT_THROW(NaoqiBackend{options}, std::invalid_argument);
}

// Defect 3: NAO's pitch range narrows with yaw (Aldebaran's anti-collision table).
TEST(NaoqiBackendLimitsTest, ClampsPitchToTheYawDependentRange) {
  const HeadLimits limits = NaoqiBackend(BackendOptions{}).limits();
  const auto [low_at_max, high_at_max] = PitchRangeAt(limits, 2.0857);
  EXPECT_NEAR(low_at_max, -0.449, 0.002);
  EXPECT_NEAR(high_at_max, 0.330, 0.002);
  const auto [low_at_zero, high_at_zero] = PitchRangeAt(limits, 0.0);
  EXPECT_NEAR(low_at_zero, -0.671951, 1e-9);  // the table's row, inside the joint's -0.6720
  EXPECT_NEAR(high_at_zero, 0.5149, 1e-9);    // the joint's range, inside the table's 0.515047
  const Validation verdict = ValidateCommand(SetAngles(1, -2.0857, 0.5, 1.0), {}, limits);
  EXPECT_EQ(verdict.status, msg::CommandStatus::kClamped);
  EXPECT_NEAR(verdict.target.pitch_rad, 0.330, 0.002);
  EXPECT_NE(verdict.reason.find("clamped"), std::string::npos) << verdict.reason;
  EXPECT_NE(verdict.reason.find("at yaw"), std::string::npos) << verdict.reason;
}

// Defect 4: without a driver every command ran on invented poses.
TEST(NaoqiBackendDriverTest, ReportsAMissingDriverAndRefusesCommands) {
  naoxcs::testing::IsolateDdsByDomain();
  BackendOptions options = Backend();
  options.naoqi.connect_timeout = 300ms;
  NaoqiBackend backend(options);
  backend.Start();
  const std::string status = backend.DriverStatus();
  EXPECT_EQ(status.rfind("missing: ", 0), 0u) << status;
  EXPECT_NE(status.find("rt/joint_states"), std::string::npos) << status;
  EXPECT_NE(status.find("rt/camera/front/image_raw"), std::string::npos) << status;
  EXPECT_NE(status.find("rt/joint_angles"), std::string::npos) << status;
  CommandExecutor executor(backend, ExecutorOptions{2000ms, 200ms, 0.0});
  const CommandOutcome outcome = executor.Execute(SetAngles(1, 0.3, 0.0, 1.0));
  EXPECT_EQ(outcome.state.status, msg::CommandStatus::kRejected);
  EXPECT_NE(outcome.state.reason.find("naoqi_driver missing"), std::string::npos)
      << outcome.state.reason;
  EXPECT_EQ(executor.Status().driver, status);
  backend.Stop();
}

TEST(NaoqiBackendDriverTest, RequireDriverFailsFastWithoutOne) {
  naoxcs::testing::IsolateDdsByDomain();
  BackendOptions options = Backend();
  options.naoqi.require_driver = true;
  options.naoqi.connect_timeout = 300ms;
  NaoqiBackend backend(options);
  try {
    backend.Start();
    FAIL() << "Start() must throw without a driver when one is required";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("naoqi_driver not found"), std::string::npos) << e.what();
  }
}

// Defect 1: a discovery tag (the loopback config's) never discovers an untagged ROS 2 node.
TEST(NaoqiBackendDriverTest, RefusesATaggedDdsConfig) {
  naoxcs::testing::IsolateDdsByDomain();
  const std::string untagged = std::getenv("CYCLONEDDS_URI");
  const std::string tagged =
      std::string("file://") + NAOXCS_SOURCE_DIR + "/config/cyclonedds-loopback.xml";
  ASSERT_EQ(::setenv("CYCLONEDDS_URI", tagged.c_str(), 1), 0);
  BackendOptions options = Backend();
  options.naoqi.connect_timeout = 100ms;
  NaoqiBackend backend(options);
  std::string error;
  try {
    backend.Start();
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  ::setenv("CYCLONEDDS_URI", untagged.c_str(), 1);
  EXPECT_NE(error.find("discovery tag"), std::string::npos) << "error: '" << error << "'";
  EXPECT_NE(error.find("cyclonedds-network.xml"), std::string::npos) << error;
  backend.Stop();
}

}  // namespace
}  // namespace naoxcs::server
