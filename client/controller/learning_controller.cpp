#include "client/controller/learning_controller.hpp"

#include <sstream>
#include <stdexcept>

#include "common/log.hpp"

namespace naoxcs::controller {
namespace {

xcs::Xcs Checked(xcs::Xcs xcs) {
  if (xcs.input_length() != 9 || xcs.action_count() != 4) {
    std::ostringstream message;
    message << "the controller needs an XCS of 9 input bits and 4 actions, got "
            << xcs.input_length() << " bits and " << xcs.action_count() << " actions";
    throw std::invalid_argument(message.str());
  }
  return xcs;
}

}  // namespace

LearningController::LearningController(client::RobotLink& link, xcs::Xcs xcs,
                                       const vision::GridConfig& grid,
                                       const ControllerConfig& config, std::uint64_t seed)
    : config_((config.Validate(), config)),
      xcs_(Checked(std::move(xcs))),
      environment_(link, grid, config.trial),
      selector_(seed),
      runner_(environment_, xcs_, selector_),
      framework_(MakeTrialFramework(config.framework, config.learned_rule)),
      link_(link) {
  SetLearningRates(config_.rates);
  BindExploreStarts();
}

void LearningController::BindExploreStarts() {
  runner_.set_explore_starts(
      config_.explore_start == ExploreStart::kFresh ? &carried_.explore_starts : nullptr);
}

void LearningController::SetLearningRates(const LearningRates& rates) {
  rates.Validate();
  xcs::Parameters parameters = xcs_.parameters();
  parameters.beta_p = rates.prediction;
  parameters.beta_eps = rates.error;
  parameters.beta_f = rates.fitness;
  xcs_.set_parameters(parameters);
}

LearningRates LearningController::learning_rates() const {
  const xcs::Parameters& p = xcs_.parameters();
  return {p.beta_p, p.beta_eps, p.beta_f};
}

LearningController::Checkpoint LearningController::SaveCheckpoint() const {
  if (runner_.open()) {
    throw std::logic_error("LearningController::SaveCheckpoint() needs no trial to be open");
  }
  return {xcs_, selector_, framework_->Clone(), config_, carried_, runner_.last_end()};
}

void LearningController::RestoreCheckpoint(const Checkpoint& checkpoint) {
  if (runner_.open()) runner_.Abandon();
  xcs_ = checkpoint.xcs;
  selector_ = checkpoint.selector;
  framework_ = checkpoint.framework->Clone();
  config_ = checkpoint.config;
  carried_ = checkpoint.carried;
  BindExploreStarts();
  runner_.RestoreLastEnd(checkpoint.last_end);
}

TrialResult LearningController::RunTrial() {
  return Run(carried_.forced_kind ? *carried_.forced_kind : framework_->NextTrial());
}

void LearningController::ForceTrialKind(std::optional<TrialKind> kind) {
  if (kind && *kind == TrialKind::kTest) {
    throw std::invalid_argument("a forced training trial must be explore or exploit, not test");
  }
  carried_.forced_kind = kind;
}

void LearningController::SetFramework(FrameworkKind kind) {
  framework_ = MakeTrialFramework(kind, config_.learned_rule);
  config_.framework = kind;
}

TrialResult LearningController::RunTestTrial() {
  return Run(TrialKind::kTest);
}

void LearningController::NotifyEnvironmentChanged() {
  ++carried_.changes_made;
  carried_.changed_since_last_trial = true;
  carried_.explore_starts.clear();
  Apply(framework_->OnEnvironmentChanged());
}

TrialResult LearningController::Run(TrialKind kind) {
  Begin(kind);
  while (!runner_.done()) runner_.Step();
  return FinishTrial();
}

void LearningController::BeginTrial() {
  Begin(carried_.forced_kind ? *carried_.forced_kind : framework_->NextTrial());
}

void LearningController::Begin(TrialKind kind) {
  state_at_begin_ = framework_->state();
  runner_.Begin(++carried_.trials_run, kind, config_.strategy, config_.semi_uniform_p_greedy);
}

TrialResult LearningController::FinishTrial() {
  TrialResult result = runner_.Finish();
  result.record.state = state_at_begin_;
  result.record.environment_changed = carried_.changed_since_last_trial;
  carried_.changed_since_last_trial = false;
  for (StepRecord& step : result.steps) step.trial = result.record.trial;

  TrialSummary summary;
  summary.kind = result.record.kind;
  summary.reached_goal = result.record.outcome == TrialOutcome::kGoal;
  summary.goal_input = result.record.goal_input;
  summary.steps = result.record.steps;
  for (const StepRecord& step : result.steps)
    summary.guessed = summary.guessed || IsGuess(step.choice);
  Apply(framework_->OnTrialEnd(summary));
  return result;
}

void LearningController::Apply(const FrameworkDecision& decision) {
  if (decision.start_relearning) {
    NAOXCS_LOG(kDebug, "relearning with rates " << config_.relearning_rates.ToString());
    SetLearningRates(config_.relearning_rates);
  }
  if (!decision.request_change) return;
  ++carried_.changes_requested;
  if (decision.announce) link_.Say(config_.change_request_text);
  framework_->OnChangeRequested();
  if (change_handler_ && change_handler_()) NotifyEnvironmentChanged();
}

}  // namespace naoxcs::controller
