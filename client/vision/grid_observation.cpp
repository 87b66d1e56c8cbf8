#include "client/vision/grid_observation.hpp"

#include <stdexcept>

namespace naoxcs::vision {

std::string GridObservation::ToString() const {
  std::string text(9, '0');
  for (std::size_t i = 0; i < bits.size(); ++i) {
    if (bits[i]) text[i] = '1';
  }
  return text;
}

GridObservation GridObservation::FromString(const std::string& text) {
  if (text.size() != 9 || text.find_first_not_of("01") != std::string::npos) {
    throw std::invalid_argument("a grid observation is 9 characters of '0' and '1', got \"" + text +
                                "\"");
  }
  GridObservation observation;
  for (std::size_t i = 0; i < 9; ++i) observation.bits[i] = text[i] == '1';
  return observation;
}

}  // namespace naoxcs::vision
