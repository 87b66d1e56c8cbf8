#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "sim/background.hpp"
#include "sim/scenario.hpp"

namespace naoxcs::sim {

/// The simulated world: a scenario (target, distractors, room, lighting, noise), or a photograph
/// wrapped around the robot, and the orientation of the robot's body in it.
class World {
 public:
  /// Throws std::invalid_argument when `scenario` is invalid.
  explicit World(Scenario scenario);

  /// Replaces the scenario (and drops a photograph); the body turns back to its initial
  /// orientation.
  void SetScenario(Scenario scenario);
  /// Wraps `bgr` around the robot instead of the scenario's room; the scenario's objects are no
  /// longer drawn: the target is whatever is red in the photograph.
  void SetPhoto(const cv::Mat& bgr,
                double horizontal_span_rad = PanoramaBackground::kDefaultSpanRad,
                std::string label = "photo");
  /// Puts the target at (yaw_rad, pitch_rad) from the robot's initial orientation, keeping its
  /// distance. Throws std::logic_error in a photograph world and std::invalid_argument for a
  /// direction out of range.
  void MoveTarget(double yaw_rad, double pitch_rad);
  /// Turns the robot's body by `delta_yaw_rad` (positive = left), so everything in the world
  /// appears turned the other way: the paper's way of changing the task.
  void RotateBody(double delta_yaw_rad);

  const Scenario& scenario() const { return scenario_; }
  const Background& background() const { return *background_; }
  bool has_photo() const { return has_photo_; }
  const std::string& photo_label() const { return photo_label_; }
  double body_yaw_rad() const { return body_yaw_rad_; }
  /// Names the background for render caches: a room seen before (the same `Room` of a scenario
  /// switched back to) keeps its number, so its cached poses stay valid; a new room and every
  /// photograph get a new one.
  std::uint64_t background_version() const { return background_version_; }

 private:
  Scenario scenario_;
  std::shared_ptr<const Background> background_;
  bool has_photo_ = false;
  std::string photo_label_;
  double body_yaw_rad_ = 0.0;
  std::uint64_t background_version_ = 0;
  std::uint64_t versions_issued_ = 0;
  /// The rooms seen, newest last, with their background version; at most kRoomsKept.
  std::vector<std::pair<Room, std::uint64_t>> rooms_;
  static constexpr std::size_t kRoomsKept = 32;
};

}  // namespace naoxcs::sim
