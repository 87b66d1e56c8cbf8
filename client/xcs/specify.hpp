#pragma once

#include <cstdint>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/population.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Returns true if Lanzi's Specify should act in `set` (XCSS, 1999): the set's numerosity-weighted
/// mean prediction error is at least twice the population's, and its mean experience is at least
/// N_sp.
bool ShouldSpecify(const Population& population, const IndexSet& set, const Parameters& parameters);

/// Applies Specify without the trigger test: picks a classifier of `set` with probability
/// proportional to its prediction error, copies it, turns each '#' of the copy into the bit of
/// `input` with probability P_sp, and inserts the copy (numerosity 1, experience 0, time stamp
/// `time_step`, the parent's prediction and error, fitness times offspring_fitness_factor); then
/// deletes until the population fits N. The offspring is more specific than its parent and still
/// matches `input`, which counters the over-general classifiers plain XCS keeps in aliased states.
void ApplySpecify(Population& population, const IndexSet& set, const BitString& input,
                  std::int64_t time_step, const Parameters& parameters, Random& random,
                  TrackedSets tracked);

}  // namespace naoxcs::xcs
