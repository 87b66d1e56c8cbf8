#include "sim/scenario.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace naoxcs::sim {

namespace {

void CheckObject(const SceneObject& o, const std::string& what, std::ostringstream& errors) {
  auto positive = [&](double v, const char* field, double max) {
    if (!std::isfinite(v) || v <= 0.0 || v > max) {
      errors << " " << what << "." << field << "=" << v << " (must be in (0, " << max << "]);";
    }
  };
  if (o.shape == Shape::kSphere) {
    positive(o.radius_m, "radius_m", 2.0);
  } else {
    positive(o.width_m, "width_m", 4.0);
    positive(o.height_m, "height_m", 4.0);
    if (o.shape == Shape::kBox) positive(o.depth_m, "depth_m", 4.0);
  }
  positive(o.distance_m, "distance_m", 50.0);
  if (!std::isfinite(o.yaw_rad) || std::abs(o.yaw_rad) > 3.2) {
    errors << " " << what << ".yaw_rad=" << o.yaw_rad << " (must be in [-3.2, 3.2]);";
  }
  if (!std::isfinite(o.pitch_rad) || std::abs(o.pitch_rad) > 1.5) {
    errors << " " << what << ".pitch_rad=" << o.pitch_rad << " (must be in [-1.5, 1.5]);";
  }
  const double extent = o.shape == Shape::kSphere
                            ? o.radius_m
                            : 0.5 * std::sqrt(o.width_m * o.width_m + o.height_m * o.height_m +
                                              o.depth_m * o.depth_m);
  if (std::isfinite(extent) && std::isfinite(o.distance_m) && extent >= o.distance_m) {
    errors << " " << what << ".distance_m=" << o.distance_m
           << " (the object would enclose the camera);";
  }
}

}  // namespace

void Scenario::Validate() const {
  std::ostringstream errors;
  if (name.empty()) errors << " name is empty;";
  CheckObject(target, "target", errors);
  for (std::size_t i = 0; i < distractors.size(); ++i) {
    CheckObject(distractors[i], "distractor[" + std::to_string(i) + "]", errors);
  }
  if (!std::isfinite(room.camera_height_m) || room.camera_height_m <= 0.0) {
    errors << " room.camera_height_m=" << room.camera_height_m << " (must be > 0);";
  }
  if (!std::isfinite(room.table_front_m) || room.table_front_m <= 0.0) {
    errors << " room.table_front_m=" << room.table_front_m << " (must be > 0);";
  }
  if (!std::isfinite(room.table_half_width_m) || room.table_half_width_m <= 0.0) {
    errors << " room.table_half_width_m=" << room.table_half_width_m << " (must be > 0);";
  }
  if (!std::isfinite(room.wall_distance_m) || room.wall_distance_m <= 0.5) {
    errors << " room.wall_distance_m=" << room.wall_distance_m << " (must be > 0.5);";
  }
  if (!std::isfinite(lighting.gain) || lighting.gain <= 0.0 || lighting.gain > 4.0) {
    errors << " lighting.gain=" << lighting.gain << " (must be in (0, 4]);";
  }
  if (!std::isfinite(lighting.drift_amplitude) || lighting.drift_amplitude < 0.0 ||
      lighting.drift_amplitude >= 1.0) {
    errors << " lighting.drift_amplitude=" << lighting.drift_amplitude << " (must be in [0, 1));";
  }
  if (!std::isfinite(lighting.drift_period_s) || lighting.drift_period_s <= 0.0) {
    errors << " lighting.drift_period_s=" << lighting.drift_period_s << " (must be > 0);";
  }
  if (!std::isfinite(lighting.flicker) || lighting.flicker < 0.0 || lighting.flicker > 0.5) {
    errors << " lighting.flicker=" << lighting.flicker << " (must be in [0, 0.5]);";
  }
  if (!std::isfinite(noise_sigma) || noise_sigma < 0.0 || noise_sigma > 40.0) {
    errors << " noise_sigma=" << noise_sigma << " (must be in [0, 40]);";
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid scenario \"" + name +
                                "\":" + text.substr(0, text.size() - 1));
  }
}

std::string_view ToString(Shape shape) {
  switch (shape) {
    case Shape::kSphere:
      return "sphere";
    case Shape::kBox:
      return "box";
    case Shape::kCard:
      return "card";
  }
  return "unknown";
}

std::string_view ToString(StartView start) {
  switch (start) {
    case StartView::kVisible:
      return "visible";
    case StartView::kHidden:
      return "hidden";
    case StartView::kUnknown:
      return "unknown";
  }
  return "unknown";
}

}  // namespace naoxcs::sim
