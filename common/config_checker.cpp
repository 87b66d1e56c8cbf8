#include "common/config_checker.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace naoxcs {

std::string ConfigChecker::Format(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

void ConfigChecker::Range(std::string_view name, double value, double low, double high,
                          bool low_open) {
  const bool ok = std::isfinite(value) && (low_open ? value > low : value >= low) && value <= high;
  Require(ok, std::string(name) + " = " + Format(value) + " must be in " + (low_open ? "(" : "[") +
                  Format(low) + ", " + Format(high) + "]");
}

void ConfigChecker::AtLeast(std::string_view name, double value, double low, bool low_open) {
  const bool ok = std::isfinite(value) && (low_open ? value > low : value >= low);
  Require(ok, std::string(name) + " = " + Format(value) + " must be " + (low_open ? "> " : ">= ") +
                  Format(low));
}

void ConfigChecker::Finite(std::string_view name, double value) {
  Require(std::isfinite(value), std::string(name) + " = " + Format(value) + " must be finite");
}

void ConfigChecker::Require(bool ok, std::string problem) {
  if (!ok) problems_.push_back(std::move(problem));
}

void ConfigChecker::ThrowIfAny(std::string_view what) const {
  if (problems_.empty()) return;
  std::string message(what);
  message += ": ";
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    message += (i == 0 ? "" : "; ") + problems_[i];
  }
  throw std::invalid_argument(message);
}

}  // namespace naoxcs
