#include "client/xcs/prediction_array.hpp"

#include <algorithm>

namespace naoxcs::xcs {

PredictionArray::PredictionArray(int action_count)
    : values_(static_cast<std::size_t>(action_count), 0.0),
      fitness_sums_(values_.size(), 0.0),
      plain_sums_(values_.size(), 0.0),
      numerosities_(values_.size(), 0),
      counts_(values_.size(), 0) {}

void PredictionArray::Form(const Population& population, const IndexSet& set) {
  std::fill(values_.begin(), values_.end(), 0.0);
  std::fill(fitness_sums_.begin(), fitness_sums_.end(), 0.0);
  std::fill(plain_sums_.begin(), plain_sums_.end(), 0.0);
  std::fill(numerosities_.begin(), numerosities_.end(), 0);
  std::fill(counts_.begin(), counts_.end(), 0);
  for (std::uint32_t index : set) {
    const Classifier& cl = population[index];
    const auto a = static_cast<std::size_t>(cl.action);
    values_[a] += cl.prediction * cl.fitness;
    fitness_sums_[a] += cl.fitness;
    plain_sums_[a] += cl.prediction * cl.numerosity;
    numerosities_[a] += cl.numerosity;
    ++counts_[a];
  }
  for (std::size_t a = 0; a < values_.size(); ++a) {
    if (counts_[a] == 0) {
      continue;
    }
    if (fitness_sums_[a] > 0) {
      values_[a] /= fitness_sums_[a];
    } else {
      values_[a] = plain_sums_[a] / numerosities_[a];
    }
  }
}

int PredictionArray::advocated_count() const {
  return static_cast<int>(
      std::count_if(counts_.begin(), counts_.end(), [](int c) { return c > 0; }));
}

double PredictionArray::Max() const {
  const int best = BestAction();
  return best < 0 ? 0.0 : values_[static_cast<std::size_t>(best)];
}

int PredictionArray::BestAction() const {
  int best = -1;
  for (std::size_t a = 0; a < values_.size(); ++a) {
    if (counts_[a] > 0 && (best < 0 || values_[a] > values_[static_cast<std::size_t>(best)])) {
      best = static_cast<int>(a);
    }
  }
  return best;
}

}  // namespace naoxcs::xcs
