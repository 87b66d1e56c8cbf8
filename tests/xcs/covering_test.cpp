#include "client/xcs/covering.hpp"

#include <gtest/gtest.h>

#include "client/xcs/xcs.hpp"

namespace naoxcs::xcs {
namespace {

TEST(CoveringTest, CoveringClassifierMatchesAndTakesInitialValues) {
  Parameters p;
  p.p_hash = 0.5;
  p.prediction_initial = 12;
  p.error_initial = 3;
  p.fitness_initial = 0.02;
  Random random(7);
  const BitString input = BitString::FromString("1011001110");
  const Classifier cl = MakeCoveringClassifier(input, 3, p, 42, random);
  EXPECT_TRUE(cl.condition.Matches(input));
  EXPECT_EQ(cl.action, 3);
  EXPECT_EQ(cl.prediction, 12);
  EXPECT_EQ(cl.error, 3);
  EXPECT_EQ(cl.fitness, 0.02);
  EXPECT_EQ(cl.time_stamp, 42);
  EXPECT_EQ(cl.numerosity, 1);
  EXPECT_EQ(cl.experience, 0);
}

TEST(CoveringTest, HashProbabilityControlsGenerality) {
  Parameters p;
  Random random(1);
  const BitString input(1000);
  p.p_hash = 0;
  EXPECT_EQ(MakeCoveringClassifier(input, 0, p, 0, random).condition.DontCareCount(), 0U);
  p.p_hash = 1;
  EXPECT_EQ(MakeCoveringClassifier(input, 0, p, 0, random).condition.DontCareCount(), 1000U);
  p.p_hash = 0.33;
  const auto hashes = MakeCoveringClassifier(input, 0, p, 0, random).condition.DontCareCount();
  EXPECT_GT(hashes, 280U);
  EXPECT_LT(hashes, 380U);
}

TEST(CoveringTest, MatchSetGetsEveryMissingAction) {
  Xcs xcs(Parameters{}, 6, 4, 3);
  const BitString input = BitString::FromString("010011");
  xcs.FormMatchSet(input);
  EXPECT_EQ(xcs.prediction_array().advocated_count(), 4);
  EXPECT_EQ(xcs.covering_count(), 4);
  // A second input matched by some but not all actions gets only the missing ones.
  xcs.FormMatchSet(input);
  EXPECT_EQ(xcs.covering_count(), 4);
}

TEST(CoveringTest, ThetaMnaLimitsCovering) {
  Parameters p;
  p.theta_mna = 1;
  Xcs xcs(p, 6, 4, 3);
  xcs.FormMatchSet(BitString::FromString("010011"));
  EXPECT_EQ(xcs.prediction_array().advocated_count(), 1);
}

}  // namespace
}  // namespace naoxcs::xcs
