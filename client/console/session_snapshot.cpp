#include "client/console/session_snapshot.hpp"

#include <utility>

namespace naoxcs::console {

using nlohmann::json;

void SessionSnapshot::RecordStep(StepReport report, std::size_t max_trials_kept) {
  ++steps_total;
  if (report.trial_ended && report.trial_result) {
    trials.push_back(*report.trial_result);
    plot.Add(*report.trial_result);
    while (trials.size() > max_trials_kept) trials.pop_front();
  }
  last_step = std::move(report);
  last_error.clear();
}

void SessionSnapshot::Mark(std::string kind, std::string text) {
  markers.push_back({trials.empty() ? 0 : trials.back().trial, std::move(kind), std::move(text)});
  while (markers.size() > kMaxMarkers) markers.pop_front();
}

json SessionSnapshot::ToJson(const SessionConfig& config) const {
  json s;
  s["mode"] = console::ToString(mode);
  s["strategy"] = controller::ToString(strategy);
  s["rates"] = RatesJson(rates);
  s["steps_total"] = steps_total;
  json step = nullptr;
  json trial = {{"number", 0}, {"exploit", false}, {"steps", 0}};
  if (last_step) {
    const StepReport& r = *last_step;
    step = r;
    trial = {{"number", r.trial}, {"exploit", r.exploit}, {"steps", r.step_in_trial}};
    trial["open"] = !r.trial_ended;
  }
  s["last_step"] = step;
  s["trial"] = trial;
  s["trials_finished"] = trials.empty() ? 0 : trials.back().trial;
  s["framework"] = {
      {"state", framework.state},
      {"goal_memory", GoalMemoryJson(framework.goal_memory)},
      {"change_request", framework.change_request ? json(*framework.change_request) : json()}};
  PopulationSummaryJson summary{0, 0, last_saved, last_loaded};
  for (const ClassifierRow& r : population) {
    ++summary.macro;
    summary.micro += r.numerosity;
  }
  s["population"] = summary;
  EnvironmentJson shown = environment;
  shown.scenarios = config.scenarios;
  s["environment"] = shown;
  s["limits"] = {{"yaw", {config.manual_yaw.min_rad, config.manual_yaw.max_rad}},
                 {"pitch", {config.manual_pitch.min_rad, config.manual_pitch.max_rad}}};
  s["markers"] = markers;
  s["last_error"] = last_error;
  s["paused_for_change"] = paused_for_change;
  return s;
}

json SessionSnapshot::Trials(std::uint32_t since) const {
  json out = json::array();
  for (const msg::LearningProgress& t : trials) {
    if (t.trial > since) out.push_back(t);
  }
  return out;
}

}  // namespace naoxcs::console
