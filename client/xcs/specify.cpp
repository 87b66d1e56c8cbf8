#include "client/xcs/specify.hpp"

#include "client/xcs/deletion.hpp"

namespace naoxcs::xcs {

bool ShouldSpecify(const Population& population, const IndexSet& set,
                   const Parameters& parameters) {
  double error_sum = 0;
  double experience_sum = 0;
  double numerosity_sum = 0;
  for (std::uint32_t index : set) {
    const Classifier& cl = population[index];
    error_sum += cl.error * cl.numerosity;
    experience_sum += static_cast<double>(cl.experience) * cl.numerosity;
    numerosity_sum += cl.numerosity;
  }
  if (numerosity_sum == 0 || experience_sum / numerosity_sum < parameters.specify_experience) {
    return false;
  }
  const double set_error = error_sum / numerosity_sum;
  return set_error > 0 && set_error >= 2 * population.MeanError();
}

void ApplySpecify(Population& population, const IndexSet& set, const BitString& input,
                  std::int64_t time_step, const Parameters& parameters, Random& random,
                  TrackedSets tracked) {
  double error_sum = 0;
  for (std::uint32_t index : set) {
    error_sum += population[index].error;
  }
  std::uint32_t chosen = set.back();
  if (error_sum > 0) {
    const double point = random.Uniform() * error_sum;
    double sum = 0;
    for (std::uint32_t index : set) {
      sum += population[index].error;
      if (sum > point) {
        chosen = index;
        break;
      }
    }
  } else {
    chosen = set[random.Below(set.size())];
  }
  Classifier child = population[chosen];
  for (std::size_t i = 0; i < child.condition.size(); ++i) {
    if (child.condition[i] == '#' && random.Chance(parameters.specify_probability)) {
      child.condition.Set(i, input[i] ? '1' : '0');
    }
  }
  child.numerosity = 1;
  child.experience = 0;
  child.time_stamp = time_step;
  child.fitness *= parameters.offspring_fitness_factor;
  population.Insert(std::move(child));
  DeleteToLimit(population, parameters, random, tracked);
}

}  // namespace naoxcs::xcs
