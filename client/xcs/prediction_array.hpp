#pragma once

#include <cstddef>
#include <vector>

#include "client/xcs/population.hpp"

namespace naoxcs::xcs {

/// The prediction array: for each action, the fitness-weighted mean prediction of the match-set
/// classifiers that advocate it.
///
/// An action no classifier of [M] advocates is reported as not advocated (advocated() is false and
/// value() is 0); it never competes in greedy selection or in max(). If every advocate has zero
/// fitness (possible with F_I = 0) the value is their numerosity-weighted mean prediction.
class PredictionArray {
 public:
  /// Creates an array for `action_count` actions, all not advocated.
  explicit PredictionArray(int action_count = 0);

  /// Recomputes the array from the classifiers `set` holds.
  void Form(const Population& population, const IndexSet& set);

  /// Returns the number of actions.
  int action_count() const { return static_cast<int>(values_.size()); }

  /// Returns the system prediction P(a) for `action` (0 when not advocated).
  double value(int action) const { return values_[static_cast<std::size_t>(action)]; }

  /// Returns true if at least one classifier of [M] advocates `action`.
  bool advocated(int action) const { return counts_[static_cast<std::size_t>(action)] > 0; }

  /// Returns how many macro-classifiers of [M] advocate `action`.
  int advocate_count(int action) const { return counts_[static_cast<std::size_t>(action)]; }

  /// Returns the number of advocated actions.
  int advocated_count() const;

  /// Returns true if no action is advocated ([M] is empty).
  bool empty() const { return advocated_count() == 0; }

  /// Returns the largest value over advocated actions, or 0 when none is advocated.
  double Max() const;

  /// Returns the advocated action with the largest value (the lowest such action on a tie), or -1
  /// when none is advocated.
  int BestAction() const;

 private:
  std::vector<double> values_;
  std::vector<double> fitness_sums_;
  std::vector<double> plain_sums_;
  std::vector<int> numerosities_;
  std::vector<int> counts_;
};

}  // namespace naoxcs::xcs
