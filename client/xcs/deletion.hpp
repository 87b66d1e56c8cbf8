#pragma once

#include "client/xcs/classifier.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/population.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// Returns the deletion vote of `cl` (Butz & Wilson 2001): as * n, multiplied by
/// mean_fitness / (F / n) when the classifier is experienced (exp > theta_del) and its
/// micro-classifier fitness F / n is below delta * mean_fitness.
double DeletionVote(const Classifier& cl, double mean_fitness, const Parameters& parameters);

/// If the population holds more than N micro-classifiers, deletes one micro-classifier chosen by
/// roulette wheel over the deletion votes: its numerosity drops by one, and a classifier whose
/// numerosity reaches 0 leaves the population and every tracked set. Returns true if it deleted.
bool DeleteOne(Population& population, const Parameters& parameters, Random& random,
               TrackedSets tracked);

/// Calls DeleteOne() until the population holds at most N micro-classifiers; returns how many
/// micro-classifiers it deleted.
int DeleteToLimit(Population& population, const Parameters& parameters, Random& random,
                  TrackedSets tracked);

}  // namespace naoxcs::xcs
