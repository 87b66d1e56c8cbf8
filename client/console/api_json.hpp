#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/console/learner.hpp"
#include "client/controller/goal_memory.hpp"
#include "client/controller/learning_rates.hpp"
#include "common/messages.hpp"

namespace naoxcs::console {

/// The JSON shapes of the console's HTTP API (docs/console.md), one struct each, converted by
/// nlohmann-json's type macros; To*() build them from the domain types.

struct PoseJson {
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PoseJson, yaw_rad, pitch_rad)
PoseJson ToJson(const msg::HeadPose& pose);

/// One finished trial, as /api/trials lists it.
struct TrialJson {
  std::uint32_t trial = 0;
  bool exploit = false;
  bool reached_goal = false;
  std::uint32_t steps = 0;
  double payoff = 0.0;
  std::uint32_t macro_population = 0;
  std::uint32_t micro_population = 0;
  double robot_seconds = 0.0;
  std::string framework_state;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TrialJson, trial, exploit, reached_goal, steps, payoff,
                                   macro_population, micro_population, robot_seconds,
                                   framework_state)
TrialJson ToJson(const msg::LearningProgress& trial);

/// One classifier, as /api/population lists it (the paper's Table III).
struct ClassifierJson {
  std::uint64_t id = 0;
  std::string condition;
  std::string action;       ///< up, right, down or left
  std::string action_bits;  ///< the action's two bits, e.g. "01" for right
  double prediction = 0.0;
  double error = 0.0;
  double fitness = 0.0;
  std::uint32_t experience = 0;
  std::uint32_t numerosity = 0;
  bool in_match_set = false;
  bool in_action_set = false;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ClassifierJson, id, condition, action, action_bits, prediction,
                                   error, fitness, experience, numerosity, in_match_set,
                                   in_action_set)
ClassifierJson ToJson(const ClassifierRow& row);

/// The learning rates under the API's names.
struct RatesJson {
  double beta_p = 0.0;
  double beta_eps = 0.0;
  double beta_f = 0.0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RatesJson, beta_p, beta_eps, beta_f)
RatesJson ToJson(const controller::LearningRates& rates);

/// The newest step, in the state's "last_step".
struct StepJson {
  std::string bits;
  std::string next_bits;
  std::string action;
  double reward = 0.0;
  PoseJson pose;
  bool trial_ended = false;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StepJson, bits, next_bits, action, reward, pose, trial_ended)
StepJson ToJson(const StepReport& step);

struct GoalMemoryJson {
  std::string goal_bits;
  std::uint32_t steps = 0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GoalMemoryJson, goal_bits, steps)
/// null when the memory holds nothing yet.
nlohmann::json GoalMemoryToJson(const controller::GoalMemory& memory);

/// The head, in the state's "head".
struct HeadJson {
  PoseJson pose;
  bool moving = false;
  std::string status;
  std::string reason;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(HeadJson, pose, moving, status, reason)

/// The server's counters, in the connection's "status".
struct ServerStatusJson {
  std::string clock_mode;
  double realtime_factor = 0.0;
  double robot_time_s = 0.0;
  std::uint64_t frames_published = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t commands_clamped = 0;
  std::uint64_t malformed_messages = 0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ServerStatusJson, clock_mode, realtime_factor, robot_time_s,
                                   frames_published, commands_received, commands_rejected,
                                   commands_clamped, malformed_messages)
ServerStatusJson ToJson(const msg::ServerStatus& status);

/// The population's size and files, in the state's "population".
struct PopulationSummaryJson {
  std::uint32_t macro = 0;
  std::uint32_t micro = 0;
  std::string last_saved;
  std::string last_loaded;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PopulationSummaryJson, macro, micro, last_saved, last_loaded)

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
