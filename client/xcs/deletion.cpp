#include "client/xcs/deletion.hpp"

namespace naoxcs::xcs {

double DeletionVote(const Classifier& cl, double mean_fitness, const Parameters& parameters) {
  const double vote = cl.action_set_size * cl.numerosity;
  const double micro_fitness = cl.fitness / cl.numerosity;
  if (static_cast<double>(cl.experience) > parameters.theta_del &&
      micro_fitness < parameters.delta * mean_fitness && micro_fitness > 0) {
    return vote * mean_fitness / micro_fitness;
  }
  return vote;
}

bool DeleteOne(Population& population, const Parameters& parameters, Random& random,
               TrackedSets tracked) {
  if (population.micro_size() <= parameters.population_size || population.size() == 0) {
    return false;
  }
  double fitness_sum = 0;
  for (const Classifier& cl : population.classifiers()) {
    fitness_sum += cl.fitness;
  }
  const double mean_fitness = fitness_sum / static_cast<double>(population.micro_size());
  double vote_sum = 0;
  for (const Classifier& cl : population.classifiers()) {
    vote_sum += DeletionVote(cl, mean_fitness, parameters);
  }
  const double point = random.Uniform() * vote_sum;
  double sum = 0;
  std::size_t chosen = population.size() - 1;
  for (std::size_t i = 0; i < population.size(); ++i) {
    sum += DeletionVote(population[i], mean_fitness, parameters);
    if (sum > point) {
      chosen = i;
      break;
    }
  }
  if (population[chosen].numerosity > 1) {
    population.ChangeNumerosity(chosen, -1);
  } else {
    population.Remove(static_cast<std::uint32_t>(chosen), tracked);
  }
  return true;
}

int DeleteToLimit(Population& population, const Parameters& parameters, Random& random,
                  TrackedSets tracked) {
  int deleted = 0;
  while (DeleteOne(population, parameters, random, tracked)) {
    ++deleted;
  }
  return deleted;
}

}  // namespace naoxcs::xcs
