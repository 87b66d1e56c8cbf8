#include "client/xcs/selection.hpp"

#include <cmath>

namespace naoxcs::xcs {

std::uint32_t SelectRouletteWheel(const Population& population, const IndexSet& set,
                                  Random& random) {
  double total = 0;
  for (std::uint32_t index : set) {
    total += population[index].fitness;
  }
  if (!(total > 0)) {
    return set[random.Below(set.size())];
  }
  const double point = random.Uniform() * total;
  double sum = 0;
  for (std::uint32_t index : set) {
    sum += population[index].fitness;
    if (sum > point) {
      return index;
    }
  }
  return set.back();
}

std::uint32_t SelectTournament(const Population& population, const IndexSet& set, double tau,
                               Random& random) {
  for (;;) {
    std::int64_t best = -1;
    double best_fitness = 0;
    for (std::uint32_t index : set) {
      const Classifier& cl = population[index];
      // At least one of n micro-classifiers participates with probability 1 - (1 - tau)^n.
      const double join = 1.0 - std::pow(1.0 - tau, cl.numerosity);
      if (!random.Chance(join)) {
        continue;
      }
      const double micro_fitness = cl.fitness / cl.numerosity;
      if (best < 0 || micro_fitness > best_fitness) {
        best = index;
        best_fitness = micro_fitness;
      }
    }
    if (best >= 0) {
      return static_cast<std::uint32_t>(best);
    }
  }
}

std::uint32_t SelectParent(const Population& population, const IndexSet& set,
                           const Parameters& parameters, Random& random) {
  if (parameters.selection == ParentSelection::kTournament) {
    return SelectTournament(population, set, parameters.tau, random);
  }
  return SelectRouletteWheel(population, set, random);
}

}  // namespace naoxcs::xcs
