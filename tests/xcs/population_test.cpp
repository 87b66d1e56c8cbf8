#include "client/xcs/population.hpp"

#include <gtest/gtest.h>

#include "client/xcs/random.hpp"
#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(PopulationTest, InsertMergesIdenticalRules) {
  Population p(3);
  p.Insert(MakeClassifier("1#0", 0));
  p.Insert(MakeClassifier("1#0", 1));
  p.Insert(MakeClassifier("1#0", 0, 10, 0, 0.01, 0, 2));
  EXPECT_EQ(p.size(), 2U);
  EXPECT_EQ(p.micro_size(), 4);
  EXPECT_EQ(p[0].numerosity, 3);
}

TEST(PopulationTest, RemoveRenamesTheMovedClassifierInTrackedSets) {
  Population p(2);
  for (const char* c : {"00", "01", "10", "11"}) {
    p.Add(MakeClassifier(c, 0));
  }
  IndexSet a = {0, 1, 3};
  IndexSet b = {3, 2};
  IndexSet* sets[] = {&a, &b};
  p.Remove(1, sets);
  EXPECT_EQ(p.size(), 3U);
  EXPECT_EQ(p[1].condition.ToString(), "11");
  EXPECT_EQ(a, (IndexSet{0, 1}));
  EXPECT_EQ(b, (IndexSet{1, 2}));
  EXPECT_EQ(p.micro_size(), 3);
}

TEST(PopulationTest, RejectsWrongLengthAndZeroNumerosity) {
  Population p(3);
  EXPECT_THROW(p.Add(MakeClassifier("10", 0)), std::invalid_argument);
  EXPECT_THROW(p.Add(MakeClassifier("101", 0, 10, 0, 0.01, 0, 0)), std::invalid_argument);
}

// The packed match loop must agree with the condition's own test for every word count.
TEST(PopulationTest, MatchAgreesWithConditionMatches) {
  for (std::size_t length : {5U, 64U, 70U, 135U}) {
    Random random(length);
    Population p(length);
    for (int i = 0; i < 300; ++i) {
      std::string text(length, '#');
      for (char& c : text) {
        const auto r = random.Below(10);
        c = r == 0 ? '0' : (r == 1 ? '1' : '#');
      }
      p.Add(MakeClassifier(text, 0));
    }
    for (int trial = 0; trial < 50; ++trial) {
      BitString input(length);
      for (std::size_t i = 0; i < length; ++i) {
        input.Set(i, random.Chance(0.5));
      }
      IndexSet matched;
      p.Match(input, matched);
      IndexSet expected;
      for (std::uint32_t i = 0; i < p.size(); ++i) {
        if (p[i].condition.Matches(input)) {
          expected.push_back(i);
        }
        EXPECT_EQ(p.Matches(i, input), p[i].condition.Matches(input));
      }
      EXPECT_EQ(matched, expected) << "length " << length;
    }
  }
}

TEST(PopulationTest, MeanErrorIsNumerosityWeighted) {
  Population p(1);
  p.Add(MakeClassifier("1", 0, 10, 10, 0.01, 0, 3));
  p.Add(MakeClassifier("0", 0, 10, 50, 0.01, 0, 1));
  EXPECT_DOUBLE_EQ(p.MeanError(), 20.0);
}

}  // namespace
}  // namespace naoxcs::xcs
