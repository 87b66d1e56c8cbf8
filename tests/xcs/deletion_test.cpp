#include "client/xcs/deletion.hpp"

#include <gtest/gtest.h>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(DeletionTest, VoteIsActionSetSizeTimesNumerosity) {
  Parameters p;
  EXPECT_DOUBLE_EQ(DeletionVote(MakeClassifier("#", 0, 10, 0, 0.5, 5, 3, 7), 0.1, p), 21.0);
}

TEST(DeletionTest, FitnessTermRaisesVoteOfExperiencedUnfitClassifiers) {
  Parameters p;  // theta_del 20, delta 0.1
  // Micro fitness 0.001 < 0.1 * mean 0.5: vote 2 * 1 * 0.5 / 0.001.
  EXPECT_DOUBLE_EQ(DeletionVote(MakeClassifier("#", 0, 10, 0, 0.001, 21, 1, 2), 0.5, p), 1000.0);
  // The same classifier before theta_del experiences keeps the plain vote.
  EXPECT_DOUBLE_EQ(DeletionVote(MakeClassifier("#", 0, 10, 0, 0.001, 20, 1, 2), 0.5, p), 2.0);
  // A fit one keeps it too.
  EXPECT_DOUBLE_EQ(DeletionVote(MakeClassifier("#", 0, 10, 0, 0.2, 21, 1, 2), 0.5, p), 2.0);
}

TEST(DeletionTest, KeepsPopulationAtLimit) {
  Parameters p;
  p.population_size = 10;
  Population pop(4);
  Random random(1);
  for (int i = 0; i < 16; ++i) {
    std::string c = "####";
    for (int b = 0; b < 4; ++b) {
      c[static_cast<std::size_t>(b)] = ((i >> b) & 1) ? '1' : '0';
    }
    pop.Add(MakeClassifier(c, 0, 10, 0, 0.1, 0, 1 + i % 2));
  }
  EXPECT_EQ(pop.micro_size(), 24);
  IndexSet set = {0, 5, 15};
  IndexSet* tracked[] = {&set};
  EXPECT_EQ(DeleteToLimit(pop, p, random, tracked), 14);
  EXPECT_EQ(pop.micro_size(), 10);
  for (std::uint32_t index : set) {
    EXPECT_LT(index, pop.size());
  }
  EXPECT_FALSE(DeleteOne(pop, p, random, tracked));
}

TEST(DeletionTest, PrefersLargeActionSetsAndUnfitClassifiers) {
  Parameters p;
  p.population_size = 2;
  int deleted_big = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    Population pop(1);
    pop.Add(MakeClassifier("0", 0, 10, 0, 0.5, 0, 1, 1));
    pop.Add(MakeClassifier("1", 0, 10, 0, 0.5, 0, 1, 9));
    pop.Add(MakeClassifier("#", 0, 10, 0, 0.5, 0, 1, 1));
    Random random(seed);
    ASSERT_TRUE(DeleteOne(pop, p, random, {}));
    deleted_big += pop.FindIdentical(Condition::FromString("1"), 0) ? 0 : 1;
  }
  // Votes 1 : 9 : 1, so the big one goes with probability 9/11.
  EXPECT_NEAR(deleted_big / 400.0, 9.0 / 11.0, 0.06);
}

}  // namespace
}  // namespace naoxcs::xcs
