#pragma once

#include <cstdint>
#include <string_view>

namespace naoxcs::console {

/// Where a console session's run is.
enum class RunState : std::uint8_t {
  kIdle = 0,     ///< not started, or stopped
  kRunning = 1,  ///< stepping continuously
  kPaused = 2,   ///< stopped between two steps; the open trial goes on at the next step
  kHalted = 3,   ///< emergency stop engaged; nothing moves until it is released
};

/// "idle", "running", "paused" or "halted".
std::string_view ToString(RunState state);

}  // namespace naoxcs::console
