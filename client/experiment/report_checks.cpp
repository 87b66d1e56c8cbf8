#include "client/experiment/report_checks.hpp"

#include <map>
#include <sstream>

namespace naoxcs::experiment {

namespace {

bool SameTrial(const TrialRow& x, const TrialRow& y) {
  const controller::TrialRecord& a = x.record;
  const controller::TrialRecord& b = y.record;
  return x.trials_since_change == y.trials_since_change && a.trial == b.trial && a.kind == b.kind &&
         a.state == b.state && a.outcome == b.outcome && a.steps == b.steps &&
         a.payoff == b.payoff && a.goal_input == b.goal_input &&
         a.macro_population == b.macro_population && a.micro_population == b.micro_population &&
         a.robot_seconds == b.robot_seconds && a.reset_seconds == b.reset_seconds &&
         a.environment_changed == b.environment_changed && a.scenario == b.scenario;
}

std::string RunList(const std::vector<std::uint32_t>& runs) {
  std::ostringstream out;
  for (std::size_t i = 0; i < runs.size(); ++i) out << (i ? ", " : "") << runs[i];
  return out.str();
}

}  // namespace

bool SameTrajectory(const RunData& x, const RunData& y) {
  if (x.trials.size() != y.trials.size() || x.trials.empty()) return false;
  for (std::size_t i = 0; i < x.trials.size(); ++i) {
    if (!SameTrial(x.trials[i], y.trials[i])) return false;
  }
  return true;
}

std::vector<IdenticalTrajectories> FindIdenticalTrajectories(const ExperimentData& data) {
  std::vector<IdenticalTrajectories> found;
  for (std::size_t i = 0; i < data.conditions.size(); ++i) {
    for (std::size_t j = i + 1; j < data.conditions.size(); ++j) {
      std::map<std::uint32_t, const RunData*> first;
      for (const RunData& run : data.conditions[i].runs) first[run.run] = &run;
      IdenticalTrajectories pair{
          data.conditions[i].spec->name, data.conditions[j].spec->name, 0, {}};
      for (const RunData& run : data.conditions[j].runs) {
        const auto it = first.find(run.run);
        if (it == first.end()) continue;
        ++pair.pairs;
        if (SameTrajectory(*it->second, run)) pair.runs.push_back(run.run);
      }
      if (!pair.runs.empty()) found.push_back(std::move(pair));
    }
  }
  return found;
}

nlohmann::json IdenticalTrajectoriesJson(const std::vector<IdenticalTrajectories>& found) {
  nlohmann::json j = nlohmann::json::array();
  for (const IdenticalTrajectories& f : found) {
    j.push_back({{"a", f.a}, {"b", f.b}, {"pairs", f.pairs}, {"runs", f.runs}});
  }
  return j;
}

std::string IdenticalTrajectoriesSection(const ExperimentData& data,
                                         const std::vector<IdenticalTrajectories>& found) {
  if (found.empty()) return "";
  std::ostringstream md;
  md << "## Warning: identical trajectories\n\n"
     << "| A | B | runs identical trial for trial | of paired runs | which runs |\n"
     << "|---|---|---|---|---|\n";
  for (const IdenticalTrajectories& f : found) {
    md << "| `" << f.a << "` | `" << f.b << "` | " << f.runs.size() << " | " << f.pairs << " | "
       << RunList(f.runs) << " |\n";
  }
  md << "\nIn these runs the two conditions produced the same trial records (kind, steps, "
        "payoff, goal state, population sizes, robot seconds), so for them the comparison "
        "says nothing, and their curves coincide where every run does (the figure draws the "
        "conditions a little apart on the x axis so that coinciding lines stay visible). ";
  if (data.preset.paired_seeds) {
    md << "This is not a fault of the runner: run k of every condition has the same seed and so "
          "draws the same random numbers, and two such runs stay the same until the first "
          "decision their difference changes. A learning rate that moves predictions, errors or "
          "fitnesses without reordering any action choice, rule deletion or GA selection in a "
          "run changes none"
       << (data.preset.TrainsAfterChange()
               ? "; here the rates under test act only from the change on, so only the trials "
                 "after it can tell the conditions apart"
               : "")
       << ". More runs, or runs long enough for the difference to matter, are what "
          "separates them.\n\n";
  } else {
    md << "This preset gives each condition its own seeds, so identical records are unexpected: "
          "check that the conditions really differ (`run.json` holds each run's parameters).\n\n";
  }
  return md.str();
}

}  // namespace naoxcs::experiment
