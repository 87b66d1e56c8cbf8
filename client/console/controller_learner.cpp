#include "client/console/controller_learner.hpp"

#include <stdexcept>
#include <utility>

#include "client/controller/paper_framework.hpp"
#include "client/xcs/xcs.hpp"

namespace naoxcs::console {

ControllerLearner::ControllerLearner(controller::LearningController& controller)
    : controller_(controller) {
  mode_ = controller.config().framework == controller::FrameworkKind::kPaper ? RunMode::kPaper
                                                                             : RunMode::kAlternate;
}

ControllerLearner::~ControllerLearner() {
  AbortTrial();
}

StepReport ControllerLearner::ToReport(const controller::StepRecord& s) const {
  StepReport r;
  r.trial = s.trial;
  r.exploit = s.kind != controller::TrialKind::kExplore;
  r.step_in_trial = s.step;
  r.bits = s.input;
  r.action = static_cast<msg::Direction>(s.action & 3);
  r.reward = s.reward;
  r.pose = {s.yaw_rad, s.pitch_rad};
  r.next_bits = s.next_input;
  r.trial_ended = s.goal || s.boundary || s.step >= controller_.config().trial.max_steps;
  return r;
}

// After every step, before the trial is finished.
void ControllerLearner::NoteSets() {
  std::set<std::size_t> m;
  std::set<std::size_t> a;
  const xcs::Xcs& x = controller_.xcs();
  for (auto i : x.match_set().indices()) m.insert(i);
  // After a non-final update [A] has moved to [A]-1; either way it is this step's action set.
  const auto& action_set = x.action_set().empty() ? x.previous_action_set() : x.action_set();
  for (auto i : action_set.indices()) a.insert(i);
  match_set_ = std::move(m);
  action_set_ = std::move(a);
}

StepReport ControllerLearner::Step() {
  StepReport report;
  try {
    if (!controller_.trial_open()) controller_.BeginTrial();
    report = ToReport(controller_.StepTrial());
  } catch (...) {
    // An unfinished trial must not leave [A]-1 behind for the next trial's first update.
    controller_.AbandonTrial();
    throw;
  }
  NoteSets();
  if (!controller_.trial_done()) return report;
  const controller::TrialResult result = controller_.FinishTrial();
  StepReport last = ToReport(result.steps.back());
  last.trial_ended = true;
  const controller::TrialRecord& t = result.record;
  msg::LearningProgress p;
  p.trial = t.trial;
  p.exploit = t.kind != controller::TrialKind::kExplore;
  p.reached_goal = t.outcome == controller::TrialOutcome::kGoal;
  p.steps = t.steps;
  p.payoff = t.payoff;
  p.macro_population = t.macro_population;
  p.micro_population = t.micro_population;
  p.robot_seconds = t.robot_seconds;
  p.framework_state = std::string(controller::ToString(controller_.state()));
  last.trial_result = p;
  return last;
}

void ControllerLearner::AbortTrial() {
  if (controller_.trial_open()) controller_.AbandonTrial();
}

void ControllerLearner::SetMode(RunMode mode) {
  switch (mode) {
    case RunMode::kExplore:
      controller_.ForceTrialKind(controller::TrialKind::kExplore);
      break;
    case RunMode::kExploit:
      controller_.ForceTrialKind(controller::TrialKind::kExploit);
      break;
    case RunMode::kAlternate:
      controller_.ForceTrialKind(std::nullopt);
      if (controller_.config().framework != controller::FrameworkKind::kWilson) {
        controller_.SetFramework(controller::FrameworkKind::kWilson);
      }
      break;
    case RunMode::kPaper:
      controller_.ForceTrialKind(std::nullopt);
      if (controller_.config().framework != controller::FrameworkKind::kPaper) {
        controller_.SetFramework(controller::FrameworkKind::kPaper);
      }
      break;
  }
  mode_ = mode;
}

void ControllerLearner::SetStrategy(controller::ExploreStrategy strategy) {
  controller_.SetStrategy(strategy);
}

controller::ExploreStrategy ControllerLearner::strategy() const {
  return controller_.config().strategy;
}

void ControllerLearner::SetLearningRates(const controller::LearningRates& rates) {
  controller_.SetLearningRates(rates);
}

controller::LearningRates ControllerLearner::learning_rates() const {
  return controller_.learning_rates();
}

FrameworkView ControllerLearner::framework() const {
  FrameworkView v;
  const controller::FrameworkState state = controller_.state();
  v.state = controller_.config().framework == controller::FrameworkKind::kWilson
                ? "alternating"
                : std::string(controller::ToString(state));
  if (const auto* paper =
          dynamic_cast<const controller::PaperFramework*>(&controller_.framework())) {
    v.goal_memory = paper->memory();
  }
  if (state == controller::FrameworkState::kLearned ||
      state == controller::FrameworkState::kWaitingForChange) {
    v.change_request = controller_.config().change_request_text;
  }
  return v;
}

std::vector<ClassifierRow> ControllerLearner::Population() const {
  const std::set<std::size_t>& m = match_set_;
  const std::set<std::size_t>& a = action_set_;
  std::vector<ClassifierRow> rows;
  const auto classifiers = controller_.xcs().population().classifiers();
  rows.reserve(classifiers.size());
  for (std::size_t i = 0; i < classifiers.size(); ++i) {
    const xcs::Classifier& c = classifiers[i];
    ClassifierRow r;
    r.id = i;
    r.condition = c.condition.ToString();
    r.action = static_cast<msg::Direction>(c.action & 3);
    r.prediction = c.prediction;
    r.error = c.error;
    r.fitness = c.fitness;
    r.experience = static_cast<std::uint32_t>(c.experience);
    r.numerosity = static_cast<std::uint32_t>(c.numerosity);
    r.in_match_set = m.count(i) > 0;
    r.in_action_set = a.count(i) > 0;
    rows.push_back(std::move(r));
  }
  return rows;
}

void ControllerLearner::SavePopulation(std::ostream& out) const {
  controller_.xcs().Save(out);
}

void ControllerLearner::LoadPopulation(const std::filesystem::path& path) {
  // Load() builds a new instance, so a bad file leaves the running XCS untouched.
  xcs::Xcs loaded = xcs::Xcs::Load(path);
  if (loaded.input_length() != 9 || loaded.action_count() != 4) {
    throw std::runtime_error(
        path.string() + " holds an XCS of " + std::to_string(loaded.input_length()) + " bits and " +
        std::to_string(loaded.action_count()) + " actions; the robot needs 9 bits and 4 actions");
  }
  AbortTrial();
  xcs::Population population = loaded.population();
  try {
    controller_.mutable_xcs().RestorePopulation(std::move(population), loaded.time_step());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path.string() + " does not fit the running XCS: " + e.what());
  }
  match_set_.clear();
  action_set_.clear();
}

void ControllerLearner::EnvironmentChanged() {
  controller_.NotifyEnvironmentChanged();
}

}  // namespace naoxcs::console
