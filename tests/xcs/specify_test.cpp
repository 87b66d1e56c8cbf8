#include "client/xcs/specify.hpp"

#include <gtest/gtest.h>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(SpecifyTest, TriggersOnHighErrorAndEnoughExperience) {
  Parameters p;
  p.specify_experience = 20;
  Population pop(4);
  pop.Add(MakeClassifier("1###", 0, 500, 300, 0.1, 30));
  pop.Add(MakeClassifier("0000", 0, 500, 0, 0.1, 30, 3));
  // Population mean error 75, [A] = {0} has 300 >= 150.
  EXPECT_TRUE(ShouldSpecify(pop, IndexSet{0}, p));
  EXPECT_FALSE(ShouldSpecify(pop, IndexSet{1}, p));
  pop.mutable_classifier(0).experience = 10;
  EXPECT_FALSE(ShouldSpecify(pop, IndexSet{0}, p)) << "not experienced enough";
}

TEST(SpecifyTest, OffspringIsMoreSpecificAndMatchesTheInput) {
  Parameters p;
  p.specify_probability = 1;
  Population pop(4);
  pop.Add(MakeClassifier("1###", 2, 500, 300, 0.5, 30));
  IndexSet set = {0};
  IndexSet* tracked[] = {&set};
  Random random(1);
  ApplySpecify(pop, set, BitString::FromString("1010"), 99, p, random, tracked);
  ASSERT_EQ(pop.size(), 2U);
  const Classifier& child = pop[1];
  EXPECT_EQ(child.condition.ToString(), "1010");
  EXPECT_EQ(child.action, 2);
  EXPECT_EQ(child.numerosity, 1);
  EXPECT_EQ(child.experience, 0);
  EXPECT_EQ(child.time_stamp, 99);
  EXPECT_DOUBLE_EQ(child.prediction, 500);
  EXPECT_DOUBLE_EQ(child.fitness, 0.05);
}

}  // namespace
}  // namespace naoxcs::xcs
