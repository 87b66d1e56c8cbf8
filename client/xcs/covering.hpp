#pragma once

#include <cstdint>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/classifier.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Returns a covering classifier for `input` and `action` (Butz & Wilson 2001): each position is
/// '#' with probability P#, else the input bit; prediction, error and fitness take their initial
/// values p_I, epsilon_I, F_I; experience 0, numerosity 1, action-set size 1, time stamp
/// `time_step`.
Classifier MakeCoveringClassifier(const BitString& input, int action, const Parameters& parameters,
                                  std::int64_t time_step, Random& random);

}  // namespace naoxcs::xcs
