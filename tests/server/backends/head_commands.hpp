#pragma once

#include <cstdint>

#include "common/messages.hpp"

namespace naoxcs::server {

/// A kSetAngles head command: move to (yaw, pitch) rad at `speed` rad/s, numbered `seq`.
inline msg::HeadCommand SetAngles(std::uint64_t seq, double yaw, double pitch, double speed) {
  msg::HeadCommand command;
  command.seq = seq;
  command.kind = msg::HeadCommandKind::kSetAngles;
  command.target = {yaw, pitch};
  command.speed_rad_per_s = speed;
  return command;
}

}  // namespace naoxcs::server
