#pragma once

#include <cstdint>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/population.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Returns true if the niche GA should run in `set` at time `time_step` (equation 3): the
/// numerosity-weighted mean of time_step - ts over the set exceeds theta_GA.
bool ShouldRunGa(const Population& population, const IndexSet& set, std::int64_t time_step,
                 const Parameters& parameters);

/// Runs the niche GA in `set` (Butz & Wilson 2001, RUN GA) without the trigger test: sets every
/// time stamp of the set to `time_step`; selects two parents; copies them into two offspring with
/// numerosity 1 and experience 0 (fitness divided by the parent's numerosity for offspring_fitness
/// per-micro); with probability chi crosses them over, and then both offspring
/// take the parents' mean prediction, error and fitness; multiplies offspring fitness by
/// offspring_fitness_factor; mutates them (niche mutation around `input`, or free); then each
/// offspring subsumed by a parent (with GA subsumption on) adds one to that parent's numerosity,
/// else (with ga_subsumption_fallback) to a random subsumer of the population, else it is
/// inserted; finally deletes until the population fits N. `set` must not be empty and
/// should be one of `tracked`.
void RunGa(Population& population, const IndexSet& set, const BitString& input, int action_count,
           std::int64_t time_step, const Parameters& parameters, Random& random,
           TrackedSets tracked);

}  // namespace naoxcs::xcs
