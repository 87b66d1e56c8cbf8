#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace naoxcs::experiment {

/// `value` with exactly `digits` digits after the point, as report.md prints its figures.
inline std::string FixedDigits(double value, int digits = 1) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

}  // namespace naoxcs::experiment
