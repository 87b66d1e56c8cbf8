#include "client/xcs/subsumption.hpp"

#include <algorithm>
#include <functional>

namespace naoxcs::xcs {

bool CouldSubsume(const Classifier& cl, const Parameters& parameters) {
  return static_cast<double>(cl.experience) > parameters.theta_sub &&
         cl.error < parameters.epsilon_0;
}

bool DoesSubsume(const Classifier& general, const Classifier& specific,
                 const Parameters& parameters) {
  return general.action == specific.action && CouldSubsume(general, parameters) &&
         general.condition.IsMoreGeneral(specific.condition);
}

std::optional<std::uint32_t> RandomSubsumer(const Population& population, const Classifier& child,
                                            const Parameters& parameters, Random& random) {
  std::uint32_t count = 0;
  std::optional<std::uint32_t> chosen;
  for (std::uint32_t index = 0; index < population.size(); ++index) {
    // Reservoir sampling: the k-th subsumer found replaces the choice with probability 1/k.
    if (DoesSubsume(population[index], child, parameters) && random.Below(++count) == 0) {
      chosen = index;
    }
  }
  return chosen;
}

void RemoveAll(Population& population, std::vector<std::uint32_t> doomed, TrackedSets tracked) {
  // Removal moves the last classifier into the freed slot; going from the highest index down,
  // the moved classifier is never one still to be removed.
  std::sort(doomed.begin(), doomed.end(), std::greater<>());
  for (std::uint32_t index : doomed) {
    population.Remove(index, tracked);
  }
}

std::optional<std::uint32_t> DoActionSetSubsumption(Population& population, const IndexSet& set,
                                                    const Parameters& parameters,
                                                    TrackedSets tracked) {
  std::optional<std::uint32_t> subsumer;
  std::size_t subsumer_hashes = 0;
  for (std::uint32_t index : set) {
    const Classifier& cl = population[index];
    if (!CouldSubsume(cl, parameters)) {
      continue;
    }
    const std::size_t hashes = cl.condition.DontCareCount();
    if (!subsumer || hashes > subsumer_hashes) {
      subsumer = index;
      subsumer_hashes = hashes;
    }
  }
  if (!subsumer) {
    return std::nullopt;
  }
  std::vector<std::uint32_t> doomed;
  const Classifier& general = population[*subsumer];
  for (std::uint32_t index : set) {
    if (index != *subsumer && general.condition.IsMoreGeneral(population[index].condition)) {
      doomed.push_back(index);
    }
  }
  if (doomed.empty()) {
    return std::nullopt;
  }
  int absorbed = 0;
  for (std::uint32_t index : doomed) {
    absorbed += population[index].numerosity;
  }
  population.ChangeNumerosity(*subsumer, absorbed);
  // The subsumer may itself be renamed by the removals; find it again by identity afterwards.
  const Condition condition = general.condition;
  const int action = general.action;
  RemoveAll(population, std::move(doomed), tracked);
  return population.FindIdentical(condition, action);
}

}  // namespace naoxcs::xcs
