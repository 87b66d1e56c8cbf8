#include "client/console/api_json.hpp"

namespace naoxcs::msg {

void to_json(nlohmann::json& j, Direction direction) {
  j = std::string(ToString(direction));
}

void to_json(nlohmann::json& j, const ServerStatus& s) {
  j = {{"clock_mode", std::string(ToString(s.clock_mode))},
       {"realtime_factor", s.realtime_factor},
       {"robot_time_s", static_cast<double>(s.robot_time_ns) * 1e-9},
       {"frames_published", s.frames_published},
       {"commands_received", s.commands_received},
       {"commands_rejected", s.commands_rejected},
       {"commands_clamped", s.commands_clamped},
       {"malformed_messages", s.malformed_messages},
       {"scenario", s.scenario}};
}

}  // namespace naoxcs::msg

namespace naoxcs::console {

void to_json(nlohmann::json& j, const StepReport& r) {
  j = {{"bits", r.bits},     {"next_bits", r.next_bits}, {"action", r.action},
       {"reward", r.reward}, {"pose", r.pose},           {"trial_ended", r.trial_ended}};
}

void to_json(nlohmann::json& j, const ClassifierRow& r) {
  const int action = static_cast<int>(r.action);
  j = {{"id", r.id},
       {"condition", r.condition},
       {"action", r.action},
       {"action_bits",
        std::string{static_cast<char>('0' + (action >> 1)), static_cast<char>('0' + (action & 1))}},
       {"prediction", r.prediction},
       {"error", r.error},
       {"fitness", r.fitness},
       {"experience", r.experience},
       {"numerosity", r.numerosity},
       {"in_match_set", r.in_match_set},
       {"in_action_set", r.in_action_set}};
}

nlohmann::json RatesJson(const controller::LearningRates& rates) {
  return {{"beta_p", rates.prediction}, {"beta_eps", rates.error}, {"beta_f", rates.fitness}};
}

nlohmann::json GoalMemoryJson(const controller::GoalMemory& memory) {
  if (!memory.valid) return nullptr;
  return {{"goal_bits", memory.goal_input}, {"steps", memory.steps}};
}

}  // namespace naoxcs::console
