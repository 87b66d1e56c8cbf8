#include "client/vision/reward.hpp"

namespace naoxcs::vision {

namespace {
constexpr std::size_t kCentre = 4;
}

double Reward(const GridObservation& observation) {
  if (observation.bits[kCentre]) return kGoalReward;
  int others = 0;
  for (std::size_t i = 0; i < observation.bits.size(); ++i) {
    if (i != kCentre && observation.bits[i]) ++others;
  }
  return kPartialReward * others;
}

bool IsGoal(const GridObservation& observation) {
  return observation.bits[kCentre];
}

}  // namespace naoxcs::vision
