#pragma once

#include <cstdint>

namespace naoxcs::vision {

/// Which pixels count as red, in OpenCV's 8-bit HSV convention: hue 0..179 (degrees / 2),
/// saturation and value 0..255.
///
/// The hue band is cyclic: it runs from `hue_min` up to `hue_max`, and when `hue_min` is larger
/// than `hue_max` it wraps from 179 to 0, i.e. it is [hue_min, 179] + [0, hue_max]. So red, which
/// straddles hue 0, is one band (the default, 165..6), and so is a band that lies wholly at
/// one end of the range (e.g. 8..15 for an orange-red apple, 170..179 for a crimson one). A pixel
/// is red when its hue is in the band and its saturation and value reach the floors. The defaults
/// keep orange (hue ~15), brown (hue ~12, dark and noisy) and magenta (hue ~150) out while
/// accepting a red object under shading and sensor noise, as the simulated camera renders it.
struct RedThresholds {
  int hue_min = 165;         ///< first hue of the band, in 0..179
  int hue_max = 6;           ///< last hue of the band, in 0..179 (smaller than hue_min: wraps)
  int saturation_min = 110;  ///< in 1..255 (0 would let grey count as red)
  int value_min = 50;        ///< in 0..255

  /// Throws std::invalid_argument naming every field out of its range.
  void Validate() const;

  /// True when the band wraps through hue 0.
  bool Wraps() const { return hue_min > hue_max; }

  /// The reference definition of "red" for one pixel; RedGridEncoder computes exactly this.
  /// Hue and saturation are compared as OpenCV rounds them, without a division: with delta =
  /// max - min, OpenCV's hue is 30 * n / delta (+180 when negative), where n is g - b, b - r +
  /// 2 delta or r - g + 4 delta as red, green or blue is the largest channel.
  bool Matches(std::uint8_t b, std::uint8_t g, std::uint8_t r) const {
    const int v = r > g ? (r > b ? r : b) : (g > b ? g : b);
    const int mn = r < g ? (r < b ? r : b) : (g < b ? g : b);
    const int delta = v - mn;
    if (v < value_min || delta == 0) return false;
    if (510 * delta < (2 * saturation_min - 1) * v) return false;
    // Twice the hue times delta, on 0..360 * delta.
    int n = v == r ? g - b : (v == g ? b - r + 2 * delta : r - g + 4 * delta);
    if (n < 0) n += 6 * delta;
    const int twice_hue = 60 * n;
    const bool above_min = twice_hue >= (2 * hue_min - 1) * delta;
    const bool below_max = twice_hue < (2 * hue_max + 1) * delta;
    return Wraps() ? (above_min || below_max) : (above_min && below_max);
  }
};

}  // namespace naoxcs::vision
