#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/messages.hpp"

namespace naoxcs::console {

class SupervisedLink;

/// The halt an emergency stop sends, and how the robot answered it.
struct EmergencyStop {
  std::optional<msg::HeadState> state;  ///< the robot's answer, when it came in time
  double halt_ms = 0.0;                 ///< from sending the halt to its answer (or giving up)

  /// Halts the head through `link` (which then refuses motion until released), waiting at most
  /// `timeout` for the robot to confirm.
  static EmergencyStop Send(SupervisedLink& link, std::chrono::milliseconds timeout);

  /// The `emergency-stop` command's answer {ok, halt_answered, halt_ms, pose?}.
  nlohmann::json Answer() const;
};

}  // namespace naoxcs::console
