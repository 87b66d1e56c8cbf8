#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/messages.hpp"

namespace naoxcs::client {

/// The robot did not answer in time, or disappeared.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What one lockstep step returns: the frame that answers the command and the head state that
/// reports on it.
struct StepResult {
  msg::CameraFrame frame;
  msg::HeadState state;
};

/// The controller's whole view of a robot: send a head command, wait for the frame that answers it.
///
/// Implementations: DdsRobotLink (over DDS to naoxcs-server, for real use) and an in-process link
/// over naoxcs::sim (for fast tests); the controller cannot tell them apart.
class RobotLink {
 public:
  virtual ~RobotLink() = default;

  /// Sends `command` (its seq is assigned by the link and returned in state.last_command_seq) and
  /// waits at most `timeout` for the camera frame whose answers_command_seq is that seq. A command
  /// the robot rejected comes back with state.status == kRejected and the frame of the unchanged
  /// pose. Throws LinkError when no answer arrives in time or the robot is gone.
  virtual StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) = 0;

  /// The newest frame, without sending anything (std::nullopt if none arrived yet).
  virtual std::optional<msg::CameraFrame> LatestFrame() = 0;

  /// Asks the robot to say `text`.
  virtual void Say(const std::string& text) = 0;

  /// Requests an environment change and waits at most `timeout` for the server to report its
  /// outcome.
  virtual msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                                     std::chrono::milliseconds timeout) = 0;

  /// The newest server status (std::nullopt if none arrived yet).
  virtual std::optional<msg::ServerStatus> LatestStatus() = 0;

  /// Whether the robot side is there, as far as the link can tell (over DDS: the server_status
  /// writer's liveliness). A console uses it to warn when the server disappears and to see it
  /// return. The default trusts any status received.
  virtual bool ServerAlive() { return LatestStatus().has_value(); }
};

}  // namespace naoxcs::client
