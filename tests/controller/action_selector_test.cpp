#include "client/controller/action_selector.hpp"

#include <gtest/gtest.h>

#include <array>

namespace naoxcs::controller {
namespace {

constexpr int kDraws = 4000;

TEST(ActionSelectorTest, GreedyPicksTheHighestPrediction) {
  ActionSelector selector(1);
  const PredictionValues values{10.0, 500.0, std::nullopt, 200.0};
  for (int i = 0; i < 50; ++i) {
    const ActionChoice choice = selector.Greedy(values);
    EXPECT_EQ(choice.action, 1);
    EXPECT_EQ(choice.reason, "greedy");
  }
}

TEST(ActionSelectorTest, GreedyBreaksTiesAtRandom) {
  ActionSelector selector(2);
  const PredictionValues values{10.0, 10.0, 10.0, 10.0};
  std::array<int, 4> counts{};
  for (int i = 0; i < kDraws; ++i) {
    const ActionChoice choice = selector.Greedy(values);
    EXPECT_EQ(choice.reason, kGreedyTie);  // a tie is a guess, and recorded as one
    ++counts[static_cast<std::size_t>(choice.action)];
  }
  EXPECT_TRUE(IsGuess(kGreedyTie));
  EXPECT_FALSE(IsGuess(kGreedy));
  // Each of 4 tied actions expects 1000 of 4000; 850 is more than 5 standard deviations below.
  for (int c : counts) EXPECT_GT(c, 850);
}

TEST(ActionSelectorTest, RandomOnlyPicksAdvocatedActionsUniformly) {
  ActionSelector selector(3);
  const PredictionValues values{std::nullopt, 1.0, 900.0, std::nullopt};
  std::array<int, 4> counts{};
  for (int i = 0; i < kDraws; ++i)
    ++counts[static_cast<std::size_t>(selector.Random(values).action)];
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[3], 0);
  // 2000 expected each; sd ~32.
  EXPECT_NEAR(counts[1], 2000, 200);
  EXPECT_NEAR(counts[2], 2000, 200);
}

TEST(ActionSelectorTest, SemiUniformIsGreedyAboutHalfTheTime) {
  ActionSelector selector(4);
  const PredictionValues values{1.0, 2.0, 3.0, 1000.0};
  int best = 0;
  for (int i = 0; i < kDraws; ++i) best += selector.SemiUniform(values, 0.5).action == 3 ? 1 : 0;
  // P(best) = 0.5 + 0.5 / 4 = 0.625: 2500 expected, sd ~31.
  EXPECT_NEAR(best, 2500, 200);
}

TEST(ActionSelectorTest, ConsistentContinuesWhenAllOfTheActionSetMatches) {
  ActionSelector selector(5);
  const PredictionValues values{1.0, 2.0, 3.0, 4.0};
  for (int i = 0; i < 100; ++i) {
    const ActionChoice choice = selector.ConsistentOnChange(2, 1.0, values);
    EXPECT_EQ(choice.action, 2);
    EXPECT_EQ(choice.reason, "continue");
  }
}

TEST(ActionSelectorTest, ConsistentDropsTheActionSetWhenNoneMatches) {
  ActionSelector selector(6);
  const PredictionValues values{1.0, 2.0, 3.0, 4.0};
  std::array<int, 4> counts{};
  for (int i = 0; i < kDraws; ++i) {
    const ActionChoice choice = selector.ConsistentOnChange(2, 0.0, values);
    EXPECT_EQ(choice.reason, "drop");
    ++counts[static_cast<std::size_t>(choice.action)];
  }
  // A fresh uniform draw over all four actions, the old one included.
  for (int c : counts) EXPECT_NEAR(c, 1000, 150);
}

TEST(ActionSelectorTest, ConsistentKeepsWithTheMatchingShareOtherwise) {
  ActionSelector selector(7);
  const PredictionValues values{1.0, 2.0, 3.0, 4.0};
  std::array<int, 4> counts{};
  for (int i = 0; i < kDraws; ++i) {
    const ActionChoice choice = selector.ConsistentOnChange(1, 0.25, values);
    EXPECT_TRUE(choice.reason == "keep" || choice.reason == "reselect");
    EXPECT_EQ(choice.reason == "keep", choice.action == 1);
    ++counts[static_cast<std::size_t>(choice.action)];
  }
  // Keep with p = 0.25 (1000 expected); each other action 0.75 / 3 = 0.25 as well.
  for (int c : counts) EXPECT_NEAR(c, 1000, 150);
}

TEST(ActionSelectorTest, SameSeedSameChoices) {
  ActionSelector a(42);
  ActionSelector b(42);
  const PredictionValues values{1.0, 1.0, 1.0, 1.0};
  for (int i = 0; i < 200; ++i) EXPECT_EQ(a.Random(values).action, b.Random(values).action);
}

}  // namespace
}  // namespace naoxcs::controller
