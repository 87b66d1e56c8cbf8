#include "common/messages.hpp"

namespace naoxcs::msg {

std::string_view ToString(HeadCommandKind kind) {
  switch (kind) {
    case HeadCommandKind::kStep:
      return "step";
    case HeadCommandKind::kSetAngles:
      return "set-angles";
    case HeadCommandKind::kReset:
      return "reset";
    case HeadCommandKind::kHalt:
      return "halt";
  }
  return "unknown";
}

HeadPose StepPose(const HeadPose& pose, Direction direction, double step_rad) {
  HeadPose next = pose;
  switch (direction) {
    case Direction::kUp:
      next.pitch_rad -= step_rad;
      break;
    case Direction::kDown:
      next.pitch_rad += step_rad;
      break;
    case Direction::kLeft:
      next.yaw_rad += step_rad;
      break;
    case Direction::kRight:
      next.yaw_rad -= step_rad;
      break;
  }
  return next;
}

std::string_view ToString(Direction direction) {
  switch (direction) {
    case Direction::kUp:
      return "up";
    case Direction::kRight:
      return "right";
    case Direction::kDown:
      return "down";
    case Direction::kLeft:
      return "left";
  }
  return "unknown";
}

std::string_view ToString(CommandStatus status) {
  switch (status) {
    case CommandStatus::kOk:
      return "ok";
    case CommandStatus::kClamped:
      return "clamped";
    case CommandStatus::kRejected:
      return "rejected";
  }
  return "unknown";
}

std::string_view ToString(EnvironmentChangeKind kind) {
  switch (kind) {
    case EnvironmentChangeKind::kMoveTarget:
      return "move-target";
    case EnvironmentChangeKind::kRotateBody:
      return "rotate-body";
    case EnvironmentChangeKind::kScenario:
      return "scenario";
    case EnvironmentChangeKind::kRandomize:
      return "randomize";
  }
  return "unknown";
}

std::string_view ToString(ClockMode mode) {
  switch (mode) {
    case ClockMode::kSimulatedFast:
      return "simulated-fast";
    case ClockMode::kSimulatedPaced:
      return "simulated-paced";
    case ClockMode::kRobot:
      return "robot";
  }
  return "unknown";
}

std::string_view ToString(ChangeOutcome outcome) {
  switch (outcome) {
    case ChangeOutcome::kNone:
      return "none";
    case ChangeOutcome::kApplied:
      return "applied";
    case ChangeOutcome::kOperatorMustAct:
      return "operator-must-act";
    case ChangeOutcome::kRejected:
      return "rejected";
  }
  return "unknown";
}

std::string_view ToString(PixelEncoding encoding) {
  switch (encoding) {
    case PixelEncoding::kBgr8:
      return "bgr8";
    case PixelEncoding::kRgb8:
      return "rgb8";
  }
  return "unknown";
}

}  // namespace naoxcs::msg
