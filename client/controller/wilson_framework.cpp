#include "client/controller/wilson_framework.hpp"

namespace naoxcs::controller {

FrameworkDecision WilsonFramework::OnTrialEnd(const TrialSummary& trial) {
  FrameworkDecision decision;
  if (trial.kind == TrialKind::kExplore) {
    next_ = TrialKind::kExploit;
    return decision;
  }
  next_ = TrialKind::kExplore;
  if (trial.kind == TrialKind::kExploit && trial.reached_goal && !change_requested_) {
    decision.request_change = true;
  }
  return decision;
}

FrameworkDecision WilsonFramework::OnEnvironmentChanged() {
  change_requested_ = true;
  FrameworkDecision decision;
  decision.start_relearning = true;
  return decision;
}

}  // namespace naoxcs::controller
