#pragma once

#include <string_view>

namespace naoxcs::controller {

/// What a trial is for.
enum class TrialKind {
  kExplore,  ///< the explore strategy picks actions and the XCS learns
  kExploit,  ///< greedy actions, no learning
  kTest,     ///< greedy actions, no learning, after the training trials
};

/// How a trial ended (the paper's section IV-A4).
enum class TrialOutcome {
  kGoal,       ///< the centre bit came on
  kBoundary,   ///< the head touched the boundary: a failed trial
  kStepLimit,  ///< N_s steps without goal or boundary
};

/// "explore", "exploit" or "test".
std::string_view ToString(TrialKind kind);
/// "goal", "boundary" or "step-limit".
std::string_view ToString(TrialOutcome outcome);

}  // namespace naoxcs::controller
