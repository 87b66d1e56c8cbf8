#include "server/backend_options.hpp"

#include "common/config_checker.hpp"

namespace naoxcs::server {

void CameraOptions::Validate() const {
  ConfigChecker check;
  check.Range("width", width, 16, 4096);
  check.Range("height", height, 16, 4096);
  check.AtLeast("frame_rate_hz", frame_rate_hz, 0, true);
  check.ThrowIfAny("invalid camera options");
}

void SimOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("realtime_factor", realtime_factor, 0);
  check.ThrowIfAny("invalid simulation options");
}

void NaoqiBackendOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("connect_timeout_ms", static_cast<double>(connect_timeout.count()), 0);
  check.AtLeast("settle_frames", settle_frames, 1);
  check.Range("arrival_tolerance_rad", arrival_tolerance_rad, 0, 1, true);
  check.Range("stationary_rad", stationary_rad, 0, 1, true);
  check.AtLeast("stationary_window_ms", static_cast<double>(stationary_window.count()), 0, true);
  check.Range("halt_speed_fraction", halt_speed_fraction, 0, 1, true);
  check.AtLeast("feedback_timeout_ms", static_cast<double>(feedback_timeout.count()), 0, true);
  check.ThrowIfAny("invalid naoqi-ros2 options");
}

}  // namespace naoxcs::server
