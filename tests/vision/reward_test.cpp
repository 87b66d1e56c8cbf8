#include "client/vision/reward.hpp"

#include <gtest/gtest.h>

namespace naoxcs::vision {
namespace {

double RewardOf(const char* bits) {
  return Reward(GridObservation::FromString(bits));
}

// The paper's section IV-A3: 1000 for the centre bit, else 100 per other 1-bit.
TEST(RewardTest, FollowsThePapersTable) {
  EXPECT_EQ(RewardOf("000000000"), 0.0);
  EXPECT_EQ(RewardOf("100000000"), 100.0);  // Fig. 2(d)
  EXPECT_EQ(RewardOf("000000001"), 100.0);
  EXPECT_EQ(RewardOf("110000000"), 200.0);
  EXPECT_EQ(RewardOf("101000101"), 400.0);
  EXPECT_EQ(RewardOf("111101111"), 800.0);
  EXPECT_EQ(RewardOf("000010000"), 1000.0);
  EXPECT_EQ(RewardOf("110110000"), 1000.0);  // Fig. 2(c): the goal, not 1000 + 300
  EXPECT_EQ(RewardOf("111111111"), 1000.0);
}

TEST(RewardTest, GoalIsTheCentreBit) {
  EXPECT_TRUE(IsGoal(GridObservation::FromString("000010000")));
  EXPECT_TRUE(IsGoal(GridObservation::FromString("110110000")));
  EXPECT_FALSE(IsGoal(GridObservation::FromString("111101111")));
  EXPECT_FALSE(IsGoal(GridObservation::FromString("000000000")));
}

}  // namespace
}  // namespace naoxcs::vision
