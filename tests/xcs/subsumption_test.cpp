#include "client/xcs/subsumption.hpp"

#include <gtest/gtest.h>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(SubsumptionTest, OnlyAccurateExperiencedMoreGeneralSameActionSubsumes) {
  Parameters p;  // theta_sub 20, epsilon_0 10
  const Classifier specific = MakeClassifier("10#", 1);
  EXPECT_TRUE(DoesSubsume(MakeClassifier("1##", 1, 500, 5, 0.5, 21), specific, p));
  EXPECT_FALSE(DoesSubsume(MakeClassifier("1##", 1, 500, 5, 0.5, 20), specific, p))
      << "not experienced enough";
  EXPECT_FALSE(DoesSubsume(MakeClassifier("1##", 1, 500, 10, 0.5, 21), specific, p))
      << "not accurate";
  EXPECT_FALSE(DoesSubsume(MakeClassifier("1##", 0, 500, 5, 0.5, 21), specific, p))
      << "other action";
  EXPECT_FALSE(DoesSubsume(MakeClassifier("0##", 1, 500, 5, 0.5, 21), specific, p))
      << "not more general";
  EXPECT_FALSE(DoesSubsume(MakeClassifier("10#", 1, 500, 5, 0.5, 21), specific, p))
      << "equally general";
}

TEST(SubsumptionTest, ActionSetSubsumptionAbsorbsMoreSpecificClassifiers) {
  Parameters p;
  Population pop(3);
  pop.Add(MakeClassifier("101", 1, 10, 50, 0.1, 30, 2));  // specific
  pop.Add(MakeClassifier("1##", 1, 10, 1, 0.5, 30, 1));   // the subsumer
  pop.Add(MakeClassifier("#01", 1, 10, 1, 0.5, 30, 1));   // not covered by 1##
  pop.Add(MakeClassifier("10#", 1, 10, 1, 0.5, 5, 3));    // covered
  IndexSet set = {0, 1, 2, 3};
  IndexSet other = {3, 2};
  IndexSet* tracked[] = {&set, &other};
  const auto subsumer = DoActionSetSubsumption(pop, set, p, tracked);
  ASSERT_TRUE(subsumer.has_value());
  EXPECT_EQ(pop[*subsumer].condition.ToString(), "1##");
  EXPECT_EQ(pop[*subsumer].numerosity, 6);
  EXPECT_EQ(pop.size(), 2U);
  EXPECT_EQ(pop.micro_size(), 7);
  EXPECT_EQ(set.size(), 2U);
  ASSERT_EQ(other.size(), 1U);
  EXPECT_EQ(pop[other[0]].condition.ToString(), "#01");
}

TEST(SubsumptionTest, NoSubsumerNoChange) {
  Parameters p;
  Population pop(2);
  pop.Add(MakeClassifier("1#", 0, 10, 50, 0.1, 30));
  pop.Add(MakeClassifier("10", 0, 10, 0, 0.1, 30));
  IndexSet set = {0, 1};
  IndexSet* tracked[] = {&set};
  EXPECT_FALSE(DoActionSetSubsumption(pop, set, p, tracked).has_value());
  EXPECT_EQ(pop.size(), 2U);
}

}  // namespace
}  // namespace naoxcs::xcs
