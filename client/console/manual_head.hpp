#pragma once

#include <nlohmann/json.hpp>

#include "client/console/session_config.hpp"
#include "client/link/robot_link.hpp"
#include "common/messages.hpp"

namespace naoxcs::console {

/// A head move the operator asks for by hand: the command for the robot and where it should
/// leave the head (checked against the manual limits before anything is sent).
struct ManualMove {
  msg::HeadCommand command;
  msg::HeadPose target;

  /// To (yaw, pitch), at the manual speed.
  static ManualMove To(double yaw_rad, double pitch_rad, const SessionConfig& config);
  /// One manual step in `direction` from `current` (NAO: positive yaw turns left, positive
  /// pitch tilts down).
  static ManualMove Step(msg::Direction direction, const msg::HeadPose& current,
                         const SessionConfig& config);
  /// Back to (0, 0).
  static ManualMove Reset(const SessionConfig& config);

  /// Throws CommandError(400) when the target is outside the manual limits, naming them.
  void CheckLimits(const SessionConfig& config) const;

  /// Sends the command over `link`, waiting at most the command timeout; throws CommandError(503)
  /// when the robot does not answer.
  client::StepResult Send(client::RobotLink& link, const SessionConfig& config) const;

  /// The answer to a manual move {ok, pose, status}; throws CommandError(422) when the robot
  /// rejected it.
  static nlohmann::json Answer(const client::StepResult& result);
};

}  // namespace naoxcs::console
