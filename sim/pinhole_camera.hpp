#pragma once

#include <Eigen/Core>
#include <optional>

#include "common/messages.hpp"

namespace naoxcs::sim {

/// NAO's top (forehead) camera: 60.97 x 47.64 degrees field of view, 320x240 as in the paper
/// (640x480 also works; any size with the same fields of view does).
struct CameraConfig {
  int width = 320;
  int height = 240;
  double horizontal_fov_rad = 60.97 * 3.14159265358979323846 / 180.0;
  double vertical_fov_rad = 47.64 * 3.14159265358979323846 / 180.0;

  /// Throws std::invalid_argument naming every bad field.
  void Validate() const;
};

/// A pinhole camera at the centre of the head's rotation.
///
/// Frames: the world frame is the robot's body frame at its initial orientation (x forward, y
/// left, z up); the body may be turned by `body_yaw_rad` about z. The camera's optical frame has
/// x right, y down, z forward. The camera looks along the head: yaw about z (positive = left),
/// then pitch about the new y (positive = down). The real NAO's camera sits a few centimetres in
/// front of the joint axes; putting it on the axes keeps a step of 0.1 rad an exact 0.1 rad turn
/// of the view, which is what the paper's grid reasoning assumes.
class PinholeCamera {
 public:
  /// Throws std::invalid_argument when `config` is invalid.
  explicit PinholeCamera(CameraConfig config = {});

  /// The rotation taking camera-frame vectors to world-frame vectors.
  static Eigen::Matrix3d CameraToWorld(const msg::HeadPose& pose, double body_yaw_rad);

  /// The unit world direction at yaw (positive left) and pitch (positive down) from the robot.
  static Eigen::Vector3d Direction(double yaw_rad, double pitch_rad);

  /// The image point (pixels, x right, y down, the top-left pixel's centre at (0.5, 0.5)) of a
  /// world point, or nothing when it is behind the camera.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& world_point,
                                         const msg::HeadPose& pose, double body_yaw_rad) const;

  /// The ray through image point `pixel` in the camera frame, with z = 1.
  Eigen::Vector3d RayInCamera(const Eigen::Vector2d& pixel) const;

  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return 0.5 * config_.width; }
  double cy() const { return 0.5 * config_.height; }
  const CameraConfig& config() const { return config_; }

 private:
  CameraConfig config_;
  double fx_;
  double fy_;
};

}  // namespace naoxcs::sim
