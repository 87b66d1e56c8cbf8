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
  if (speed < limits.min_speed_rad_per_s || speed <= 0.0 || speed > limits.max_speed_rad_per_s) {
    std::ostringstream out;
    out << "speed_rad_per_s " << speed << " outside [" << limits.min_speed_rad_per_s << ", "
        << limits.max_speed_rad_per_s << "]";
    return out.str();
  }
  return {};
}

}  // namespace

std::pair<double, double> PitchRangeAt(const HeadLimits& limits, double yaw_rad) {
  double low = limits.pitch_min_rad;
  double high = limits.pitch_max_rad;
  const auto& table = limits.pitch_range_by_yaw;
  if (!table.empty()) {
    PitchRangeAtYaw row = table.front();
    if (yaw_rad >= table.back().yaw_rad) {
      row = table.back();
    } else if (yaw_rad > table.front().yaw_rad) {
      const auto next =
          std::upper_bound(table.begin(), table.end(), yaw_rad,
                           [](double yaw, const PitchRangeAtYaw& r) { return yaw < r.yaw_rad; });
      const PitchRangeAtYaw& a = *(next - 1);
      const PitchRangeAtYaw& b = *next;
      const double t = (yaw_rad - a.yaw_rad) / (b.yaw_rad - a.yaw_rad);
      row.pitch_min_rad = a.pitch_min_rad + t * (b.pitch_min_rad - a.pitch_min_rad);
      row.pitch_max_rad = a.pitch_max_rad + t * (b.pitch_max_rad - a.pitch_max_rad);
    }
    low = std::max(low, row.pitch_min_rad);
    high = std::min(high, row.pitch_max_rad);
  }
  return {low, high};
}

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
  const auto [pitch_min, pitch_max] = PitchRangeAt(limits, v.target.yaw_rad);
  v.target.pitch_rad = std::clamp(target.pitch_rad, pitch_min, pitch_max);
  std::ostringstream clamped;
  if (v.target.yaw_rad != target.yaw_rad) {
    clamped << "yaw " << target.yaw_rad << " clamped to " << v.target.yaw_rad;
  }
  if (v.target.pitch_rad != target.pitch_rad) {
    if (clamped.tellp() > 0) clamped << "; ";
    clamped << "pitch " << target.pitch_rad << " clamped to " << v.target.pitch_rad;
    if (!limits.pitch_range_by_yaw.empty()) {
      clamped << " (pitch range [" << pitch_min << ", " << pitch_max << "] at yaw "
              << v.target.yaw_rad << ")";
    }
  }
  if (clamped.tellp() > 0) {
    v.status = msg::CommandStatus::kClamped;
    v.reason = clamped.str();
  }
  return v;
}

}  // namespace naoxcs::server
