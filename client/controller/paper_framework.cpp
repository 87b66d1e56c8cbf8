#include "client/controller/paper_framework.hpp"

namespace naoxcs::controller {

FrameworkDecision PaperFramework::OnTrialEnd(const TrialSummary& trial) {
  switch (state_) {
    case FrameworkState::kLearning:
    case FrameworkState::kRelearning:
      return OnLearningTrialEnd(trial);
    case FrameworkState::kLearned:
    case FrameworkState::kWaitingForChange:
      if (trial.kind != TrialKind::kExplore && !trial.reached_goal) return StartRelearning();
      if (trial.reached_goal) memory_ = {true, trial.goal_input, trial.steps};
      return {};
    case FrameworkState::kVerifying:
      if (trial.kind == TrialKind::kExplore) return {};
      if (!trial.reached_goal) return StartRelearning();
      memory_ = {true, trial.goal_input, trial.steps};
      state_ = FrameworkState::kWaitingForChange;
      return {};
  }
  return {};
}

FrameworkDecision PaperFramework::OnLearningTrialEnd(const TrialSummary& trial) {
  FrameworkDecision decision;
  if (trial.kind == TrialKind::kExplore) {
    next_ = TrialKind::kExploit;
    return decision;
  }
  if (!trial.reached_goal) {
    memory_ = {};
    extra_exploit_ = false;
    next_ = TrialKind::kExplore;
    return decision;
  }
  if (extra_exploit_ && memory_.Holds(trial.goal_input, trial.steps)) {
    state_ = FrameworkState::kLearned;
    extra_exploit_ = false;
    next_ = TrialKind::kExploit;
    decision.request_change = true;
    decision.announce = true;
    return decision;
  }
  memory_ = {true, trial.goal_input, trial.steps};
  extra_exploit_ = true;
  next_ = TrialKind::kExploit;
  return decision;
}

FrameworkDecision PaperFramework::StartRelearning() {
  state_ = FrameworkState::kRelearning;
  memory_ = {};
  extra_exploit_ = false;
  next_ = TrialKind::kExplore;
  FrameworkDecision decision;
  decision.start_relearning = true;
  return decision;
}

void PaperFramework::OnChangeRequested() {
  if (state_ == FrameworkState::kLearned) state_ = FrameworkState::kWaitingForChange;
}

FrameworkDecision PaperFramework::OnEnvironmentChanged() {
  if (state_ == FrameworkState::kLearned || state_ == FrameworkState::kWaitingForChange) {
    state_ = FrameworkState::kVerifying;
    next_ = TrialKind::kExploit;
  }
  return {};
}

}  // namespace naoxcs::controller
