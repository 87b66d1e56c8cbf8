#pragma once

#include <string_view>

namespace naoxcs::controller {

/// When the paper's framework counts the task as learned and asks for an environment change
/// (docs/controller.md, "When is the task learned?").
enum class LearnedRule {
  /// The paper's text (III-D, IV-C) read literally: one greedy exploit trial that reaches the goal
  /// with no prediction tie anywhere on its path. A tie broken at random is a guess, not knowledge.
  kOneExploit,
  /// Stricter: an exploit trial reaches the goal and the extra exploit trial after it repeats the
  /// same goal state in the same number of steps (ties allowed).
  kRepeatedExploit,
};

/// "one-exploit" or "repeated-exploit".
std::string_view ToString(LearnedRule rule);
/// Parses the names ToString() returns; throws std::invalid_argument naming the accepted ones.
LearnedRule ParseLearnedRule(std::string_view text);

}  // namespace naoxcs::controller
