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
      if (!trial.reached_goal || !memory_.ReachedWithin(trial.goal_input, trial.steps)) {
        return StartRelearning();
      }
      memory_ = {true, trial.goal_input, trial.steps};
      state_ = FrameworkState::kWaitingForChange;
      return {};
  }
  return {};
}

FrameworkDecision PaperFramework::OnLearningTrialEnd(const TrialSummary& trial) {
  if (trial.kind == TrialKind::kExplore) {
    next_ = TrialKind::kExploit;
    return {};
  }
  if (!trial.reached_goal) {
    memory_ = {};
    extra_exploit_ = false;
    next_ = TrialKind::kExplore;
    return {};
  }
  if (rule_ == LearnedRule::kOneExploit) {
    if (!trial.guessed) return Learned(trial);
    // Reaching the goal by a guess shows nothing learned: keep alternating.
    memory_ = {};
    next_ = TrialKind::kExplore;
    return {};
  }
  if (extra_exploit_ && memory_.Holds(trial.goal_input, trial.steps)) return Learned(trial);
  memory_ = {true, trial.goal_input, trial.steps};
  extra_exploit_ = true;
  next_ = TrialKind::kExploit;
  return {};
}

FrameworkDecision PaperFramework::Learned(const TrialSummary& trial) {
  memory_ = {true, trial.goal_input, trial.steps};
  state_ = FrameworkState::kLearned;
  extra_exploit_ = false;
  next_ = TrialKind::kExploit;
  FrameworkDecision decision;
  decision.request_change = true;
  decision.announce = true;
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
  switch (state_) {
    case FrameworkState::kLearned:
    case FrameworkState::kWaitingForChange:
      state_ = FrameworkState::kVerifying;
      next_ = TrialKind::kExploit;
      return {};
    case FrameworkState::kLearning:
    case FrameworkState::kRelearning:
      // Changed before anything was learned: there is no sequence to check.
      return StartRelearning();
    case FrameworkState::kVerifying:
      return {};  // a second change before the check: the check still comes next
  }
  return {};
}

}  // namespace naoxcs::controller
