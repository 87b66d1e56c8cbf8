#pragma once

#include <string>

#include "client/controller/explore_strategy.hpp"
#include "client/controller/framework_kind.hpp"
#include "client/controller/learned_rule.hpp"
#include "client/controller/learning_rates.hpp"
#include "client/controller/trial_config.hpp"

namespace naoxcs::controller {

/// How the learning controller runs its trials.
struct ControllerConfig {
  ExploreStrategy strategy = ExploreStrategy::kConsistent;
  /// How a consistent-action explore trial chooses its first move.
  ExploreStart explore_start = ExploreStart::kUniform;
  FrameworkKind framework = FrameworkKind::kPaper;
  /// The paper framework's test of "learned" (docs/controller.md).
  LearnedRule learned_rule = LearnedRule::kOneExploit;
  TrialConfig trial;
  /// The rates a run starts with (the paper's default 0.2 each) ...
  LearningRates rates;
  /// ... and the ones it switches to for relearning: when the paper's framework finds that the old
  /// sequence fails after a change, or when the environment changes under Wilson's framework.
  LearningRates relearning_rates;
  double semi_uniform_p_greedy = 0.5;  ///< the semi-uniform strategy's chance of a greedy move
  /// What the robot says when it has learned and asks for an environment change.
  std::string change_request_text =
      "I have learned where the target is. Please change the environment.";

  /// Throws std::invalid_argument naming every bad field.
  void Validate() const;
};

}  // namespace naoxcs::controller
