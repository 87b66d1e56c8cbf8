#include "client/xcs/update.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(UpdateTest, MamAveragesTheFirstUpdates) {
  Parameters p;  // beta 0.2: plain averages for the first 5 updates
  p.update_order = UpdateOrder::kPredictionFirst;
  Population pop(1);
  pop.Add(MakeClassifier("#", 0, 10, 0, 0.01));
  UpdateSet(pop, IndexSet{0}, 1000, p);
  EXPECT_DOUBLE_EQ(pop[0].prediction, 1000);
  EXPECT_DOUBLE_EQ(pop[0].error, 0);
  EXPECT_EQ(pop[0].experience, 1);
  UpdateSet(pop, IndexSet{0}, 0, p);
  EXPECT_DOUBLE_EQ(pop[0].prediction, 500);
  // Error after the prediction update: |0 - 500| averaged with the first target 0.
  EXPECT_DOUBLE_EQ(pop[0].error, 250);
}

// Error-first (xcspp, XCSF): the error is measured against the prediction before it moves, so a
// rule's first update gives error |P - p_I| = 990, not 0, and an over-general rule does not look
// accurate after one payoff.
TEST(UpdateTest, ErrorFirstMeasuresTheErrorBeforeThePredictionMoves) {
  Parameters p;
  p.update_order = UpdateOrder::kErrorFirst;
  Population pop(1);
  pop.Add(MakeClassifier("#", 0, 10, 0, 0.01));
  UpdateSet(pop, IndexSet{0}, 1000, p);
  EXPECT_DOUBLE_EQ(pop[0].prediction, 1000);
  EXPECT_DOUBLE_EQ(pop[0].error, 990);
  UpdateSet(pop, IndexSet{0}, 0, p);
  EXPECT_DOUBLE_EQ(pop[0].prediction, 500);
  // |0 - 1000| averaged with the first target 990.
  EXPECT_DOUBLE_EQ(pop[0].error, 995);
}

TEST(UpdateTest, ErrorFirstAfterMamUsesTheOldPrediction) {
  Parameters p;
  p.update_order = UpdateOrder::kErrorFirst;
  p.beta_p = 0.5;
  p.beta_eps = 0.1;
  Population pop(1);
  pop.Add(MakeClassifier("#", 0, 100, 20, 0.5, 50));
  UpdateSet(pop, IndexSet{0}, 200, p);
  EXPECT_DOUBLE_EQ(pop[0].prediction, 150);
  EXPECT_DOUBLE_EQ(pop[0].error, 20 + 0.1 * (100 - 20));  // |200 - 100|, the old prediction
}

TEST(UpdateTest, AfterMamTheSeparateRatesApply) {
  Parameters p;
  p.update_order = UpdateOrder::kPredictionFirst;
  p.beta_p = 0.5;
  p.beta_eps = 0.1;
  Population pop(1);
  pop.Add(MakeClassifier("#", 0, 100, 20, 0.5, 50));
  UpdateSet(pop, IndexSet{0}, 200, p);
  EXPECT_DOUBLE_EQ(pop[0].prediction, 150);  // 100 + 0.5 * (200 - 100)
  EXPECT_DOUBLE_EQ(pop[0].error, 20 + 0.1 * (50 - 20));
}

TEST(UpdateTest, AccuracyFollowsEquationSix) {
  Parameters p;
  EXPECT_DOUBLE_EQ(Accuracy(MakeClassifier("#", 0, 0, 9.99), p), 1.0);
  EXPECT_NEAR(Accuracy(MakeClassifier("#", 0, 0, 20), p), 0.1 * std::pow(2.0, -5), 1e-15);
}

TEST(UpdateTest, FitnessMovesTowardsRelativeAccuracy) {
  Parameters p;
  p.beta_f = 0.5;
  Population pop(1);
  pop.Add(MakeClassifier("1", 0, 0, 0, 0.0, 0, 3));   // kappa 1, n 3
  pop.Add(MakeClassifier("#", 0, 0, 20, 0.0, 0, 1));  // kappa 0.1 * 2^-5
  UpdateFitness(pop, IndexSet{0, 1}, p);
  const double k2 = 0.1 * std::pow(2.0, -5);
  const double sum = 3 + k2;
  EXPECT_DOUBLE_EQ(pop[0].fitness, 0.5 * 3 / sum);
  EXPECT_DOUBLE_EQ(pop[1].fitness, 0.5 * k2 / sum);
  // Relative accuracies sum to 1, so repeated updates drive the fitness sum there.
  for (int i = 0; i < 60; ++i) {
    UpdateFitness(pop, IndexSet{0, 1}, p);
  }
  EXPECT_NEAR(pop[0].fitness + pop[1].fitness, 1.0, 1e-12);
}

TEST(UpdateTest, ActionSetSizeEstimateTracksTheSet) {
  Parameters p;
  Population pop(1);
  pop.Add(MakeClassifier("1", 0, 0, 0, 0.1, 0, 3));
  pop.Add(MakeClassifier("#", 0, 0, 0, 0.1, 0, 2));
  UpdateSet(pop, IndexSet{0, 1}, 0, p);
  EXPECT_DOUBLE_EQ(pop[0].action_set_size, 5);
  EXPECT_DOUBLE_EQ(pop[1].action_set_size, 5);
}

}  // namespace
}  // namespace naoxcs::xcs
