#pragma once

#include <cstdint>

#include "common/messages.hpp"
#include "common/nao_head.hpp"

namespace naoxcs::sim {

/// NAO's head joint range (HeadYaw, HeadPitch) and the paper's step.
struct HeadConfig {
  double yaw_min_rad = nao::kHeadYawMinRad;
  double yaw_max_rad = nao::kHeadYawMaxRad;
  double pitch_min_rad = nao::kHeadPitchMinRad;  ///< looking up
  double pitch_max_rad = nao::kHeadPitchMaxRad;  ///< looking down
  double step_rad = 0.1;                         ///< the paper's step (section IV-A2)
  double speed_rad_per_s = 0.05;                 ///< the paper's head speed

  /// Throws std::invalid_argument naming every bad field.
  void Validate() const;
};

/// How a requested move was carried out.
struct MoveOutcome {
  msg::HeadPose target;  ///< where the head goes (the request, limited to the joint range)
  bool clamped = false;  ///< the request was outside the joint range
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 0;  ///< when the head arrives
};

/// A NAO head with two joints that move at a constant speed, on a simulated clock.
///
/// A move is a motion profile in time: each joint goes from its pose at `start_ns` straight to its
/// target at the given speed and stops there, so a 0.1 rad step at 0.05 rad/s takes 2 s. The pose
/// at any instant is read with PoseAt(); a new move or a halt starts from wherever the head is.
class SimulatedHead {
 public:
  /// Throws std::invalid_argument when `config` is invalid.
  explicit SimulatedHead(HeadConfig config = {});

  /// Starts a move at `start_ns` toward `target` (limited to the joint range) at
  /// `speed_rad_per_s` (> 0, finite; std::invalid_argument otherwise, also for a non-finite
  /// target).
  MoveOutcome BeginMove(const msg::HeadPose& target, double speed_rad_per_s, std::int64_t start_ns);
  /// Stops the head where it is at `time_ns`.
  void HaltAt(std::int64_t time_ns);

  msg::HeadPose PoseAt(std::int64_t time_ns) const;
  bool MovingAt(std::int64_t time_ns) const { return time_ns < end_ns_; }
  std::int64_t move_end_ns() const { return end_ns_; }

  /// The pose one step of `step_rad` from `pose` in `direction`, in NAO's conventions: up is
  /// pitch - step, down pitch + step, left yaw + step, right yaw - step. Not limited.
  static msg::HeadPose StepFrom(const msg::HeadPose& pose, msg::Direction direction,
                                double step_rad);

  /// `pose` limited to the joint range.
  msg::HeadPose Clamp(const msg::HeadPose& pose) const;
  bool InRange(const msg::HeadPose& pose) const;

  const HeadConfig& config() const { return config_; }

 private:
  HeadConfig config_;
  msg::HeadPose start_pose_;
  msg::HeadPose target_;
  double speed_rad_per_s_ = 1.0;
  std::int64_t start_ns_ = 0;
  std::int64_t end_ns_ = 0;
};

}  // namespace naoxcs::sim
