#include "client/xcs/action_set.hpp"

#include <gtest/gtest.h>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

class ActionSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    population_.Add(MakeClassifier("1##", 1));
    population_.Add(MakeClassifier("10#", 1, 10, 0, 0.01, 0, 3));
    population_.Add(MakeClassifier("1#1", 0));
    match_set_.Form(population_, BitString::FromString("101"));
    action_set_.Form(population_, match_set_, 1);
  }
  Population population_{3};
  MatchSet match_set_;
  ActionSet action_set_;
};

TEST_F(ActionSetTest, HoldsTheMatchingClassifiersOfTheAction) {
  EXPECT_EQ(match_set_.size(), 3U);
  EXPECT_EQ(action_set_.indices(), (IndexSet{0, 1}));
  EXPECT_EQ(action_set_.action(), 1);
  EXPECT_EQ(action_set_.MicroSize(population_), 4);
}

TEST_F(ActionSetTest, ReportsAllNoneOrSomeForANewInput) {
  EXPECT_EQ(action_set_.MatchAgainst(population_, BitString::FromString("100")), SetMatch::kAll);
  EXPECT_EQ(action_set_.MatchAgainst(population_, BitString::FromString("000")), SetMatch::kNone);
  EXPECT_EQ(action_set_.MatchAgainst(population_, BitString::FromString("110")), SetMatch::kSome);
}

TEST_F(ActionSetTest, RestrictKeepsOnlyMatchingClassifiers) {
  EXPECT_EQ(action_set_.Restrict(population_, BitString::FromString("110")), 1U);
  EXPECT_EQ(action_set_.indices(), (IndexSet{0}));
}

}  // namespace
}  // namespace naoxcs::xcs
