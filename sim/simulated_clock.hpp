#pragma once

#include <cstdint>

namespace naoxcs::sim {

/// The robot's clock in a simulation: it moves only when the simulation says time passed (a head
/// move, a camera frame), so robot seconds can be reported however fast the simulation runs.
class SimulatedClock {
 public:
  std::int64_t now_ns() const { return now_ns_; }
  double now_s() const { return static_cast<double>(now_ns_) * 1e-9; }

  /// Moves the clock forward by `duration_ns` (negative durations are ignored: time never goes
  /// back).
  void Advance(std::int64_t duration_ns) {
    if (duration_ns > 0) now_ns_ += duration_ns;
  }
  /// Moves the clock forward to `time_ns` if that is later than now.
  void AdvanceTo(std::int64_t time_ns) {
    if (time_ns > now_ns_) now_ns_ = time_ns;
  }

 private:
  std::int64_t now_ns_ = 0;
};

}  // namespace naoxcs::sim
