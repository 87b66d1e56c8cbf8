#pragma once

#include <cstddef>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/match_set.hpp"
#include "client/xcs/population.hpp"

namespace naoxcs::xcs {

/// How the classifiers of an action set relate to an input (the paper's consistent actions, III-D).
enum class SetMatch {
  kAll,   ///< Every classifier of the set matches the input (also reported for an empty set).
  kNone,  ///< No classifier of the set matches the input.
  kSome,  ///< Some classifiers match and some do not.
};

/// The action set [A]: the match-set classifiers that advocate the chosen action.
class ActionSet {
 public:
  /// Replaces the set with the classifiers of `match_set` whose action is `action`.
  void Form(const Population& population, const MatchSet& match_set, int action);

  /// Returns the action the set was formed for (-1 when never formed or cleared).
  int action() const { return action_; }

  /// Returns the indices into the population.
  const IndexSet& indices() const { return indices_; }

  /// Returns the indices for tracking removals.
  IndexSet& mutable_indices() { return indices_; }

  /// Returns true if the set holds no classifier.
  bool empty() const { return indices_.empty(); }

  /// Returns the number of macro-classifiers in the set.
  std::size_t size() const { return indices_.size(); }

  /// Returns the number of micro-classifiers in the set.
  std::int64_t MicroSize(const Population& population) const;

  /// Reports whether `input` matches all, none or some of the set's classifiers.
  SetMatch MatchAgainst(const Population& population, const BitString& input) const;

  /// Keeps only the classifiers that match `input`; returns how many remain.
  std::size_t Restrict(const Population& population, const BitString& input);

  /// Empties the set and forgets its action.
  void Clear() {
    indices_.clear();
    action_ = -1;
  }

 private:
  IndexSet indices_;
  int action_ = -1;
};

}  // namespace naoxcs::xcs
