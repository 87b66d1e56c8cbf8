#include "client/vision/red_thresholds.hpp"

#include <sstream>
#include <stdexcept>

namespace naoxcs::vision {

void RedThresholds::Validate() const {
  std::ostringstream errors;
  if (hue_min < 0 || hue_min > 179) {
    errors << " hue_min=" << hue_min << " (must be in 0..179);";
  }
  if (hue_max < 0 || hue_max > 179) {
    errors << " hue_max=" << hue_max << " (must be in 0..179);";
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
