#pragma once

#include <string>
#include <string_view>

namespace naoxcs::controller {

/// How explore trials choose actions (the paper's section III-D1).
enum class ExploreStrategy {
  kUniform,      ///< a uniformly random action of the match set, every step
  kSemiUniform,  ///< greedy with probability 1/2, otherwise uniformly random
  kConsistent,   ///< keep the action while the input does not change (see docs/controller.md)
};

/// "uniform", "semi-uniform" or "consistent".
std::string_view ToString(ExploreStrategy strategy);
/// Parses the names ToString() returns; throws std::invalid_argument naming the accepted ones.
ExploreStrategy ParseExploreStrategy(std::string_view text);

/// How a consistent-action explore trial chooses its first move (docs/controller.md). The paper
/// says only that explore trials explore; drawing the move uniformly is naoxcs's default reading.
enum class ExploreStart {
  kUniform,  ///< uniformly among the advocated moves, every trial
  /// Uniformly among the advocated moves no explore trial has started with from this view since
  /// the run began or the environment last changed; once every one has, a new round begins.
  kFresh,
};

/// "uniform" or "fresh".
std::string_view ToString(ExploreStart start);
/// Parses the names ToString() returns; throws std::invalid_argument naming the accepted ones.
ExploreStart ParseExploreStart(std::string_view text);

}  // namespace naoxcs::controller
