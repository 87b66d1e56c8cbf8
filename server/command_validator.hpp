#pragma once

#include <string>
#include <utility>

#include "common/messages.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::server {

/// The verdict on one head command, before anything moves.
struct Validation {
  msg::CommandStatus status = msg::CommandStatus::kOk;  ///< kOk, kClamped or kRejected
  std::string reason;    ///< why it was rejected or what was clamped; empty when kOk
  msg::HeadPose target;  ///< where to move (within limits); unused for kHalt
  double speed_rad_per_s = 0.0;
};

/// Checks `command` against the hard limits and computes its target from the head's `current`
/// pose. Rejects (never to be executed): seq 0, an unknown kind or direction, non-finite numbers,
/// a speed outside (0, limits.max_speed_rad_per_s], a step outside (0, limits.max_step_rad].
/// Clamps a target outside the joint range to it (status kClamped, reason naming the joint); the
/// pitch range is the one at the clamped yaw (PitchRangeAt()).
/// The pitch range [first, second] at `yaw_rad`: limits' fixed range narrowed by its
/// yaw-dependent table, if any.
std::pair<double, double> PitchRangeAt(const HeadLimits& limits, double yaw_rad);

Validation ValidateCommand(const msg::HeadCommand& command, const msg::HeadPose& current,
                           const HeadLimits& limits);

}  // namespace naoxcs::server
