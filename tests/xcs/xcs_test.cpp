#include "client/xcs/xcs.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "client/xcs/maze.hpp"
#include "client/xcs/multiplexer.hpp"
#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

std::string Text(const Xcs& xcs) {
  std::ostringstream out;
  xcs.Save(out);
  return out.str();
}

// Drives `xcs` through `problems` explore problems of the 11-multiplexer.
void Train(Xcs& xcs, int problems, std::uint64_t input_seed) {
  const Multiplexer mux(11);
  Random inputs(input_seed);
  for (int i = 0; i < problems; ++i) {
    const BitString input = mux.RandomInput(inputs);
    xcs.FormMatchSet(input);
    const int action = xcs.SelectAction(RandomActionSelector());
    xcs.FormActionSet(action);
    xcs.Reward(mux.Reward(input, action), true);
  }
}

TEST(XcsTest, SameSeedGivesTheSamePopulationBitForBit) {
  Xcs a(Parameters{}, 11, 2, 42);
  Xcs b(Parameters{}, 11, 2, 42);
  Train(a, 3000, 7);
  Train(b, 3000, 7);
  EXPECT_GT(a.ga_count(), 0);
  EXPECT_EQ(Text(a), Text(b));
  ASSERT_EQ(a.macro_size(), b.macro_size());
  for (std::size_t i = 0; i < a.macro_size(); ++i) {
    EXPECT_EQ(a.population()[i], b.population()[i]) << i;
  }
  Xcs c(Parameters{}, 11, 2, 43);
  Train(c, 3000, 7);
  EXPECT_NE(Text(a), Text(c));
}

TEST(XcsTest, FrozenModeChangesNothing) {
  Xcs xcs(Parameters{}, 11, 2, 1);
  Train(xcs, 500, 3);
  const std::string before = Text(xcs);
  xcs.set_mode(LearningMode::kFrozen);
  const Multiplexer mux(11);
  Random inputs(99);
  for (int i = 0; i < 200; ++i) {
    const BitString input = mux.RandomInput(inputs);
    xcs.FormMatchSet(input);
    const int action = xcs.SelectAction(GreedyActionSelector());
    xcs.FormActionSet(action);
    xcs.Reward(mux.Reward(input, action), i % 3 == 0);
  }
  EXPECT_EQ(Text(xcs), before);
}

TEST(XcsTest, FrozenModeDoesNotCover) {
  Xcs xcs(Parameters{}, 4, 3, 1);
  xcs.set_mode(LearningMode::kFrozen);
  xcs.FormMatchSet(BitString::FromString("0101"));
  EXPECT_TRUE(xcs.prediction_array().empty());
  EXPECT_EQ(xcs.macro_size(), 0U);
  const int action = xcs.SelectAction(GreedyActionSelector());
  EXPECT_GE(action, 0);
  EXPECT_LT(action, 3);
  EXPECT_TRUE(xcs.FormActionSet(action).empty());
}

TEST(XcsTest, MultiStepUpdatesPreviousSetWithDiscountedMaximum) {
  Parameters p;
  p.gamma = 0.5;
  p.theta_ga = 1e9;  // no GA: only the reinforcement is under test
  p.do_action_set_subsumption = false;
  Xcs xcs(p, 2, 2, 1);
  Population pop(2);
  pop.Add(MakeClassifier("0#", 0, 100, 0, 1, 100));  // state 00, action 0
  pop.Add(MakeClassifier("0#", 1, 0, 0, 1, 100));
  pop.Add(MakeClassifier("1#", 0, 800, 0, 1, 100));  // state 10: best action 0 predicts 800
  pop.Add(MakeClassifier("1#", 1, 200, 0, 1, 100));
  xcs.RestorePopulation(pop, 0);

  xcs.FormMatchSet(BitString::FromString("00"));
  xcs.FormActionSet(0);
  xcs.Reward(50, false);  // r_-1 = 50, no update yet
  EXPECT_DOUBLE_EQ(xcs.population()[0].prediction, 100);
  EXPECT_EQ(xcs.previous_action_set().indices(), (IndexSet{0}));

  xcs.FormMatchSet(BitString::FromString("10"));
  EXPECT_DOUBLE_EQ(xcs.prediction_array().Max(), 800);
  xcs.FormActionSet(1);
  xcs.Reward(1000, true);
  // [A]-1: P = 50 + 0.5 * 800 = 450, beta_p 0.2: 100 + 0.2 * 350 = 170.
  EXPECT_DOUBLE_EQ(xcs.population()[0].prediction, 170);
  // [A] at the end of the problem: 200 + 0.2 * (1000 - 200) = 360.
  EXPECT_DOUBLE_EQ(xcs.population()[3].prediction, 360);
  EXPECT_TRUE(xcs.previous_action_set().empty());
  EXPECT_EQ(xcs.time_step(), 2);
}

TEST(XcsTest, EndProblemForgetsThePreviousSetWithoutLearning) {
  Parameters p;
  p.theta_ga = 1e9;
  Xcs xcs(p, 2, 2, 1);
  Population pop(2);
  pop.Add(MakeClassifier("##", 0, 100, 0, 1, 100));
  pop.Add(MakeClassifier("##", 1, 100, 0, 1, 100));
  xcs.RestorePopulation(pop, 0);
  xcs.FormMatchSet(BitString::FromString("00"));
  xcs.FormActionSet(0);
  xcs.Reward(500, false);
  xcs.EndProblem();
  EXPECT_TRUE(xcs.previous_action_set().empty());
  xcs.FormMatchSet(BitString::FromString("01"));
  xcs.FormActionSet(1);
  xcs.Reward(0, false);
  EXPECT_DOUBLE_EQ(xcs.population()[0].prediction, 100) << "no update from the aborted step";
}

TEST(XcsTest, ConsistentActionQueriesAndRestriction) {
  Parameters p;
  p.theta_ga = 1e9;
  Xcs xcs(p, 3, 2, 1);
  Population pop(3);
  pop.Add(MakeClassifier("1##", 0));
  pop.Add(MakeClassifier("10#", 0));
  pop.Add(MakeClassifier("###", 1));
  xcs.RestorePopulation(pop, 0);
  xcs.FormMatchSet(BitString::FromString("101"));
  xcs.FormActionSet(0);
  EXPECT_EQ(xcs.ActionSetMatch(BitString::FromString("100")), SetMatch::kAll);
  EXPECT_EQ(xcs.ActionSetMatch(BitString::FromString("001")), SetMatch::kNone);
  EXPECT_EQ(xcs.ActionSetMatch(BitString::FromString("111")), SetMatch::kSome);
  EXPECT_EQ(xcs.RestrictActionSet(BitString::FromString("111")), 1U);
  xcs.Reward(0, false);
  EXPECT_EQ(xcs.PreviousActionSetMatch(BitString::FromString("111")), SetMatch::kAll);
  EXPECT_EQ(xcs.RestrictPreviousActionSet(BitString::FromString("011")), 0U);
}

TEST(XcsTest, ParametersChangeBetweenSteps) {
  Parameters p;
  p.theta_ga = 1e9;
  Xcs xcs(p, 1, 1, 1);
  Population pop(1);
  pop.Add(MakeClassifier("#", 0, 0, 0, 1, 100));
  xcs.RestorePopulation(pop, 0);
  auto step = [&] {
    xcs.FormMatchSet(BitString::FromString("1"));
    xcs.FormActionSet(0);
    xcs.Reward(100, true);
  };
  step();
  EXPECT_DOUBLE_EQ(xcs.population()[0].prediction, 20);
  Parameters faster = xcs.parameters();
  faster.beta_p = 0.8;
  xcs.set_parameters(faster);
  step();
  EXPECT_DOUBLE_EQ(xcs.population()[0].prediction, 20 + 0.8 * 80);
  Parameters bad = faster;
  bad.beta_p = 2;
  EXPECT_THROW(xcs.set_parameters(bad), std::invalid_argument);
  EXPECT_DOUBLE_EQ(xcs.parameters().beta_p, 0.8);
}

TEST(XcsTest, SmallerLimitDeletesAtOnce) {
  Xcs xcs(Parameters{}, 11, 2, 5);
  Train(xcs, 300, 1);
  Parameters p = xcs.parameters();
  p.population_size = 50;
  xcs.set_parameters(p);
  EXPECT_LE(xcs.micro_size(), 50);
}

TEST(XcsTest, PopulationNeverExceedsLimitWhileLearning) {
  Parameters p;
  p.population_size = 60;
  Xcs xcs(p, 11, 2, 5);
  const Multiplexer mux(11);
  Random inputs(2);
  for (int i = 0; i < 2000; ++i) {
    const BitString input = mux.RandomInput(inputs);
    xcs.FormMatchSet(input);
    ASSERT_LE(xcs.micro_size(), 60);
    const int action = xcs.SelectAction(SemiUniformActionSelector(0.5));
    xcs.FormActionSet(action);
    xcs.Reward(mux.Reward(input, action), true);
    ASSERT_LE(xcs.micro_size(), 60);
    std::int64_t sum = 0;
    for (const Classifier& cl : xcs.population().classifiers()) {
      sum += cl.numerosity;
    }
    ASSERT_EQ(sum, xcs.micro_size());
  }
}

TEST(XcsTest, MisuseIsReported) {
  EXPECT_THROW(Xcs(Parameters{}, 0, 2, 1), std::invalid_argument);
  EXPECT_THROW(Xcs(Parameters{}, 3, 0, 1), std::invalid_argument);
  Parameters p;
  p.theta_mna = 5;
  EXPECT_THROW(Xcs(p, 3, 2, 1), std::invalid_argument);
  Xcs xcs(Parameters{}, 3, 2, 1);
  EXPECT_THROW(xcs.FormMatchSet(BitString::FromString("01")), std::invalid_argument);
  EXPECT_THROW(xcs.SelectAction(GreedyActionSelector()), std::logic_error);
  xcs.FormMatchSet(BitString::FromString("011"));
  EXPECT_THROW(xcs.FormActionSet(2), std::invalid_argument);
  EXPECT_THROW(xcs.SelectAction([](const PredictionArray&, Random&) { return 7; }),
               std::logic_error);
  EXPECT_THROW(xcs.Reward(0, true), std::logic_error);
}

TEST(XcsTest, MazeStepsLearnAndKeepSetsConsistent) {
  // A sanity run of the multi-step path with deletion pressure: sets never hold stale indices.
  Parameters p;
  p.population_size = 200;
  p.do_action_set_subsumption = true;
  const Maze maze = Maze::FromText("OOOOO\nO***O\nO*O*O\nO**FO\nOOOOO\n");
  Xcs xcs(p, maze.input_length(), Maze::kActionCount, 3);
  Random starts(4);
  for (int problem = 0; problem < 300; ++problem) {
    Maze::Position pos = maze.RandomStart(starts);
    for (int step = 0; step < 30; ++step) {
      xcs.FormMatchSet(maze.Sense(pos));
      xcs.FormActionSet(xcs.SelectAction(RandomActionSelector()));
      for (const IndexSet* set : {&xcs.match_set().indices(), &xcs.action_set().indices(),
                                  &xcs.previous_action_set().indices()}) {
        for (std::uint32_t index : *set) {
          ASSERT_LT(index, xcs.macro_size());
        }
      }
      const auto outcome = maze.Move(pos, xcs.action_set().action());
      xcs.Reward(outcome.reward, outcome.at_food);
      if (outcome.at_food) {
        break;
      }
    }
    xcs.EndProblem();
  }
  EXPECT_LE(xcs.micro_size(), 200);
  EXPECT_GT(xcs.ga_count(), 0);
}

}  // namespace
}  // namespace naoxcs::xcs
