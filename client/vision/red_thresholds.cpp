#include "client/vision/red_thresholds.hpp"

#include <sstream>
#include <stdexcept>

namespace naoxcs::vision {

void RedThresholds::Validate() const {
  std::ostringstream errors;
  if (hue_low_max < 0 || hue_low_max > 179) {
    errors << " hue_low_max=" << hue_low_max << " (must be in 0..179);";
  }
  if (hue_high_min < 1 || hue_high_min > 180) {
    errors << " hue_high_min=" << hue_high_min << " (must be in 1..180);";
  }
  if (saturation_min < 1 || saturation_min > 255) {
    errors << " saturation_min=" << saturation_min << " (must be in 1..255);";
  }
  if (value_min < 0 || value_min > 255) {
    errors << " value_min=" << value_min << " (must be in 0..255);";
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid RedThresholds:" + text.substr(0, text.size() - 1));
  }
}

}  // namespace naoxcs::vision
