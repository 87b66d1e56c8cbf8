#pragma once

#include "client/vision/red_thresholds.hpp"

namespace naoxcs::vision {

/// How a frame is turned into the paper's 9 bits: a cell's bit is 1 when the cell holds more than
/// M red pixels (section IV-A1).
///
/// M is given for the paper's 320x240 camera. With `scale_with_resolution` (the default) it
/// scales with the image area, so a target of the same angular size gives the same bits at
/// 640x480 as at 320x240; without it, M is used as given at every size.
struct GridConfig {
  RedThresholds red;
  int min_pixels_per_cell = 40;  ///< the paper's M at 320x240; >= 0, at most one cell's area
  bool scale_with_resolution = true;

  static constexpr int kReferenceWidth = 320;
  static constexpr int kReferenceHeight = 240;

  /// Throws std::invalid_argument naming every bad field (including those of `red`).
  void Validate() const;

  /// The threshold M for an image of `width` x `height` pixels.
  int MinPixelsFor(int width, int height) const;
};

}  // namespace naoxcs::vision
