#include "client/xcs/mutation.hpp"

#include <gtest/gtest.h>

namespace naoxcs::xcs {
namespace {

TEST(MutationTest, NicheMutationKeepsMatchingTheInput) {
  Random random(1);
  const BitString input = BitString::FromString("10110100111010");
  for (int trial = 0; trial < 200; ++trial) {
    Condition c = Condition::FromString("1#1##1#0###0#0");
    ASSERT_TRUE(c.Matches(input));
    MutateNiche(c, input, 0.3, random);
    EXPECT_TRUE(c.Matches(input)) << c.ToString();
  }
}

TEST(MutationTest, NicheMutationWithCertaintyFlipsEveryPosition) {
  Random random(1);
  Condition c = Condition::FromString("1#0#");
  MutateNiche(c, BitString::FromString("1100"), 1.0, random);
  EXPECT_EQ(c.ToString(), "#1#0");
}

TEST(MutationTest, FreeMutationChangesEveryPositionToAnotherSymbol) {
  Random random(2);
  const Condition before = Condition::FromString("01#01#01#");
  Condition c = before;
  MutateFree(c, 1.0, random);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NE(c[i], before[i]) << i;
  }
}

TEST(MutationTest, ZeroRateChangesNothing) {
  Random random(3);
  Condition c = Condition::FromString("01#01#");
  int action = 2;
  Parameters p;
  p.mu = 0;
  Mutate(c, action, BitString::FromString("010010"), 4, p, random);
  EXPECT_EQ(c.ToString(), "01#01#");
  EXPECT_EQ(action, 2);
}

TEST(MutationTest, ActionMutationPicksAnotherAction) {
  Random random(4);
  int seen[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    int action = 1;
    MutateAction(action, 4, 1.0, random);
    ASSERT_GE(action, 0);
    ASSERT_LT(action, 4);
    ++seen[action];
  }
  EXPECT_EQ(seen[1], 0);
  EXPECT_GT(seen[0], 50);
  EXPECT_GT(seen[2], 50);
  EXPECT_GT(seen[3], 50);
}

}  // namespace
}  // namespace naoxcs::xcs
