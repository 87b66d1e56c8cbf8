#include "server/command_validator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace naoxcs::server {
namespace {

Validation Reject(std::string reason) {
  Validation v;
  v.status = msg::CommandStatus::kRejected;
  v.reason = std::move(reason);
  return v;
}

bool KnownKind(msg::HeadCommandKind kind) {
  switch (kind) {
    case msg::HeadCommandKind::kStep:
    case msg::HeadCommandKind::kSetAngles:
    case msg::HeadCommandKind::kReset:
    case msg::HeadCommandKind::kHalt:
      return true;
  }
  return false;
}

bool KnownDirection(msg::Direction direction) {
  switch (direction) {
    case msg::Direction::kUp:
    case msg::Direction::kRight:
    case msg::Direction::kDown:
    case msg::Direction::kLeft:
      return true;
  }
  return false;
}

std::string SpeedProblem(double speed, const HeadLimits& limits) {
  if (!std::isfinite(speed)) return "speed_rad_per_s is not finite";
  if (speed <= 0.0 || speed > limits.max_speed_rad_per_s) {
    std::ostringstream out;
    out << "speed_rad_per_s " << speed << " outside (0, " << limits.max_speed_rad_per_s << "]";
    return out.str();
  }
  return {};
}

}  // namespace

Validation ValidateCommand(const msg::HeadCommand& command, const msg::HeadPose& current,
                           const HeadLimits& limits) {
  if (command.seq == 0) return Reject("seq must be > 0");
  if (!KnownKind(command.kind)) {
    return Reject("unknown command kind " + std::to_string(static_cast<int>(command.kind)));
  }
  if (command.kind == msg::HeadCommandKind::kHalt) {
    Validation v;
    v.target = current;
    return v;
  }
  if (std::string problem = SpeedProblem(command.speed_rad_per_s, limits); !problem.empty()) {
    return Reject(problem);
  }

  msg::HeadPose target;
  switch (command.kind) {
    case msg::HeadCommandKind::kStep: {
      if (!KnownDirection(command.direction)) {
        return Reject("unknown direction " + std::to_string(static_cast<int>(command.direction)));
      }
      if (!std::isfinite(command.step_rad)) return Reject("step_rad is not finite");
      if (command.step_rad <= 0.0 || command.step_rad > limits.max_step_rad) {
        std::ostringstream out;
        out << "step_rad " << command.step_rad << " outside (0, " << limits.max_step_rad << "]";
        return Reject(out.str());
      }
      target = msg::StepPose(current, command.direction, command.step_rad);
      break;
    }
    case msg::HeadCommandKind::kSetAngles:
      if (!std::isfinite(command.target.yaw_rad) || !std::isfinite(command.target.pitch_rad)) {
        return Reject("target angles are not finite");
      }
      target = command.target;
      break;
    case msg::HeadCommandKind::kReset:
    case msg::HeadCommandKind::kHalt:
      break;
  }

  Validation v;
  v.speed_rad_per_s = command.speed_rad_per_s;
  v.target.yaw_rad = std::clamp(target.yaw_rad, limits.yaw_min_rad, limits.yaw_max_rad);
  v.target.pitch_rad = std::clamp(target.pitch_rad, limits.pitch_min_rad, limits.pitch_max_rad);
  std::ostringstream clamped;
  if (v.target.yaw_rad != target.yaw_rad) {
    clamped << "yaw " << target.yaw_rad << " clamped to " << v.target.yaw_rad;
  }
  if (v.target.pitch_rad != target.pitch_rad) {
    if (clamped.tellp() > 0) clamped << "; ";
    clamped << "pitch " << target.pitch_rad << " clamped to " << v.target.pitch_rad;
  }
  if (clamped.tellp() > 0) {
    v.status = msg::CommandStatus::kClamped;
    v.reason = clamped.str();
  }
  return v;
}

}  // namespace naoxcs::server
