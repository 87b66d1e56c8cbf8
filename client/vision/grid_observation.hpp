#pragma once

#include <array>
#include <string>

namespace naoxcs::vision {

/// The paper's state: a 3x3 grid over the image, one bit per cell.
///
/// Cells are row-major from the top-left: index 0 is the paper's bit 1 (top-left), index 4 its
/// bit 5 (the centre, the goal), index 8 its bit 9 (bottom-right).
struct GridObservation {
  std::array<bool, 9> bits{};
  std::array<int, 9> red_pixels{};  ///< red pixel count of each cell
  int min_pixels = 0;               ///< the threshold M the bits were decided with

  /// The bits in the paper's order, e.g. "100000000" for its Fig. 2(d).
  std::string ToString() const;

  /// Parses a 9-character string of '0' and '1' in the paper's order (red_pixels stay 0);
  /// throws std::invalid_argument otherwise.
  static GridObservation FromString(const std::string& text);

  friend bool operator==(const GridObservation&, const GridObservation&) = default;
};

}  // namespace naoxcs::vision
