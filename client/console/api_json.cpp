#include "client/console/api_json.hpp"

namespace naoxcs::console {

PoseJson ToJson(const msg::HeadPose& pose) {
  return {pose.yaw_rad, pose.pitch_rad};
}

TrialJson ToJson(const msg::LearningProgress& t) {
  return {t.trial,          t.exploit,          t.reached_goal,     t.steps,
          t.payoff,         t.macro_population, t.micro_population, t.robot_seconds,
          t.framework_state};
}

ClassifierJson ToJson(const ClassifierRow& r) {
  const int action = static_cast<int>(r.action);
  return {
      r.id,
      r.condition,
      std::string(msg::ToString(r.action)),
      std::string{static_cast<char>('0' + (action >> 1)), static_cast<char>('0' + (action & 1))},
      r.prediction,
      r.error,
      r.fitness,
      r.experience,
      r.numerosity,
      r.in_match_set,
      r.in_action_set};
}

RatesJson ToJson(const controller::LearningRates& rates) {
  return {rates.prediction, rates.error, rates.fitness};
}

StepJson ToJson(const StepReport& r) {
  return {r.bits,   r.next_bits,    std::string(msg::ToString(r.action)),
          r.reward, ToJson(r.pose), r.trial_ended};
}

nlohmann::json GoalMemoryToJson(const controller::GoalMemory& memory) {
  if (!memory.valid) return nullptr;
  return GoalMemoryJson{memory.goal_input, memory.steps};
}

ServerStatusJson ToJson(const msg::ServerStatus& s) {
  return {std::string(msg::ToString(s.clock_mode)),
          s.realtime_factor,
          static_cast<double>(s.robot_time_ns) * 1e-9,
          s.frames_published,
          s.commands_received,
          s.commands_rejected,
          s.commands_clamped,
          s.malformed_messages};
}

}  // namespace naoxcs::console
