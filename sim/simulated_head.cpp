#include "sim/simulated_head.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace naoxcs::sim {

void HeadConfig::Validate() const {
  std::ostringstream errors;
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(yaw_min_rad) || !finite(yaw_max_rad) || yaw_min_rad >= yaw_max_rad) {
    errors << " yaw_min_rad=" << yaw_min_rad << ", yaw_max_rad=" << yaw_max_rad
           << " (need finite yaw_min_rad < yaw_max_rad);";
  }
  if (!finite(pitch_min_rad) || !finite(pitch_max_rad) || pitch_min_rad >= pitch_max_rad) {
    errors << " pitch_min_rad=" << pitch_min_rad << ", pitch_max_rad=" << pitch_max_rad
           << " (need finite pitch_min_rad < pitch_max_rad);";
  }
  if (!finite(step_rad) || step_rad <= 0.0 || step_rad > 1.0) {
    errors << " step_rad=" << step_rad << " (must be in (0, 1]);";
  }
  if (!finite(speed_rad_per_s) || speed_rad_per_s <= 0.0) {
    errors << " speed_rad_per_s=" << speed_rad_per_s << " (must be > 0);";
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid HeadConfig:" + text.substr(0, text.size() - 1));
  }
}

SimulatedHead::SimulatedHead(HeadConfig config) : config_(config) {
  config_.Validate();
}

MoveOutcome SimulatedHead::BeginMove(const msg::HeadPose& target, double speed_rad_per_s,
                                     std::int64_t start_ns) {
  if (!std::isfinite(target.yaw_rad) || !std::isfinite(target.pitch_rad)) {
    throw std::invalid_argument("head move target is not finite");
  }
  if (!std::isfinite(speed_rad_per_s) || speed_rad_per_s <= 0.0) {
    throw std::invalid_argument("head move speed must be finite and > 0, got " +
                                std::to_string(speed_rad_per_s));
  }
  MoveOutcome outcome;
  outcome.target = Clamp(target);
  outcome.clamped = !(outcome.target == target);
  outcome.start_ns = start_ns;
  start_pose_ = PoseAt(start_ns);
  target_ = outcome.target;
  speed_rad_per_s_ = speed_rad_per_s;
  start_ns_ = start_ns;
  const double distance = std::max(std::abs(target_.yaw_rad - start_pose_.yaw_rad),
                                   std::abs(target_.pitch_rad - start_pose_.pitch_rad));
  end_ns_ = start_ns + static_cast<std::int64_t>(std::llround(distance / speed_rad_per_s * 1e9));
  outcome.end_ns = end_ns_;
  return outcome;
}

void SimulatedHead::HaltAt(std::int64_t time_ns) {
  const msg::HeadPose here = PoseAt(time_ns);
  start_pose_ = here;
  target_ = here;
  start_ns_ = time_ns;
  end_ns_ = std::min(end_ns_, time_ns);
}

msg::HeadPose SimulatedHead::PoseAt(std::int64_t time_ns) const {
  if (time_ns >= end_ns_) return target_;
  if (time_ns <= start_ns_) return start_pose_;
  const double travelled = speed_rad_per_s_ * static_cast<double>(time_ns - start_ns_) * 1e-9;
  auto joint = [travelled](double from, double to) {
    const double delta = to - from;
    if (std::abs(delta) <= travelled) return to;
    return from + std::copysign(travelled, delta);
  };
  return {joint(start_pose_.yaw_rad, target_.yaw_rad),
          joint(start_pose_.pitch_rad, target_.pitch_rad)};
}

msg::HeadPose SimulatedHead::StepFrom(const msg::HeadPose& pose, msg::Direction direction,
                                      double step_rad) {
  return msg::StepPose(pose, direction, step_rad);
}

msg::HeadPose SimulatedHead::Clamp(const msg::HeadPose& pose) const {
  return {std::clamp(pose.yaw_rad, config_.yaw_min_rad, config_.yaw_max_rad),
          std::clamp(pose.pitch_rad, config_.pitch_min_rad, config_.pitch_max_rad)};
}

bool SimulatedHead::InRange(const msg::HeadPose& pose) const {
  return Clamp(pose) == pose;
}

}  // namespace naoxcs::sim
