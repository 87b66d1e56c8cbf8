#pragma once

#include <chrono>
#include <cstdint>

namespace naoxcs::controller {

/// How one trial moves the head and when it ends (the paper's section IV-A).
struct TrialConfig {
  double step_rad = 0.1;          ///< one head move
  double speed_rad_per_s = 0.05;  ///< head speed of a move (2 s of robot time per step)
  double boundary_rad = 0.5;      ///< the trial fails when |yaw| or |pitch| reaches this
  std::uint32_t max_steps = 20;   ///< N_s
  /// A trial cut off at N_s updates its last action sets ([A]-1 towards r + gamma max PA, [A]
  /// towards r), as the paper's section III-D says; off, the last move learns nothing.
  bool learn_at_step_limit = true;
  std::chrono::milliseconds step_timeout{10000};  ///< wall time to wait for the answering frame

  /// Throws std::invalid_argument naming every bad field and its allowed range.
  void Validate() const;
};

}  // namespace naoxcs::controller
