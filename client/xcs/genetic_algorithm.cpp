#include "client/xcs/genetic_algorithm.hpp"

#include "client/xcs/crossover.hpp"
#include "client/xcs/deletion.hpp"
#include "client/xcs/mutation.hpp"
#include "client/xcs/selection.hpp"
#include "client/xcs/subsumption.hpp"

namespace naoxcs::xcs {

bool ShouldRunGa(const Population& population, const IndexSet& set, std::int64_t time_step,
                 const Parameters& parameters) {
  double stamp_sum = 0;
  double numerosity_sum = 0;
  for (std::uint32_t index : set) {
    const Classifier& cl = population[index];
    stamp_sum += static_cast<double>(cl.time_stamp) * cl.numerosity;
    numerosity_sum += cl.numerosity;
  }
  if (numerosity_sum == 0) {
    return false;
  }
  return static_cast<double>(time_step) - stamp_sum / numerosity_sum > parameters.theta_ga;
}

void RunGa(Population& population, const IndexSet& set, const BitString& input, int action_count,
           std::int64_t time_step, const Parameters& parameters, Random& random,
           TrackedSets tracked) {
  for (std::uint32_t index : set) {
    population.mutable_classifier(index).time_stamp = time_step;
  }
  const std::uint32_t parent1 = SelectParent(population, set, parameters, random);
  const std::uint32_t parent2 = SelectParent(population, set, parameters, random);
  Classifier child[2] = {population[parent1], population[parent2]};
  const std::uint32_t parent[2] = {parent1, parent2};
  for (int i = 0; i < 2; ++i) {
    Classifier& c = child[i];
    if (parameters.offspring_fitness == OffspringFitness::kPerMicro) {
      c.fitness /= population[parent[i]].numerosity;
    }
    c.numerosity = 1;
    c.experience = 0;
  }
  if (random.Chance(parameters.chi)) {
    Crossover(child[0].condition, child[1].condition, parameters.crossover, random);
    const Classifier& p1 = population[parent1];
    const Classifier& p2 = population[parent2];
    const double prediction = (p1.prediction + p2.prediction) / 2;
    const double error = (p1.error + p2.error) / 2;
    const double fitness = (child[0].fitness + child[1].fitness) / 2;
    for (Classifier& c : child) {
      c.prediction = prediction;
      c.error = error;
      c.fitness = fitness;
    }
  }
  for (Classifier& c : child) {
    c.fitness *= parameters.offspring_fitness_factor;
    Mutate(c.condition, c.action, input, action_count, parameters, random);
  }
  // Both offspring are placed before any deletion so the parents' indices stay valid.
  for (Classifier& c : child) {
    if (parameters.do_ga_subsumption) {
      if (DoesSubsume(population[parent1], c, parameters)) {
        population.ChangeNumerosity(parent1, 1);
        continue;
      }
      if (DoesSubsume(population[parent2], c, parameters)) {
        population.ChangeNumerosity(parent2, 1);
        continue;
      }
      if (parameters.ga_subsumption_fallback) {
        if (const auto subsumer = RandomSubsumer(population, c, parameters, random)) {
          population.ChangeNumerosity(*subsumer, 1);
          continue;
        }
      }
    }
    population.Insert(std::move(c));
  }
  DeleteToLimit(population, parameters, random, tracked);
}

}  // namespace naoxcs::xcs
