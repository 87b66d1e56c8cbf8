#include "client/console/session_config.hpp"

#include <sstream>
#include <stdexcept>

#include "common/nao_head.hpp"

namespace naoxcs::console {

void SessionConfig::Validate() const {
  std::ostringstream bad;
  auto check_range = [&](const char* name, const AngleRange& r, double lo, double hi) {
    if (!(r.min_rad >= lo && r.max_rad <= hi && r.min_rad < r.max_rad)) {
      bad << "; " << name << " must satisfy " << lo << " <= min < max <= " << hi << " (got "
          << r.min_rad << ".." << r.max_rad << ")";
    }
  };
  check_range("manual_yaw", manual_yaw, nao::kHeadYawMinRad, nao::kHeadYawMaxRad);
  check_range("manual_pitch", manual_pitch, nao::kHeadPitchMinRad, nao::kHeadPitchMaxRad);
  if (!(manual_step_rad > 0.0 && manual_step_rad <= 0.5)) {
    bad << "; manual_step_rad must be in (0, 0.5] (got " << manual_step_rad << ")";
  }
  if (!(manual_speed_rad_per_s > 0.0 && manual_speed_rad_per_s <= 2.0)) {
    bad << "; manual_speed_rad_per_s must be in (0, 2] (got " << manual_speed_rad_per_s << ")";
  }
  auto check_positive = [&](const char* name, std::chrono::milliseconds ms) {
    if (ms.count() <= 0) bad << "; " << name << " must be > 0 ms (got " << ms.count() << ")";
  };
  check_positive("command_timeout", command_timeout);
  check_positive("change_timeout", change_timeout);
  check_positive("halt_timeout", halt_timeout);
  check_positive("frame_stall", frame_stall);
  if (step_delay.count() < 0 || step_delay.count() > 60000) {
    bad << "; step_delay must be in [0, 60000] ms (got " << step_delay.count() << ")";
  }
  if (population_dir.empty()) bad << "; population_dir must not be empty";
  if (!(horizontal_fov_rad > 0.0 && horizontal_fov_rad < 3.14)) {
    bad << "; horizontal_fov_rad must be in (0, 3.14) (got " << horizontal_fov_rad << ")";
  }
  if (!(vertical_fov_rad > 0.0 && vertical_fov_rad < 3.14)) {
    bad << "; vertical_fov_rad must be in (0, 3.14) (got " << vertical_fov_rad << ")";
  }
  if (max_trials_kept == 0) bad << "; max_trials_kept must be > 0";
  const std::string text = bad.str();
  if (!text.empty()) throw std::invalid_argument("invalid console config: " + text.substr(2));
}

}  // namespace naoxcs::console
