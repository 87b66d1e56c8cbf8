#pragma once

#include <cstdint>

#include "client/xcs/condition.hpp"

namespace naoxcs::xcs {

/// One macro-classifier: a condition-action rule with the statistics XCS keeps for it.
///
/// A macro-classifier stands for `numerosity` identical micro-classifiers. `fitness` is the
/// macro-classifier's fitness (the sum over its micro-classifiers), as in Butz & Wilson (2001).
/// Once a classifier is in a Population its condition and action are fixed; only the statistics
/// change.
struct Classifier {
  Condition condition;          ///< The ternary condition.
  int action = 0;               ///< The advocated action, 0 <= action < number of actions.
  double prediction = 10.0;     ///< p: the predicted payoff.
  double error = 0.0;           ///< epsilon: the estimated absolute prediction error.
  double fitness = 0.01;        ///< F: the accuracy-based fitness.
  std::int64_t experience = 0;  ///< exp: how many times the classifier was updated.
  std::int64_t time_stamp = 0;  ///< ts: the time step of the last GA in an action set holding it.
  double action_set_size =
      1;               ///< as: the estimated size (in micro-classifiers) of its action sets.
  int numerosity = 1;  ///< n: how many micro-classifiers this macro-classifier stands for.

  friend bool operator==(const Classifier&, const Classifier&) = default;
};

}  // namespace naoxcs::xcs
