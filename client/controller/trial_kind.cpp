#include "client/controller/trial_kind.hpp"

namespace naoxcs::controller {

std::string_view ToString(TrialKind kind) {
  switch (kind) {
    case TrialKind::kExplore:
      return "explore";
    case TrialKind::kExploit:
      return "exploit";
    case TrialKind::kTest:
      return "test";
  }
  return "?";
}

std::string_view ToString(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::kGoal:
      return "goal";
    case TrialOutcome::kBoundary:
      return "boundary";
    case TrialOutcome::kStepLimit:
      return "step-limit";
  }
  return "?";
}

}  // namespace naoxcs::controller
