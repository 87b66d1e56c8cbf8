#pragma once

#include <opencv2/core.hpp>

#include "client/vision/grid_config.hpp"
#include "client/vision/grid_observation.hpp"
#include "client/vision/red_thresholds.hpp"
#include "client/vision/reward.hpp"
#include "common/messages.hpp"

namespace naoxcs::vision {

/// Turns a camera frame into the paper's 9-bit state: red segmentation in HSV, a 3x3 grid, one
/// bit per cell that holds more than M red pixels.
///
/// Without the opening (GridConfig::open_radius_px = 0, the default) the segmentation works on
/// the packed bgr8/rgb8 pixels directly, without building an HSV image or a mask, so encoding a
/// 320x240 frame costs about one pass over its bytes; with it, a mask is built and opened first.
/// Cell boundaries fall at x = ceil(k * width / 3) and y = ceil(k * height / 3). Thread-safe:
/// Encode() is const and keeps no state.
class RedGridEncoder {
 public:
  /// Throws std::invalid_argument when `config` is invalid.
  explicit RedGridEncoder(GridConfig config = {});

  /// Encodes a bgr8 or rgb8 frame. Throws std::invalid_argument on a malformed frame: zero size,
  /// a row step smaller than width * 3, or a pixel buffer whose size is not step * height.
  GridObservation Encode(const msg::CameraFrame& frame) const;

  /// Encodes a BGR image (CV_8UC3).
  GridObservation Encode(const cv::Mat& bgr) const;

  /// A BGR picture for a person: the frame dimmed to grey where it is not red, mask pixels shown
  /// bright, the grid drawn over it, each cell's red count written in it, and cells whose bit is
  /// 1 outlined (green; the centre in yellow when it is the goal).
  cv::Mat DebugImage(const msg::CameraFrame& frame, const GridObservation& observation) const;
  cv::Mat DebugImage(const cv::Mat& bgr, const GridObservation& observation) const;

  /// The red mask of a BGR image (CV_8UC1, 255 where red), after the region test
  /// (GridConfig::min_region_purity) and the opening (open_radius_px) when they are on: the
  /// pixels Encode() counts.
  cv::Mat Mask(const cv::Mat& bgr) const;

  const GridConfig& config() const { return config_; }

 private:
  GridObservation EncodePacked(const std::uint8_t* pixels, int width, int height,
                               std::size_t step_bytes, bool rgb) const;

  cv::Mat MaskPacked(const std::uint8_t* pixels, int width, int height, std::size_t step_bytes,
                     bool rgb) const;
  void RemoveImpureRegions(const std::uint8_t* pixels, int width, int height,
                           std::size_t step_bytes, bool rgb, cv::Mat& mask) const;

  GridConfig config_;
};

/// Wraps the pixels of a bgr8/rgb8 frame as a BGR cv::Mat (a copy, converted from rgb8 when
/// needed). Throws std::invalid_argument on a malformed frame, like RedGridEncoder::Encode().
cv::Mat FrameToBgr(const msg::CameraFrame& frame);

}  // namespace naoxcs::vision
