#include "client/xcs/selection.hpp"

#include <gtest/gtest.h>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(SelectionTest, RouletteIsProportionalToFitness) {
  Population p(1);
  p.Add(MakeClassifier("#", 0, 10, 0, 0.1));
  p.Add(MakeClassifier("1", 0, 10, 0, 0.3));
  p.Add(MakeClassifier("0", 0, 10, 0, 0.6));
  const IndexSet set = {0, 1, 2};
  Random random(5);
  int counts[3] = {0, 0, 0};
  const int draws = 30000;
  for (int i = 0; i < draws; ++i) {
    ++counts[SelectRouletteWheel(p, set, random)];
  }
  // 30000 draws: the standard deviation of each share is below 0.003.
  EXPECT_NEAR(counts[0] / double(draws), 0.1, 0.015);
  EXPECT_NEAR(counts[1] / double(draws), 0.3, 0.015);
  EXPECT_NEAR(counts[2] / double(draws), 0.6, 0.015);
}

TEST(SelectionTest, TournamentWithFullSizePicksBestMicroFitness) {
  Population p(1);
  p.Add(MakeClassifier("#", 0, 10, 0, 0.9, 0, 10));  // micro fitness 0.09
  p.Add(MakeClassifier("1", 0, 10, 0, 0.2, 0, 1));   // micro fitness 0.2
  Random random(5);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(SelectTournament(p, IndexSet{0, 1}, 1.0, random), 1U);
  }
}

TEST(SelectionTest, TournamentFavoursFitterClassifiers) {
  Population p(1);
  p.Add(MakeClassifier("#", 0, 10, 0, 0.1));
  p.Add(MakeClassifier("1", 0, 10, 0, 0.5));
  Random random(9);
  int best = 0;
  for (int i = 0; i < 2000; ++i) {
    best += SelectTournament(p, IndexSet{0, 1}, 0.4, random) == 1 ? 1 : 0;
  }
  // Classifier 1 wins whenever it participates: probability 0.4 / (1 - 0.6 * 0.6) = 0.625.
  EXPECT_NEAR(best / 2000.0, 0.625, 0.04);
}

}  // namespace
}  // namespace naoxcs::xcs
