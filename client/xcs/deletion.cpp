#include "client/xcs/deletion.hpp"

#include <algorithm>
#include <vector>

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
  const std::span<const Classifier> classifiers = population.classifiers();
  double fitness_sum = 0;
  for (const Classifier& cl : classifiers) {
    fitness_sum += cl.fitness;
  }
  const double mean_fitness = fitness_sum / static_cast<double>(population.micro_size());
  // The votes are computed once into a running sum; the roulette then only scans doubles.
  thread_local std::vector<double> running;
  running.resize(classifiers.size());
  double vote_sum = 0;
  for (std::size_t i = 0; i < classifiers.size(); ++i) {
    vote_sum += DeletionVote(classifiers[i], mean_fitness, parameters);
    running[i] = vote_sum;
  }
  const double point = random.Uniform() * vote_sum;
  const auto it = std::upper_bound(running.begin(), running.end(), point);
  const std::size_t chosen =
      it == running.end() ? classifiers.size() - 1 : static_cast<std::size_t>(it - running.begin());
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
