#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "server/backend_options.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::server {

/// A stand-in robot for tests and for trying the wire without a simulator: commands are mirrored
/// into the head state at once, the clock is simulated (a move costs its travel time, a frame one
/// frame period), and each frame is a dark image with a green square whose position shows the pose
/// (see MarkerCenter()). With a realtime factor > 0 moves are also paced in wall time.
class MockBackend final : public RobotBackend {
 public:
  explicit MockBackend(const BackendOptions& options);

  std::string_view name() const override { return "mock"; }
  std::uint32_t capabilities() const override;
  HeadLimits limits() const override { return limits_; }
  msg::ClockMode clock_mode() const override;

  void Start() override;
  void Stop() override;

  void MoveHeadTo(const msg::HeadPose& target, double speed_rad_per_s) override;
  void HaltHead() override {}
  HeadReading ReadHead() override { return HeadReading{pose_, false}; }

  std::optional<msg::CameraFrame> CaptureFrame(std::int64_t not_before_ns,
                                               std::chrono::milliseconds timeout) override;
  std::int64_t NowNs() override { return now_ns_; }

  void Say(std::string_view text) override;
  ChangeResult ApplyEnvironmentChange(const msg::EnvironmentChange& change) override;

  /// Pixel (column, row) of the marker's centre for `pose` in a `width` x `height` image: yaw
  /// maps right-to-left over the yaw range (positive yaw looks left), pitch top-to-bottom.
  static std::pair<int, int> MarkerCenter(const msg::HeadPose& pose, const HeadLimits& limits,
                                          int width, int height);

  /// Everything said so far, and every change applied (for tests).
  const std::vector<std::string>& spoken() const { return spoken_; }
  const std::vector<msg::EnvironmentChange>& changes() const { return changes_; }

 private:
  CameraOptions camera_;
  SimOptions sim_;
  HeadLimits limits_;
  msg::HeadPose pose_;
  std::int64_t now_ns_ = 0;
  std::uint64_t frame_seq_ = 0;
  bool started_ = false;
  std::vector<std::string> spoken_;
  std::vector<msg::EnvironmentChange> changes_;
};

}  // namespace naoxcs::server
