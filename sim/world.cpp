#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace naoxcs::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

World::World(Scenario scenario) {
  SetScenario(std::move(scenario));
}

void World::SetScenario(Scenario scenario) {
  scenario.Validate();
  scenario_ = std::move(scenario);
  background_ = std::make_shared<RoomBackground>(scenario_.room);
  has_photo_ = false;
  photo_label_.clear();
  body_yaw_rad_ = 0.0;
  // The room's background is a function of its parameters alone: a room seen before keeps its
  // version, so switching between scenarios does not throw away every cached pose.
  const auto seen = std::find_if(rooms_.begin(), rooms_.end(),
                                 [this](const auto& r) { return r.first == scenario_.room; });
  if (seen != rooms_.end()) {
    background_version_ = seen->second;
    return;
  }
  background_version_ = ++versions_issued_;
  if (rooms_.size() >= kRoomsKept) rooms_.erase(rooms_.begin());
  rooms_.emplace_back(scenario_.room, background_version_);
}

void World::SetPhoto(const cv::Mat& bgr, double horizontal_span_rad, std::string label) {
  background_ = std::make_shared<PanoramaBackground>(bgr, horizontal_span_rad);
  has_photo_ = true;
  photo_label_ = std::move(label);
  background_version_ = ++versions_issued_;
}

void World::MoveTarget(double yaw_rad, double pitch_rad) {
  if (has_photo_) {
    throw std::logic_error("the world is a photograph (" + photo_label_ +
                           "): its target cannot be moved; rotate the body instead");
  }
  if (!std::isfinite(yaw_rad) || std::abs(yaw_rad) > kPi || !std::isfinite(pitch_rad) ||
      std::abs(pitch_rad) > 1.5) {
    throw std::invalid_argument(
        "target direction out of range: yaw must be in [-pi, pi] and "
        "pitch in [-1.5, 1.5] rad");
  }
  Scenario moved = scenario_;
  moved.target.yaw_rad = yaw_rad;
  moved.target.pitch_rad = pitch_rad;
  moved.solution.clear();             // no longer known
  moved.start = StartView::kUnknown;  // nor whether it shows at (0, 0)
  moved.Validate();
  scenario_ = std::move(moved);
}

void World::RotateBody(double delta_yaw_rad) {
  if (!std::isfinite(delta_yaw_rad) || std::abs(delta_yaw_rad) > 2.0 * kPi) {
    throw std::invalid_argument("body rotation must be finite and within [-2 pi, 2 pi] rad");
  }
  body_yaw_rad_ = std::remainder(body_yaw_rad_ + delta_yaw_rad, 2.0 * kPi);
}

}  // namespace naoxcs::sim
