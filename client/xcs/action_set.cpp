#include "client/xcs/action_set.hpp"

namespace naoxcs::xcs {

void ActionSet::Form(const Population& population, const MatchSet& match_set, int action) {
  indices_.clear();
  action_ = action;
  for (std::uint32_t index : match_set.indices()) {
    if (population.action(index) == action) {
      indices_.push_back(index);
    }
  }
}

std::int64_t ActionSet::MicroSize(const Population& population) const {
  std::int64_t sum = 0;
  for (std::uint32_t index : indices_) {
    sum += population[index].numerosity;
  }
  return sum;
}

SetMatch ActionSet::MatchAgainst(const Population& population, const BitString& input) const {
  std::size_t matching = 0;
  for (std::uint32_t index : indices_) {
    matching += population.Matches(index, input) ? 1 : 0;
  }
  if (matching == indices_.size()) {
    return SetMatch::kAll;
  }
  return matching == 0 ? SetMatch::kNone : SetMatch::kSome;
}

std::size_t ActionSet::Restrict(const Population& population, const BitString& input) {
  std::erase_if(indices_, [&](std::uint32_t index) { return !population.Matches(index, input); });
  return indices_.size();
}

}  // namespace naoxcs::xcs
