#pragma once

#include <optional>

#include "client/xcs/classifier.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/population.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Returns true if `cl` may subsume others: experience > theta_sub and error < epsilon_0.
bool CouldSubsume(const Classifier& cl, const Parameters& parameters);

/// Returns true if `general` subsumes `specific`: same action, CouldSubsume(general), and
/// general's condition is strictly more general than specific's.
bool DoesSubsume(const Classifier& general, const Classifier& specific,
                 const Parameters& parameters);

/// Returns a classifier of `population` that subsumes `child` (DoesSubsume), drawn uniformly from
/// all that do, or nothing if none does: GA subsumption's search of the whole population when no
/// parent subsumes the offspring (xcspp). Draws from `random` only when a subsumer exists.
std::optional<std::uint32_t> RandomSubsumer(const Population& population, const Classifier& child,
                                            const Parameters& parameters, Random& random);

/// Action-set subsumption (Butz & Wilson 2001): the most general classifier of `set` that could
/// subsume (most '#', the earliest on a tie) absorbs every classifier of `set` it is more general
/// than: their numerosity moves to it and they leave the population and every tracked set.
/// Returns the index of the subsumer, if one absorbed anything. `set` should be one of `tracked`.
std::optional<std::uint32_t> DoActionSetSubsumption(Population& population, const IndexSet& set,
                                                    const Parameters& parameters,
                                                    TrackedSets tracked);

/// Removes the classifiers `doomed` (indices, any order, no duplicates) from `population` and the
/// tracked sets, in an order that keeps the remaining indices in `doomed` valid.
void RemoveAll(Population& population, std::vector<std::uint32_t> doomed, TrackedSets tracked);

}  // namespace naoxcs::xcs
