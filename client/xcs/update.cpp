#include "client/xcs/update.hpp"

#include <cmath>

namespace naoxcs::xcs {

namespace {

// MAM: the first 1/beta updates average the targets, later ones use the fixed rate.
double Rate(double beta, std::int64_t experience) {
  const double average = 1.0 / static_cast<double>(experience);
  return average > beta ? average : beta;
}

}  // namespace

double Accuracy(const Classifier& cl, const Parameters& parameters) {
  if (cl.error < parameters.epsilon_0) {
    return 1.0;
  }
  return parameters.alpha * std::pow(cl.error / parameters.epsilon_0, -parameters.nu);
}

void UpdateSet(Population& population, const IndexSet& set, double payoff,
               const Parameters& parameters) {
  double set_size = 0;
  for (std::uint32_t index : set) {
    set_size += population[index].numerosity;
  }
  for (std::uint32_t index : set) {
    Classifier& cl = population.mutable_classifier(index);
    ++cl.experience;
    const double rate_p = Rate(parameters.beta_p, cl.experience);
    const double rate_eps = Rate(parameters.beta_eps, cl.experience);
    if (parameters.update_order == UpdateOrder::kErrorFirst) {
      cl.error += rate_eps * (std::abs(payoff - cl.prediction) - cl.error);
      cl.prediction += rate_p * (payoff - cl.prediction);
    } else {
      cl.prediction += rate_p * (payoff - cl.prediction);
      cl.error += rate_eps * (std::abs(payoff - cl.prediction) - cl.error);
    }
    cl.action_set_size += Rate(parameters.beta_as, cl.experience) * (set_size - cl.action_set_size);
  }
  UpdateFitness(population, set, parameters);
}

void UpdateFitness(Population& population, const IndexSet& set, const Parameters& parameters) {
  double accuracy_sum = 0;
  for (std::uint32_t index : set) {
    const Classifier& cl = population[index];
    accuracy_sum += Accuracy(cl, parameters) * cl.numerosity;
  }
  if (!(accuracy_sum > 0)) {
    return;
  }
  for (std::uint32_t index : set) {
    Classifier& cl = population.mutable_classifier(index);
    const double relative = Accuracy(cl, parameters) * cl.numerosity / accuracy_sum;
    cl.fitness += parameters.beta_f * (relative - cl.fitness);
  }
}

}  // namespace naoxcs::xcs
