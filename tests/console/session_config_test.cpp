#include "client/console/session_config.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace naoxcs::console {
namespace {

std::string ProblemsOf(const SessionConfig& config) {
  try {
    config.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SessionConfigTest, DefaultsAreValid) {
  EXPECT_EQ(ProblemsOf(SessionConfig{}), "");
}

TEST(SessionConfigTest, EveryBadFieldIsNamedWithItsRange) {
  SessionConfig config;
  config.manual_yaw = {-3.0, 0.5};   // beyond NAO's HeadYaw
  config.manual_pitch = {0.2, 0.1};  // min above max
  config.manual_step_rad = 0.0;
  config.manual_speed_rad_per_s = 5.0;
  config.command_timeout = std::chrono::milliseconds(0);
  config.change_timeout = std::chrono::milliseconds(-1);
  config.halt_timeout = std::chrono::milliseconds(0);
  config.frame_stall = std::chrono::milliseconds(0);
  config.step_delay = std::chrono::milliseconds(60001);
  config.population_dir.clear();
  config.horizontal_fov_rad = 0.0;
  config.vertical_fov_rad = 4.0;
  config.max_trials_kept = 0;
  const std::string text = ProblemsOf(config);
  ASSERT_FALSE(text.empty()) << "a config with every field bad was accepted";
  for (const char* expected : {
           "invalid console config: ",
           "manual_yaw.min_rad = -3 must be in [-2.0857000000000001, 2.0857000000000001]",
           "manual_pitch = 0.20000000000000001..0.10000000000000001 must have min_rad < max_rad",
           "manual_step_rad = 0 must be in (0, 0.5]",
           "manual_speed_rad_per_s = 5 must be in (0, 2]",
           "command_timeout_ms = 0 must be > 0",
           "change_timeout_ms = -1 must be > 0",
           "halt_timeout_ms = 0 must be > 0",
           "frame_stall_ms = 0 must be > 0",
           "step_delay_ms = 60001 must be in [0, 60000]",
           "population_dir must not be empty",
           "horizontal_fov_rad = 0 must be in (0, 3.1400000000000001]",
           "vertical_fov_rad = 4 must be in (0, 3.1400000000000001]",
           "max_trials_kept = 0 must be >= 1",
       }) {
    EXPECT_NE(text.find(expected), std::string::npos)
        << "missing '" << expected << "' in: " << text;
  }
}

TEST(SessionConfigTest, TheNaoJointRangeIsTheLimitOfTheManualRange) {
  SessionConfig config;
  config.manual_yaw = {-2.0857, 2.0857};
  config.manual_pitch = {-0.6720, 0.5149};
  EXPECT_EQ(ProblemsOf(config), "");
  config.manual_pitch.max_rad = 0.52;
  EXPECT_NE(ProblemsOf(config).find("manual_pitch.max_rad = 0.52"), std::string::npos)
      << ProblemsOf(config);
}

}  // namespace
}  // namespace naoxcs::console
