#include "client/xcs/mutation.hpp"

namespace naoxcs::xcs {

void MutateNiche(Condition& condition, const BitString& input, double mu, Random& random) {
  for (std::size_t i = 0; i < condition.size(); ++i) {
    if (!random.Chance(mu)) {
      continue;
    }
    if (condition[i] == '#') {
      condition.Set(i, input[i] ? '1' : '0');
    } else {
      condition.Set(i, '#');
    }
  }
}

void MutateFree(Condition& condition, double mu, Random& random) {
  static constexpr char kOthers[3][2] = {{'1', '#'}, {'0', '#'}, {'0', '1'}};
  for (std::size_t i = 0; i < condition.size(); ++i) {
    if (!random.Chance(mu)) {
      continue;
    }
    const char current = condition[i];
    const int row = current == '0' ? 0 : (current == '1' ? 1 : 2);
    condition.Set(i, kOthers[row][random.Below(2)]);
  }
}

void MutateAction(int& action, int action_count, double mu, Random& random) {
  if (action_count < 2 || !random.Chance(mu)) {
    return;
  }
  const auto other = static_cast<int>(random.Below(static_cast<std::uint64_t>(action_count - 1)));
  action = other >= action ? other + 1 : other;
}

void Mutate(Condition& condition, int& action, const BitString& input, int action_count,
            const Parameters& parameters, Random& random) {
  if (parameters.mutation == MutationKind::kFree) {
    MutateFree(condition, parameters.mu, random);
  } else {
    MutateNiche(condition, input, parameters.mu, random);
  }
  MutateAction(action, action_count, parameters.mu, random);
}

}  // namespace naoxcs::xcs
