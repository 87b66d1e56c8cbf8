#pragma once

#include <opencv2/core.hpp>

#include "client/vision/grid_config.hpp"

namespace naoxcs::vision {

/// How Calibrate() reads the target's colours.
struct CalibrationOptions {
  int candidate_saturation_min = 60;  ///< pixels in the rectangle paler than this are ignored
  int candidate_value_min = 30;       ///< and so are pixels darker than this
  double peak_fraction = 0.05;     ///< the band grows while a hue bin holds >= this x the peak bin
  int hue_margin = 1;              ///< hues added on each side of the grown band
  double floor_percentile = 0.05;  ///< saturation/value floors sit at this percentile of the band
  double floor_scale = 0.8;        ///< ... times this, to let the target's shaded side in

  /// Throws std::invalid_argument naming every bad field.
  void Validate() const;
};

/// What Calibrate() derived, and how well it separates the target from the rest of the frame.
struct CalibrationResult {
  GridConfig config;              ///< `base` with the derived red thresholds
  int peak_hue = 0;               ///< the most common hue of the target (OpenCV 0..179)
  int candidate_pixels = 0;       ///< saturated pixels in the rectangle the band was read from
  double target_fraction = 0.0;   ///< fraction of the rectangle's pixels that now count as red
  double outside_fraction = 0.0;  ///< fraction of the pixels outside it that count as red
};

/// Derives red thresholds from a frame and a rectangle drawn on the target: the hue band is grown
/// around the most common hue of the rectangle's saturated pixels (cyclically, so it may wrap
/// through 0) while the neighbouring hue bins stay above `peak_fraction` of the peak; the
/// saturation and value floors are a low percentile of the in-band pixels, scaled down so the
/// shaded side of the target still counts. The rest of `base` (M, opening) is kept.
///
/// Throws std::invalid_argument when the image is not CV_8UC3, the rectangle is not inside it
/// or is smaller than 3x3, or it holds fewer than 20 saturated pixels to read a colour from.
CalibrationResult Calibrate(const cv::Mat& bgr, const cv::Rect& target, const GridConfig& base = {},
                            const CalibrationOptions& options = {});

}  // namespace naoxcs::vision
