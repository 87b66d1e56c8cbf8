#include "client/xcs/prediction_array.hpp"

#include <gtest/gtest.h>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(PredictionArrayTest, IsFitnessWeightedAndShowsUnadvocatedActions) {
  Population p(2);
  p.Add(MakeClassifier("1#", 0, 100, 0, 0.5));
  p.Add(MakeClassifier("#1", 0, 400, 0, 0.25));
  p.Add(MakeClassifier("11", 2, 50, 0, 0.1));
  PredictionArray pa(4);
  pa.Form(p, IndexSet{0, 1, 2});
  EXPECT_DOUBLE_EQ(pa.value(0), (100 * 0.5 + 400 * 0.25) / 0.75);
  EXPECT_TRUE(pa.advocated(0));
  EXPECT_FALSE(pa.advocated(1));
  EXPECT_EQ(pa.value(1), 0.0);
  EXPECT_TRUE(pa.advocated(2));
  EXPECT_FALSE(pa.advocated(3));
  EXPECT_EQ(pa.advocated_count(), 2);
  EXPECT_EQ(pa.BestAction(), 0);
  EXPECT_DOUBLE_EQ(pa.Max(), 200.0);
}

TEST(PredictionArrayTest, EmptySetAdvocatesNothing) {
  PredictionArray pa(3);
  pa.Form(Population(2), IndexSet{});
  EXPECT_TRUE(pa.empty());
  EXPECT_EQ(pa.BestAction(), -1);
  EXPECT_EQ(pa.Max(), 0.0);
}

TEST(PredictionArrayTest, ZeroFitnessFallsBackToMeanPrediction) {
  Population p(1);
  p.Add(MakeClassifier("#", 1, 30, 0, 0.0, 0, 1));
  p.Add(MakeClassifier("1", 1, 60, 0, 0.0, 0, 2));
  PredictionArray pa(2);
  pa.Form(p, IndexSet{0, 1});
  EXPECT_DOUBLE_EQ(pa.value(1), 50.0);
}

}  // namespace
}  // namespace naoxcs::xcs
