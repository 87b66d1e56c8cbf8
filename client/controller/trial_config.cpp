#include "client/controller/trial_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace naoxcs::controller {

void TrialConfig::Validate() const {
  std::ostringstream errors;
  if (!(std::isfinite(step_rad) && step_rad > 0.0 && step_rad <= 1.0)) {
    errors << " step_rad=" << step_rad << " (must be in (0, 1]);";
  }
  if (!(std::isfinite(speed_rad_per_s) && speed_rad_per_s > 0.0 && speed_rad_per_s <= 8.0)) {
    errors << " speed_rad_per_s=" << speed_rad_per_s << " (must be in (0, 8]);";
  }
  if (!(std::isfinite(boundary_rad) && boundary_rad >= step_rad && boundary_rad <= 2.0)) {
    errors << " boundary_rad=" << boundary_rad << " (must be in [step_rad, 2]);";
  }
  if (max_steps < 1 || max_steps > 10000) {
    errors << " max_steps=" << max_steps << " (must be in [1, 10000]);";
  }
  if (step_timeout.count() <= 0) {
    errors << " step_timeout=" << step_timeout.count() << "ms (must be > 0);";
  }
  if (!errors.str().empty()) throw std::invalid_argument("bad trial config:" + errors.str());
}

}  // namespace naoxcs::controller
