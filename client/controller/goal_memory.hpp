#pragma once

#include <cstdint>
#include <string>

namespace naoxcs::controller {

/// The paper's external memory (section III-D2): the goal state an exploit trial reached and the
/// number of steps it took.
struct GoalMemory {
  bool valid = false;
  std::string goal_input;  ///< the 9 bits seen at the goal
  std::uint32_t steps = 0;

  /// True when a trial that reached `goal_input` in `steps` repeats the remembered one.
  bool Holds(const std::string& goal_input_seen, std::uint32_t steps_taken) const {
    return valid && goal_input == goal_input_seen && steps == steps_taken;
  }

  /// True when a trial that reached `goal_input` in `steps` reached the remembered goal state in
  /// at most the remembered number of steps: the check after an environment change.
  bool ReachedWithin(const std::string& goal_input_seen, std::uint32_t steps_taken) const {
    return valid && goal_input == goal_input_seen && steps_taken <= steps;
  }
};

}  // namespace naoxcs::controller
