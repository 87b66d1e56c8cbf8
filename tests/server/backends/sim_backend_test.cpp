// The `sim` backend through the server's RobotBackend interface (server/backends/sim_backend.hpp).
#include "server/backends/sim_backend.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "client/vision/red_grid_encoder.hpp"
#include "server/backend_registry.hpp"

namespace naoxcs::server {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;
const std::string kImages = std::string(NAOXCS_SOURCE_DIR) + "/tests/data/images/";

std::unique_ptr<RobotBackend> Make(BackendOptions options = {}) {
  auto backend = MakeBackend("sim", options);
  backend->Start();
  return backend;
}

TEST(SimBackendTest, DescribesItself) {
  const auto backend = MakeBackend("sim", BackendOptions{});
  EXPECT_EQ(backend->name(), "sim");
  EXPECT_EQ(backend->capabilities(), msg::kCapSimulatedClock | msg::kCapAppliesEnvironmentChanges);
  EXPECT_EQ(backend->clock_mode(), msg::ClockMode::kSimulatedFast);
  EXPECT_DOUBLE_EQ(backend->limits().yaw_max_rad, 2.0857);
  EXPECT_DOUBLE_EQ(backend->limits().pitch_min_rad, -0.6720);
  EXPECT_DOUBLE_EQ(backend->limits().pitch_max_rad, 0.5149);
  BackendOptions paced;
  paced.sim.realtime_factor = 1.0;
  EXPECT_EQ(MakeBackend("sim", paced)->clock_mode(), msg::ClockMode::kSimulatedPaced);
}

TEST(SimBackendTest, TwoLeftStepsReachTheGoal) {
  BackendOptions options;
  options.sim.scenario = "two-left";
  const auto backend = Make(options);
  const vision::RedGridEncoder encoder;
  auto frame = backend->CaptureFrame(backend->NowNs(), std::chrono::milliseconds(100));
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(vision::Reward(encoder.Encode(*frame)), 100.0);
  backend->MoveHeadTo({0.1, 0.0}, 0.05);
  EXPECT_FALSE(backend->ReadHead().moving);
  EXPECT_EQ(backend->NowNs(), 2 * kSecond + kSecond / 10);
  frame = backend->CaptureFrame(backend->NowNs(), std::chrono::milliseconds(100));
  EXPECT_FALSE(vision::IsGoal(encoder.Encode(*frame)));
  backend->MoveHeadTo({0.2, 0.0}, 0.05);
  frame = backend->CaptureFrame(backend->NowNs(), std::chrono::milliseconds(100));
  const auto goal = encoder.Encode(*frame);
  EXPECT_TRUE(vision::IsGoal(goal)) << goal.ToString();
  EXPECT_EQ(vision::Reward(goal), 1000.0);
  EXPECT_NEAR(frame->pose.yaw_rad, 0.2, 1e-12);
  EXPECT_EQ(frame->stamp_ns, 4 * kSecond + 3 * kSecond / 10);
  backend->Stop();
}

TEST(SimBackendTest, CaptureIsNeverOlderThanAsked) {
  const auto backend = Make();
  const auto frame = backend->CaptureFrame(10 * kSecond, std::chrono::milliseconds(100));
  EXPECT_GE(frame->stamp_ns, 10 * kSecond);
  EXPECT_EQ(backend->NowNs(), frame->stamp_ns);
}

TEST(SimBackendTest, HonoursSizeAndSeed) {
  BackendOptions options;
  options.camera.width = 640;
  options.camera.height = 480;
  options.sim.seed = 5;
  options.sim.scenario = "lighting-noise";
  const auto a = Make(options);
  const auto b = Make(options);
  options.sim.seed = 6;
  const auto c = Make(options);
  const auto fa = a->CaptureFrame(0, std::chrono::milliseconds(100));
  const auto fb = b->CaptureFrame(0, std::chrono::milliseconds(100));
  const auto fc = c->CaptureFrame(0, std::chrono::milliseconds(100));
  EXPECT_EQ(fa->width, 640u);
  EXPECT_EQ(fa->height, 480u);
  EXPECT_EQ(fa->pixels, fb->pixels);
  EXPECT_NE(fa->pixels, fc->pixels);
}

TEST(SimBackendTest, RefusesBadOptionsClearly) {
  BackendOptions options;
  options.sim.scenario = "no-such-scenario";
  try {
    MakeBackend("sim", options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown scenario 'no-such-scenario'"), std::string::npos)
        << e.what();
  }
  options = {};
  options.sim.world_image = "/nonexistent/photo.png";
  EXPECT_THROW(MakeBackend("sim", options), std::invalid_argument);
  options = {};
  options.camera.width = 2;
  EXPECT_THROW(MakeBackend("sim", options), std::invalid_argument);
  options = {};
  options.sim.realtime_factor = -1.0;
  EXPECT_THROW(MakeBackend("sim", options), std::invalid_argument);
}

TEST(SimBackendTest, AppliesEnvironmentChangesWithTheirTime) {
  const auto backend = Make();
  backend->MoveHeadTo({0.1, 0.0}, 0.05);
  msg::EnvironmentChange change;
  change.kind = msg::EnvironmentChangeKind::kRotateBody;
  change.yaw_rad = 0.1;
  const ChangeResult rotated = backend->ApplyEnvironmentChange(change);
  EXPECT_EQ(rotated.outcome, msg::ChangeOutcome::kApplied);
  EXPECT_EQ(rotated.detail, "rotated the body by 0.100 rad (now 0.100 rad) at robot time 2.000 s");
  // The body turned left one step: where two steps were needed, one now reaches the goal.
  const auto frame = backend->CaptureFrame(backend->NowNs(), std::chrono::milliseconds(100));
  EXPECT_TRUE(vision::IsGoal(vision::RedGridEncoder().Encode(*frame)));

  change.kind = msg::EnvironmentChangeKind::kScenario;
  change.scenario = "missing";
  const ChangeResult refused = backend->ApplyEnvironmentChange(change);
  EXPECT_EQ(refused.outcome, msg::ChangeOutcome::kRejected);
  EXPECT_NE(refused.detail.find("unknown scenario 'missing'"), std::string::npos);

  change.kind = msg::EnvironmentChangeKind::kRandomize;
  change.seed = 3;
  EXPECT_EQ(backend->ApplyEnvironmentChange(change).outcome, msg::ChangeOutcome::kApplied);
}

TEST(SimBackendTest, WorldImageIsAPhotograph) {
  BackendOptions options;
  options.sim.world_image = kImages + "coffee.png";
  const auto backend = Make(options);
  const auto frame = backend->CaptureFrame(0, std::chrono::milliseconds(100));
  const auto bits = vision::RedGridEncoder().Encode(*frame);
  // Straight ahead is the cup and saucer, red.
  EXPECT_TRUE(vision::IsGoal(bits)) << bits.ToString();
  msg::EnvironmentChange move;
  move.kind = msg::EnvironmentChangeKind::kMoveTarget;
  const ChangeResult refused = backend->ApplyEnvironmentChange(move);
  EXPECT_EQ(refused.outcome, msg::ChangeOutcome::kRejected);
  EXPECT_NE(refused.detail.find("photograph"), std::string::npos) << refused.detail;
}

// A world image is checked from its header before decoding: a wide image beyond the 16384-pixel
// side limit and a truncated JPEG (which a decoder fills with grey) are refused.
TEST(SimBackendTest, RefusesOversizedAndTruncatedWorldImages) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("naoxcs-sim-backend-images-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<unsigned char> wide;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat(1, 17000, CV_8UC3, cv::Scalar(0, 0, 255)), wide));
  cv::Mat noise(120, 160, CV_8UC3);
  cv::randu(noise, 0, 255);
  std::vector<unsigned char> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", noise, jpeg));
  jpeg.resize(jpeg.size() / 2);
  for (const auto& [name, bytes] : {std::pair{"wide.png", wide}, std::pair{"half.jpg", jpeg}}) {
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    BackendOptions options;
    options.sim.world_image = path.string();
    try {
      MakeBackend("sim", options);
      ADD_FAILURE() << name << " was accepted as a world image";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

// With a realtime factor the backend waits for wall time to catch up: a 2 s move at factor 50
// cannot return in less than 40 ms of wall time (a lower bound only; no upper bound is asserted).
TEST(SimBackendTest, RealtimeFactorPacesAgainstWallTime) {
  BackendOptions options;
  options.sim.realtime_factor = 50.0;
  const auto backend = Make(options);
  const auto start = std::chrono::steady_clock::now();
  backend->MoveHeadTo({0.1, 0.0}, 0.05);
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(40));
}

TEST(SimBackendTest, IsRegistered) {
  bool found = false;
  for (const auto& info : RegisteredBackends()) found = found || info.name == "sim";
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace naoxcs::server
