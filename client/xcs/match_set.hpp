#pragma once

#include <cstddef>
#include <vector>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/population.hpp"

namespace naoxcs::xcs {

/// The match set [M]: the classifiers whose condition matches the current input.
class MatchSet {
 public:
  /// Replaces the set with every classifier of `population` matching `input`.
  void Form(const Population& population, const BitString& input) {
    population.Match(input, indices_);
  }

  /// Returns the indices into the population.
  const IndexSet& indices() const { return indices_; }

  /// Returns the indices for adding covering classifiers and for tracking removals.
  IndexSet& mutable_indices() { return indices_; }

  /// Returns true if the set holds no classifier.
  bool empty() const { return indices_.empty(); }

  /// Returns the number of macro-classifiers in the set.
  std::size_t size() const { return indices_.size(); }

  /// Empties the set.
  void Clear() { indices_.clear(); }

 private:
  IndexSet indices_;
};

}  // namespace naoxcs::xcs
