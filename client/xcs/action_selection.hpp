#pragma once

#include <functional>

#include "client/xcs/prediction_array.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// The action-selection hook: given the prediction array and the XCS instance's generator, return
/// an action in [0, action_count). Callers add their own explore strategies as selectors; using the
/// instance's generator keeps a run reproducible from its seed.
using ActionSelector = std::function<int(const PredictionArray&, Random&)>;

/// Picks uniformly among the advocated actions, or among all actions when none is advocated.
ActionSelector RandomActionSelector();

/// Picks the advocated action with the highest prediction (the lowest such action on a tie); when
/// none is advocated it picks uniformly among all actions.
ActionSelector GreedyActionSelector();

/// Semi-uniform (epsilon-greedy): with probability `p_explore` the random selector, else greedy.
ActionSelector SemiUniformActionSelector(double p_explore);

}  // namespace naoxcs::xcs
