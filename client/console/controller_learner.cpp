#include "client/console/controller_learner.hpp"

#include <stdexcept>
#include <utility>

#include "client/controller/paper_framework.hpp"
#include "client/xcs/xcs.hpp"

namespace naoxcs::console {

namespace {

controller::ExploreStrategy ToController(Strategy s) {
  switch (s) {
    case Strategy::kUniform:
      return controller::ExploreStrategy::kUniform;
    case Strategy::kSemiUniform:
      return controller::ExploreStrategy::kSemiUniform;
    case Strategy::kConsistent:
      return controller::ExploreStrategy::kConsistent;
  }
  return controller::ExploreStrategy::kConsistent;
}

}  // namespace

ControllerLearner::ControllerLearner(controller::LearningController& controller)
    : controller_(controller) {
  mode_ = controller.config().framework == controller::FrameworkKind::kPaper ? RunMode::kPaper
                                                                             : RunMode::kAlternate;
  controller_.set_step_observer([this](const controller::StepRecord& s) { Observe(s); });
  worker_ = std::thread([this] { Work(); });
}

ControllerLearner::~ControllerLearner() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    abort_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  controller_.set_step_observer({});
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

// On the worker thread, inside RunTrial(), after every step.
void ControllerLearner::Observe(const controller::StepRecord& step) {
  StepReport report = ToReport(step);
  std::set<std::size_t> m;
  std::set<std::size_t> a;
  const xcs::Xcs& x = controller_.xcs();
  for (auto i : x.match_set().indices()) m.insert(i);
  // After a non-final update [A] has moved to [A]-1; either way it is this step's action set.
  const auto& action_set = x.action_set().empty() ? x.previous_action_set() : x.action_set();
  for (auto i : action_set.indices()) a.insert(i);
  std::unique_lock lock(mutex_);
  match_set_ = std::move(m);
  action_set_ = std::move(a);
  // The trial's last step is reported once RunTrial() returns, with the trial's record.
  if (report.trial_ended) return;
  report_ = std::move(report);
  want_step_ = false;
  cv_.notify_all();
  cv_.wait(lock, [&] { return want_step_ || abort_; });
  if (abort_) throw Aborted{};
}

void ControllerLearner::Work() {
  std::unique_lock lock(mutex_);
  while (true) {
    cv_.wait(lock, [&] { return quit_ || want_step_; });
    if (quit_) return;
    in_trial_ = true;
    abort_ = false;
    lock.unlock();
    std::optional<controller::TrialResult> result;
    std::exception_ptr error;
    try {
      result = controller_.RunTrial();
    } catch (const Aborted&) {
      // An unfinished trial must not leave [A]-1 behind for the next trial's first update.
      controller_.mutable_xcs().EndProblem();
    } catch (...) {
      error = std::current_exception();
      controller_.mutable_xcs().EndProblem();
    }
    lock.lock();
    in_trial_ = false;
    abort_ = false;
    if (result && !result->steps.empty()) {
      StepReport last = ToReport(result->steps.back());
      last.trial_ended = true;
      const controller::TrialRecord& t = result->record;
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
      report_ = std::move(last);
      want_step_ = false;
    } else if (error) {
      error_ = error;
      want_step_ = false;
    }
    cv_.notify_all();
  }
}

StepReport ControllerLearner::Step() {
  std::unique_lock lock(mutex_);
  report_.reset();
  error_ = nullptr;
  want_step_ = true;
  cv_.notify_all();
  cv_.wait(lock, [&] { return report_.has_value() || error_ != nullptr; });
  if (error_) {
    std::exception_ptr e = std::exchange(error_, nullptr);
    std::rethrow_exception(e);
  }
  StepReport r = std::move(*report_);
  report_.reset();
  return r;
}

void ControllerLearner::AbortTrial() {
  std::unique_lock lock(mutex_);
  if (!in_trial_) return;
  abort_ = true;
  cv_.notify_all();
  cv_.wait(lock, [&] { return !in_trial_; });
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

void ControllerLearner::SetStrategy(Strategy strategy) {
  controller_.SetStrategy(ToController(strategy));
}

Strategy ControllerLearner::strategy() const {
  switch (controller_.config().strategy) {
    case controller::ExploreStrategy::kUniform:
      return Strategy::kUniform;
    case controller::ExploreStrategy::kSemiUniform:
      return Strategy::kSemiUniform;
    case controller::ExploreStrategy::kConsistent:
      return Strategy::kConsistent;
  }
  return Strategy::kConsistent;
}

void ControllerLearner::SetLearningRates(const LearningRates& rates) {
  controller_.SetLearningRates({rates.beta_p, rates.beta_eps, rates.beta_f});
}

LearningRates ControllerLearner::learning_rates() const {
  const controller::LearningRates r = controller_.learning_rates();
  return {r.prediction, r.error, r.fitness};
}

FrameworkView ControllerLearner::framework() const {
  FrameworkView v;
  const controller::FrameworkState state = controller_.state();
  v.state = controller_.config().framework == controller::FrameworkKind::kWilson
                ? "alternating"
                : std::string(controller::ToString(state));
  if (const auto* paper =
          dynamic_cast<const controller::PaperFramework*>(&controller_.framework())) {
    if (paper->memory().valid) {
      v.goal_memory = GoalMemory{paper->memory().goal_input, paper->memory().steps};
    }
  }
  if (state == controller::FrameworkState::kLearned ||
      state == controller::FrameworkState::kWaitingForChange) {
    v.change_request = controller_.config().change_request_text;
  }
  return v;
}

std::vector<ClassifierRow> ControllerLearner::Population() const {
  std::set<std::size_t> m;
  std::set<std::size_t> a;
  {
    std::lock_guard lock(mutex_);
    m = match_set_;
    a = action_set_;
  }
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

void ControllerLearner::SavePopulation(const std::filesystem::path& path) const {
  controller_.xcs().Save(path);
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
  std::lock_guard lock(mutex_);
  match_set_.clear();
  action_set_.clear();
}

void ControllerLearner::EnvironmentChanged() {
  controller_.NotifyEnvironmentChanged();
}

}  // namespace naoxcs::console
