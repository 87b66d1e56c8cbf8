#include "client/vision/grid_config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace naoxcs::vision {

void GridConfig::Validate() const {
  std::ostringstream errors;
  try {
    red.Validate();
  } catch (const std::invalid_argument& e) {
    errors << " red: " << e.what() << ";";
  }
  constexpr int kCellArea = (kReferenceWidth / 3) * (kReferenceHeight / 3);
  if (min_pixels_per_cell < 0 || min_pixels_per_cell > kCellArea) {
    errors << " min_pixels_per_cell=" << min_pixels_per_cell << " (must be in 0.." << kCellArea
           << ");";
  }
  if (open_radius_px < 0 || open_radius_px > kMaxOpenRadius) {
    errors << " open_radius_px=" << open_radius_px << " (must be in 0.." << kMaxOpenRadius << ");";
  }
  if (!(min_region_purity >= 0.0 && min_region_purity <= 1.0)) {
    errors << " min_region_purity=" << min_region_purity << " (must be in [0, 1]);";
  }
  if (region_hue_margin < 1 || region_hue_margin > 60) {
    errors << " region_hue_margin=" << region_hue_margin << " (must be in 1..60);";
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid GridConfig:" + text.substr(0, text.size() - 1));
  }
}

int GridConfig::MinPixelsFor(int width, int height) const {
  if (!scale_with_resolution) return min_pixels_per_cell;
  const double scale = (static_cast<double>(width) * height) / (kReferenceWidth * kReferenceHeight);
  return static_cast<int>(std::lround(min_pixels_per_cell * scale));
}

int GridConfig::OpenRadiusFor(int width) const {
  if (open_radius_px == 0 || !scale_with_resolution) return open_radius_px;
  const double scale = static_cast<double>(width) / kReferenceWidth;
  return std::max(1, static_cast<int>(std::lround(open_radius_px * scale)));
}

}  // namespace naoxcs::vision
