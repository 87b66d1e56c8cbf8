#pragma once

#include "client/xcs/classifier.hpp"
#include "client/xcs/parameters.hpp"
#include "client/xcs/population.hpp"

namespace naoxcs::xcs {

/// Returns the accuracy kappa of `cl` (equation 6): 1 if error < epsilon_0, else
/// alpha * (error / epsilon_0)^-nu.
double Accuracy(const Classifier& cl, const Parameters& parameters);

/// Updates every classifier of `set` towards `payoff` (Butz & Wilson 2001, UPDATE SET), with the
/// moyenne adaptative modifiee (MAM): experience grows by one; prediction (equation 1, rate
/// beta_p) and prediction error towards |payoff - p| (equation 4, rate beta_eps) in the order of
/// parameters.update_order (prediction-first measures the error against the moved p, error-first
/// against the p before this update), then the action-set-size estimate towards the set's micro
/// size (rate beta_as). While exp < 1/beta a quantity is the plain average of its targets so far
/// (rate 1/exp) instead of beta. Then the fitness of the set is updated (UpdateFitness).
void UpdateSet(Population& population, const IndexSet& set, double payoff,
               const Parameters& parameters);

/// Updates fitness in `set` (equations 5 to 7): each F moves with rate beta_F towards the relative
/// accuracy kappa * n / sum over the set of kappa * n.
void UpdateFitness(Population& population, const IndexSet& set, const Parameters& parameters);

}  // namespace naoxcs::xcs
