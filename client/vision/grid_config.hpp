#pragma once

#include "client/vision/red_thresholds.hpp"

namespace naoxcs::vision {

/// How a frame is turned into the paper's 9 bits: a cell's bit is 1 when the cell holds more than
/// M red pixels (section IV-A1).
///
/// M and the opening radius are given for the paper's 320x240 camera. With
/// `scale_with_resolution` (the default) M scales with the image area and the radius with its
/// width, so a target of the same angular size gives the same bits at 640x480 as at 320x240;
/// without it, both are used as given at every size.
///
/// `open_radius_px` > 0 cleans the red mask with a morphological opening by a disc of that
/// radius before counting: red regions narrower than 2 * radius + 1 pixels (specks, a thin red
/// rim along an edge) vanish, wider ones keep their area. It is off by default, which keeps the
/// encoder on its mask-free fast path.
///
/// `min_region_purity` > 0 judges red regions as a whole: pixels that pass the red test are
/// grouped with their neighbours whose hue lies within `region_hue_margin` of the band (same
/// saturation and value floors) into 8-connected regions, and a region counts only when at least
/// this fraction of it is red. So the shaded side of an orange object, whose clipped pixels are
/// as red as any red one, does not count when the rest of the object is orange. Off by default.
struct GridConfig {
  RedThresholds red;
  int min_pixels_per_cell = 40;  ///< the paper's M at 320x240; >= 0, at most one cell's area
  bool scale_with_resolution = true;
  int open_radius_px = 0;  ///< opening radius at 320x240 in 0..kMaxOpenRadius; 0: no opening
  double min_region_purity = 0.0;  ///< in [0, 1]; 0: every red pixel counts
  int region_hue_margin = 15;      ///< hues either side of the band that join a region, 1..60

  static constexpr int kMaxOpenRadius = 20;

  static constexpr int kReferenceWidth = 320;
  static constexpr int kReferenceHeight = 240;

  /// Throws std::invalid_argument naming every bad field (including those of `red`).
  void Validate() const;

  /// The threshold M for an image of `width` x `height` pixels.
  int MinPixelsFor(int width, int height) const;

  /// The opening radius for an image `width` pixels wide (0: no opening).
  int OpenRadiusFor(int width) const;
};

}  // namespace naoxcs::vision
