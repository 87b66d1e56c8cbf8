#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "sim/scenario.hpp"

namespace naoxcs::sim {

/// What the camera sees behind the objects, as a colour per viewing direction (world frame).
class Background {
 public:
  virtual ~Background() = default;
  /// The colour seen along the unit world direction `direction`.
  virtual Bgr Sample(const Eigen::Vector3d& direction) const = 0;
};

/// The room of a scenario: a wooden table top below the camera reaching out past the objects, with
/// its front and side edges showing; the floor beyond it, and a rectangular room with flat walls
/// (the front wall `wall_distance_m` ahead, the side walls as far to either side, the back wall
/// 0.6 times that behind; darker into the corners), each wall panelled, blotched and with a
/// skirting board and a few pale posters, under a tiled ceiling with light panels; textured with
/// seeded value noise. No colour in it is red to the default detector.
class RoomBackground final : public Background {
 public:
  explicit RoomBackground(const Room& room);
  Bgr Sample(const Eigen::Vector3d& direction) const override;

 private:
  double Noise(double x, double y, std::uint64_t salt) const;
  /// The colour of the table top's front or side face along `d` (d.z() < 0), if it is there.
  std::optional<Bgr> TableEdge(const Eigen::Vector3d& d) const;
  Room room_;
};

/// A photograph wrapped around the robot. An image about twice as wide as high is taken as a full
/// equirectangular panorama (360 x 180 degrees); any other image spans `horizontal_span_rad`
/// horizontally (120 degrees by default: about twice the camera's field of view, so turning the
/// head within the paper's +-0.5 rad explores it) and as much vertically as its aspect ratio
/// gives, centred straight ahead, mirrored beyond its edges so no direction is blank.
class PanoramaBackground final : public Background {
 public:
  static constexpr double kDefaultSpanRad = 2.0 * 3.14159265358979323846 / 3.0;

  /// `bgr` is a CV_8UC3 image (copied); throws std::invalid_argument otherwise.
  explicit PanoramaBackground(const cv::Mat& bgr, double horizontal_span_rad = kDefaultSpanRad);
  Bgr Sample(const Eigen::Vector3d& direction) const override;

  bool full_panorama() const { return full_; }
  double horizontal_span_rad() const { return span_h_; }
  double vertical_span_rad() const { return span_v_; }

 private:
  cv::Mat image_;
  bool full_ = false;
  double span_h_ = 0.0;
  double span_v_ = 0.0;
};

}  // namespace naoxcs::sim
