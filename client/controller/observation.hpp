#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "common/messages.hpp"

namespace naoxcs::controller {

/// What the controller sees after a head move: the paper's 9-bit state and its reward.
struct Observation {
  std::array<bool, 9> bits{};  ///< index 0 = the paper's bit 1 (top-left), row-major
  std::string text;            ///< the bits as "100000000", bit 1 first
  double reward = 0.0;         ///< section IV-A3: 1000 at the goal, else 100 per lit bit
  bool goal = false;           ///< the centre bit (the paper's bit 5) is lit
  msg::HeadPose pose;          ///< head pose at capture
  std::int64_t stamp_ns = 0;   ///< robot clock at capture
};

}  // namespace naoxcs::controller
