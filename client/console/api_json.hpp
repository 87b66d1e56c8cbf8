#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/console/learner.hpp"
#include "client/controller/goal_memory.hpp"
#include "client/controller/learning_rates.hpp"
#include "common/messages.hpp"

/// The JSON shapes of the console's HTTP API (docs/console.md). The domain types convert
/// themselves: to_json free functions (found by argument-dependent lookup) beside their types, or
/// nlohmann-json's type macros where the API uses the field names as they are. Only the shapes
/// the API composes of several parts have a struct of their own.

namespace naoxcs::msg {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(HeadPose, yaw_rad, pitch_rad)
/// A finished trial, as /api/trials lists it (the experiment name and run number left out: a
/// console runs one session).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LearningProgress, trial, exploit, reached_goal, steps, payoff,
                                   macro_population, micro_population, robot_seconds,
                                   framework_state)
/// up, right, down or left.
void to_json(nlohmann::json& j, Direction direction);
/// The server's counters, in the connection's "status" (robot time in seconds).
void to_json(nlohmann::json& j, const ServerStatus& status);

}  // namespace naoxcs::msg

namespace naoxcs::console {

/// The newest step, in the state's "last_step": {bits, next_bits, action, reward, pose,
/// trial_ended}.
void to_json(nlohmann::json& j, const StepReport& step);

/// One classifier, as /api/population lists it (the paper's Table III), with its action's two
/// bits as "action_bits", e.g. "01" for right.
void to_json(nlohmann::json& j, const ClassifierRow& row);

/// The learning rates under the API's names {beta_p, beta_eps, beta_f}.
nlohmann::json RatesJson(const controller::LearningRates& rates);

/// {goal_bits, steps}, or null when the memory holds nothing yet.
nlohmann::json GoalMemoryJson(const controller::GoalMemory& memory);

/// The head, in the state's "head".
struct HeadJson {
  msg::HeadPose pose;
  bool moving = false;
  std::string status;
  std::string reason;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(HeadJson, pose, moving, status, reason)

/// The population's size and files, in the state's "population".
struct PopulationSummaryJson {
  std::uint32_t macro = 0;
  std::uint32_t micro = 0;
  std::string last_saved;
  std::string last_loaded;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PopulationSummaryJson, macro, micro, last_saved, last_loaded)

/// A moment the plots mark with a vertical line, in the state's "markers": the environment
/// changed ("change") or the robot asked for a change ("request") after trial `after_trial`
/// (the last one finished then); `text` says what.
struct PlotMarkerJson {
  std::uint32_t after_trial = 0;
  std::string kind;
  std::string text;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PlotMarkerJson, after_trial, kind, text)

/// The environment changes asked for, in the state's "environment".
struct EnvironmentJson {
  std::uint64_t requests = 0;
  std::string last_request;  ///< what was asked, in words
  std::string outcome;       ///< "applied", "operator-must-act", "rejected", "confirmed"
  std::string detail;        ///< the server's detail
  bool awaiting_confirmation = false;
  std::vector<std::string> scenarios;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(EnvironmentJson, requests, last_request, outcome, detail,
                                   awaiting_confirmation, scenarios)

}  // namespace naoxcs::console
