#include "client/console/session_config.hpp"

#include <string>

#include "common/config_checker.hpp"
#include "common/nao_head.hpp"

namespace naoxcs::console {

namespace {

void CheckAngleRange(ConfigChecker& check, const std::string& name, const AngleRange& range,
                     double low, double high) {
  check.Range(name + ".min_rad", range.min_rad, low, high);
  check.Range(name + ".max_rad", range.max_rad, low, high);
  check.Require(range.min_rad < range.max_rad, name + " = " + ConfigChecker::Format(range.min_rad) +
                                                   ".." + ConfigChecker::Format(range.max_rad) +
                                                   " must have min_rad < max_rad");
}

void CheckPositive(ConfigChecker& check, const char* name, std::chrono::milliseconds duration) {
  check.AtLeast(std::string(name) + "_ms", static_cast<double>(duration.count()), 0, true);
}

}  // namespace

void SessionConfig::Validate() const {
  ConfigChecker check;
  CheckAngleRange(check, "manual_yaw", manual_yaw, nao::kHeadYawMinRad, nao::kHeadYawMaxRad);
  CheckAngleRange(check, "manual_pitch", manual_pitch, nao::kHeadPitchMinRad,
                  nao::kHeadPitchMaxRad);
  check.Range("manual_step_rad", manual_step_rad, 0.0, 0.5, true);
  check.Range("manual_speed_rad_per_s", manual_speed_rad_per_s, 0.0, 2.0, true);
  CheckPositive(check, "command_timeout", command_timeout);
  CheckPositive(check, "change_timeout", change_timeout);
  CheckPositive(check, "halt_timeout", halt_timeout);
  CheckPositive(check, "frame_stall", frame_stall);
  check.Range("step_delay_ms", static_cast<double>(step_delay.count()), 0, 60000);
  check.Require(!population_dir.empty(), "population_dir must not be empty");
  // Below half a turn: a wider view would make the click -> angle mapping fold over.
  check.Range("horizontal_fov_rad", horizontal_fov_rad, 0.0, 3.14, true);
  check.Range("vertical_fov_rad", vertical_fov_rad, 0.0, 3.14, true);
  check.AtLeast("max_trials_kept", static_cast<double>(max_trials_kept), 1);
  check.AtLeast("plot_recent_trials", static_cast<double>(plot_recent_trials), 1);
  check.AtLeast("plot_buckets", static_cast<double>(plot_buckets), 2);
  check.ThrowIfAny("invalid console config");
}

}  // namespace naoxcs::console
