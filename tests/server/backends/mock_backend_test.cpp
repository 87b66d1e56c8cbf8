#include "server/backends/mock_backend.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoxcs::server {
namespace {

// The marker is the only green in the frame: find its centre.
std::pair<int, int> FindMarker(const msg::CameraFrame& frame) {
  long sum_x = 0, sum_y = 0, count = 0;
  for (std::uint32_t y = 0; y < frame.height; ++y) {
    for (std::uint32_t x = 0; x < frame.width; ++x) {
      const std::uint8_t* p = &frame.pixels[y * frame.step_bytes + x * 3];
      if (p[1] == 255 && p[0] == 0 && p[2] == 0) {
        sum_x += x;
        sum_y += y;
        ++count;
      }
    }
  }
  if (count == 0) return {-1, -1};
  return {static_cast<int>(sum_x / count), static_cast<int>(sum_y / count)};
}

TEST(MockBackendTest, FramesShowThePose) {
  BackendOptions options;
  options.camera.width = 64;
  options.camera.height = 48;
  MockBackend backend(options);
  backend.Start();
  const msg::HeadPose pose{1.0, -0.3};
  backend.MoveHeadTo(pose, 1.0);
  const auto frame = backend.CaptureFrame(backend.NowNs(), std::chrono::milliseconds(100));
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->width, 64u);
  EXPECT_EQ(frame->height, 48u);
  EXPECT_EQ(frame->pixels.size(), 64u * 48u * 3u);
  EXPECT_EQ(frame->pose, pose);
  EXPECT_EQ(FindMarker(*frame), MockBackend::MarkerCenter(pose, backend.limits(), 64, 48));
  // Positive yaw looks left: the marker sits left of centre.
  EXPECT_LT(FindMarker(*frame).first, 32);
}

TEST(MockBackendTest, SimulatedClockChargesTravelAndFramePeriods) {
  MockBackend backend(BackendOptions{});
  backend.Start();
  EXPECT_EQ(backend.NowNs(), 0);
  backend.MoveHeadTo({0.1, 0.0}, 0.05);
  EXPECT_EQ(backend.NowNs(), 2'000'000'000);
  EXPECT_FALSE(backend.ReadHead().moving);
  const auto frame = backend.CaptureFrame(backend.NowNs(), std::chrono::milliseconds(100));
  EXPECT_EQ(frame->stamp_ns, 2'100'000'000);  // 10 Hz frame period
  EXPECT_EQ(backend.clock_mode(), msg::ClockMode::kSimulatedFast);
}

TEST(MockBackendTest, RefusesBadOptions) {
  BackendOptions options;
  options.camera.width = 0;
  options.camera.frame_rate_hz = 0.0;
  options.sim.realtime_factor = -1.0;
  try {
    MockBackend backend(options);
    FAIL() << "bad camera and simulation options were accepted";
  } catch (const std::invalid_argument& e) {
    // The camera's check names every bad camera field at once.
    const std::string message = e.what();
    EXPECT_NE(message.find("width = 0"), std::string::npos) << message;
    EXPECT_NE(message.find("frame_rate_hz = 0"), std::string::npos) << message;
  }
  options.camera = {};
  EXPECT_THROW(MockBackend{options}, std::invalid_argument);  // the realtime factor
}

}  // namespace
}  // namespace naoxcs::server
