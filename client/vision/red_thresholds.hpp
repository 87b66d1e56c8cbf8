#pragma once

#include <cstdint>

namespace naoxcs::vision {

/// Which pixels count as red, in OpenCV's 8-bit HSV convention: hue 0..179 (degrees / 2),
/// saturation and value 0..255.
///
/// Red wraps around hue 0, so it is two bands: [0, hue_low_max] and [hue_high_min, 179]. A pixel is
/// red when its hue lies in either band and its saturation and value reach the minimums. The
/// defaults keep orange (hue ~15), brown (hue ~12, dark and noisy) and magenta (hue ~150) out while
/// accepting a red object under shading and sensor noise.
struct RedThresholds {
  int hue_low_max = 6;       ///< upper end of the band above hue 0, in 0..179
  int hue_high_min = 165;    ///< lower end of the band below hue 180, in 1..180 (180: no band)
  int saturation_min = 110;  ///< in 1..255 (0 would let grey count as red)
  int value_min = 50;        ///< in 0..255

  /// Throws std::invalid_argument naming every field out of its range.
  void Validate() const;

  /// The reference definition of "red" for one pixel; RedGridEncoder computes exactly this.
  /// Hue and saturation are compared as OpenCV rounds them, without a division.
  bool Matches(std::uint8_t b, std::uint8_t g, std::uint8_t r) const {
    const int mn = g < b ? g : b;
    const int delta = r - mn;
    if (r < g || r < b || r < value_min || delta == 0) return false;
    if (510 * delta < (2 * saturation_min - 1) * r) return false;
    if (g >= b) return 60 * (g - b) <= (2 * hue_low_max + 1) * delta;
    return 60 * (b - g) <= (361 - 2 * hue_high_min) * delta;
  }
};

}  // namespace naoxcs::vision
