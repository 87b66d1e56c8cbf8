#include "sim/pinhole_camera.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace naoxcs::sim {

void CameraConfig::Validate() const {
  std::ostringstream errors;
  if (width < 3 || width > 4096) errors << " width=" << width << " (must be in 3..4096);";
  if (height < 3 || height > 4096) errors << " height=" << height << " (must be in 3..4096);";
  if (!std::isfinite(horizontal_fov_rad) || horizontal_fov_rad <= 0.0 ||
      horizontal_fov_rad >= 3.0) {
    errors << " horizontal_fov_rad=" << horizontal_fov_rad << " (must be in (0, 3));";
  }
  if (!std::isfinite(vertical_fov_rad) || vertical_fov_rad <= 0.0 || vertical_fov_rad >= 3.0) {
    errors << " vertical_fov_rad=" << vertical_fov_rad << " (must be in (0, 3));";
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid CameraConfig:" + text.substr(0, text.size() - 1));
  }
}

PinholeCamera::PinholeCamera(CameraConfig config) : config_(config) {
  config_.Validate();
  fx_ = 0.5 * config_.width / std::tan(0.5 * config_.horizontal_fov_rad);
  fy_ = 0.5 * config_.height / std::tan(0.5 * config_.vertical_fov_rad);
}

Eigen::Matrix3d PinholeCamera::CameraToWorld(const msg::HeadPose& pose, double body_yaw_rad) {
  // Optical axes in the head frame: camera x (right) = -y, camera y (down) = -z, camera z = x.
  Eigen::Matrix3d optical_to_head;
  optical_to_head << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(body_yaw_rad + pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d pitch =
      Eigen::AngleAxisd(pose.pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return yaw * pitch * optical_to_head;
}

Eigen::Vector3d PinholeCamera::Direction(double yaw_rad, double pitch_rad) {
  return {std::cos(pitch_rad) * std::cos(yaw_rad), std::cos(pitch_rad) * std::sin(yaw_rad),
          -std::sin(pitch_rad)};
}

std::optional<Eigen::Vector2d> PinholeCamera::Project(const Eigen::Vector3d& world_point,
                                                      const msg::HeadPose& pose,
                                                      double body_yaw_rad) const {
  const Eigen::Vector3d p = CameraToWorld(pose, body_yaw_rad).transpose() * world_point;
  if (p.z() <= 1e-9) return std::nullopt;
  return Eigen::Vector2d(cx() + fx_ * p.x() / p.z(), cy() + fy_ * p.y() / p.z());
}

Eigen::Vector3d PinholeCamera::RayInCamera(const Eigen::Vector2d& pixel) const {
  return {(pixel.x() - cx()) / fx_, (pixel.y() - cy()) / fy_, 1.0};
}

}  // namespace naoxcs::sim
