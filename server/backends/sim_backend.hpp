#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "server/backend_options.hpp"
#include "server/robot_backend.hpp"
#include "sim/simulated_robot.hpp"

namespace naoxcs::server {

/// The simulated NAO head (naoxcs::sim) behind the server's backend interface.
///
/// Moves and frames are synchronous on the simulated clock: MoveHeadTo() returns with the head
/// arrived and the clock advanced by the travel time (2 s for the paper's 0.1 rad at 0.05 rad/s),
/// CaptureFrame() renders one frame and costs one frame period. With a realtime factor F > 0 each
/// call also waits until wall time has caught up with simulated time / F since Start(), so the
/// server behaves like the robot (F = 1) or a sped-up robot; with F = 0 it runs as fast as asked.
///
/// Options: seed (noise, flicker, randomized changes), scenario (a name from sim/scenarios or a
/// file path; empty = two-left), world_image (a photograph wrapped around the robot instead of
/// the scenario's room and objects), width and height, frame_rate_hz, realtime_factor.
class SimBackend final : public RobotBackend {
 public:
  /// Loads the scenario and the world image; throws std::invalid_argument with the reason (file
  /// and line for a bad scenario file) when either cannot be used.
  explicit SimBackend(const BackendOptions& options);

  std::string_view name() const override { return "sim"; }
  std::uint32_t capabilities() const override;
  HeadLimits limits() const override;
  msg::ClockMode clock_mode() const override;

  void Start() override;
  void Stop() override;

  void MoveHeadTo(const msg::HeadPose& target, double speed_rad_per_s) override;
  void HaltHead() override {}
  HeadReading ReadHead() override { return HeadReading{robot_.pose(), false}; }

  std::optional<msg::CameraFrame> CaptureFrame(std::int64_t not_before_ns,
                                               std::chrono::milliseconds timeout) override;
  std::int64_t NowNs() override { return robot_.now_ns(); }

  void Say(std::string_view text) override;
  ChangeResult ApplyEnvironmentChange(const msg::EnvironmentChange& change) override;

  /// The simulation itself (for tests and tools).
  sim::SimulatedRobot& robot() { return robot_; }
  const std::vector<std::string>& spoken() const { return spoken_; }

  /// Ends a pacing wait at once (the move or frame is then done early on the wall clock).
  void Interrupt() override;

 private:
  void Pace();

  SimOptions sim_;
  sim::SimulatedRobot robot_;
  cv::Mat photo_;  ///< sim_.world_image, kept for msg::kWorldImageScenario
  bool started_ = false;
  std::chrono::steady_clock::time_point wall_start_;
  std::int64_t sim_start_ns_ = 0;
  std::vector<std::string> spoken_;
  std::mutex pace_mutex_;
  std::condition_variable pace_wake_;
  bool interrupted_ = false;
};

}  // namespace naoxcs::server
