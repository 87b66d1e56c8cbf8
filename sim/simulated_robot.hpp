#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "common/messages.hpp"
#include "sim/pinhole_camera.hpp"
#include "sim/scene_renderer.hpp"
#include "sim/simulated_clock.hpp"
#include "sim/simulated_head.hpp"
#include "sim/world.hpp"

namespace naoxcs::sim {

struct SimulatedRobotConfig {
  CameraConfig camera;
  HeadConfig head;
  double frame_rate_hz = 10.0;  ///< the paper's camera rate: one frame costs 0.1 s
  std::uint64_t seed = 1;       ///< seeds sensor noise, flicker and randomized changes

  /// Throws std::invalid_argument naming every bad field.
  void Validate() const;
};

/// A simulated NAO head with its top camera in a simulated world, on a simulated clock.
///
/// This is the lockstep view used by the sim backend and by in-process tests: a move returns once
/// the head has arrived (the clock advanced by the travel time), a capture renders the view at
/// the current pose and costs one frame period. Everything random comes from the seed, so the
/// same seed and the same calls give the same frames.
class SimulatedRobot {
 public:
  /// Throws std::invalid_argument when `config` or `scenario` is invalid.
  SimulatedRobot(SimulatedRobotConfig config, Scenario scenario);

  /// One of the paper's moves: head.step_rad in `direction` at head.speed_rad_per_s.
  MoveOutcome Step(msg::Direction direction);
  MoveOutcome MoveTo(const msg::HeadPose& target, double speed_rad_per_s);
  /// Back to (0, 0) at the paper's head speed.
  MoveOutcome Reset();

  /// Renders the view at the current pose; advances the clock by one frame period and stamps
  /// the frame with the time at its end.
  msg::CameraFrame Capture();
  /// Renders the view at `pose` without moving the head or the clock (noise still drawn).
  cv::Mat RenderAt(const msg::HeadPose& pose);

  /// Applies an environment change and says what was done; throws std::invalid_argument (bad
  /// values, a scenario that is not a known name — never a path) or std::logic_error (not
  /// possible in this world).
  std::string ApplyChange(const msg::EnvironmentChange& change);

  msg::HeadPose pose() const { return head_.PoseAt(clock_.now_ns()); }
  std::int64_t now_ns() const { return clock_.now_ns(); }
  std::int64_t frame_period_ns() const { return frame_period_ns_; }
  std::uint64_t frames_captured() const { return frame_seq_; }

  SimulatedClock& clock() { return clock_; }
  SimulatedHead& head() { return head_; }
  const SimulatedHead& head() const { return head_; }
  World& world() { return world_; }
  const World& world() const { return world_; }
  SceneRenderer& renderer() { return renderer_; }
  const PinholeCamera& camera() const { return renderer_.camera(); }
  const SimulatedRobotConfig& config() const { return config_; }

 private:
  SimulatedRobotConfig config_;
  SimulatedClock clock_;
  SimulatedHead head_;
  World world_;
  SceneRenderer renderer_;
  std::mt19937_64 change_rng_;
  std::int64_t frame_period_ns_;
  std::uint64_t frame_seq_ = 0;
};

}  // namespace naoxcs::sim
