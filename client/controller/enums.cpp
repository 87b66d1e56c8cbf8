#include <stdexcept>
#include <string>

#include "client/controller/explore_strategy.hpp"
#include "client/controller/framework_state.hpp"
#include "client/controller/trial_kind.hpp"

namespace naoxcs::controller {

std::string_view ToString(ExploreStrategy strategy) {
  switch (strategy) {
    case ExploreStrategy::kUniform:
      return "uniform";
    case ExploreStrategy::kSemiUniform:
      return "semi-uniform";
    case ExploreStrategy::kConsistent:
      return "consistent";
  }
  return "?";
}

ExploreStrategy ParseExploreStrategy(std::string_view text) {
  for (auto s :
       {ExploreStrategy::kUniform, ExploreStrategy::kSemiUniform, ExploreStrategy::kConsistent}) {
    if (text == ToString(s)) return s;
  }
  throw std::invalid_argument("unknown explore strategy '" + std::string(text) +
                              "' (expected uniform, semi-uniform or consistent)");
}

std::string_view ToString(FrameworkKind kind) {
  switch (kind) {
    case FrameworkKind::kWilson:
      return "wilson";
    case FrameworkKind::kPaper:
      return "paper";
  }
  return "?";
}

FrameworkKind ParseFrameworkKind(std::string_view text) {
  if (text == "wilson") return FrameworkKind::kWilson;
  if (text == "paper") return FrameworkKind::kPaper;
  throw std::invalid_argument("unknown framework '" + std::string(text) +
                              "' (expected wilson or paper)");
}

std::string_view ToString(FrameworkState state) {
  switch (state) {
    case FrameworkState::kLearning:
      return "learning";
    case FrameworkState::kLearned:
      return "learned";
    case FrameworkState::kWaitingForChange:
      return "waiting-for-change";
    case FrameworkState::kVerifying:
      return "verifying";
    case FrameworkState::kRelearning:
      return "relearning";
  }
  return "?";
}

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
