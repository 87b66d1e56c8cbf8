#include "client/xcs/action_selection.hpp"

namespace naoxcs::xcs {

namespace {

int PickRandom(const PredictionArray& pa, Random& random) {
  const int advocated = pa.advocated_count();
  if (advocated == 0) {
    return static_cast<int>(random.Below(static_cast<std::uint64_t>(pa.action_count())));
  }
  auto k = static_cast<int>(random.Below(static_cast<std::uint64_t>(advocated)));
  for (int a = 0; a < pa.action_count(); ++a) {
    if (pa.advocated(a) && k-- == 0) {
      return a;
    }
  }
  return 0;
}

int PickGreedy(const PredictionArray& pa, Random& random) {
  const int best = pa.BestAction();
  return best >= 0 ? best : PickRandom(pa, random);
}

}  // namespace

ActionSelector RandomActionSelector() {
  return PickRandom;
}

ActionSelector GreedyActionSelector() {
  return PickGreedy;
}

ActionSelector SemiUniformActionSelector(double p_explore) {
  return [p_explore](const PredictionArray& pa, Random& random) {
    return random.Chance(p_explore) ? PickRandom(pa, random) : PickGreedy(pa, random);
  };
}

}  // namespace naoxcs::xcs
