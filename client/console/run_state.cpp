#include "client/console/run_state.hpp"

namespace naoxcs::console {

std::string_view ToString(RunState state) {
  switch (state) {
    case RunState::kIdle:
      return "idle";
    case RunState::kRunning:
      return "running";
    case RunState::kPaused:
      return "paused";
    case RunState::kHalted:
      return "halted";
  }
  return "unknown";
}

}  // namespace naoxcs::console
