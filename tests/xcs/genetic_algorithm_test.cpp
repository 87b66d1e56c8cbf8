#include "client/xcs/genetic_algorithm.hpp"

#include <gtest/gtest.h>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(GeneticAlgorithmTest, TriggerUsesNumerosityWeightedMeanTimeStamp) {
  Parameters p;
  p.theta_ga = 25;
  Population pop(1);
  pop.Add(MakeClassifier("#", 0, 10, 0, 0.1, 0, 3, 1, 10));
  pop.Add(MakeClassifier("1", 0, 10, 0, 0.1, 0, 1, 1, 50));
  // Mean time stamp (3 * 10 + 50) / 4 = 20.
  EXPECT_FALSE(ShouldRunGa(pop, IndexSet{0, 1}, 45, p));
  EXPECT_TRUE(ShouldRunGa(pop, IndexSet{0, 1}, 46, p));
}

TEST(GeneticAlgorithmTest, OffspringWithoutCrossoverCopyParentsWithReducedFitness) {
  Parameters p;
  p.chi = 0;
  p.mu = 0;
  p.do_ga_subsumption = false;
  Population pop(3);
  pop.Add(MakeClassifier("1#0", 1, 300, 40, 0.8, 30, 4, 6, 0));
  IndexSet set = {0};
  IndexSet* tracked[] = {&set};
  Random random(1);
  RunGa(pop, set, BitString::FromString("100"), 2, 77, p, random, tracked);
  // Both offspring are identical to the parent, so insertion merges them into it.
  ASSERT_EQ(pop.size(), 1U);
  EXPECT_EQ(pop[0].numerosity, 6);
  EXPECT_EQ(pop[0].time_stamp, 77);
}

// Offspring fitness from a parent of numerosity 4 and fitness 0.8: whole 0.8 * 0.1 = 0.08,
// per-micro (xcspp) 0.8 / 4 * 0.1 = 0.02. Full free mutation makes the offspring differ from the
// parent so they are inserted as new rules.
double OffspringFitnessWith(OffspringFitness base) {
  Parameters p;
  p.offspring_fitness = base;
  p.chi = 0;
  p.mu = 1;
  p.mutation = MutationKind::kFree;
  p.do_ga_subsumption = false;
  Population pop(8);
  pop.Add(MakeClassifier("10#01#10", 1, 300, 40, 0.8, 30, 4, 6, 0));
  IndexSet set = {0};
  IndexSet* tracked[] = {&set};
  Random random(3);
  RunGa(pop, set, BitString::FromString("10001010"), 2, 77, p, random, tracked);
  EXPECT_EQ(pop.size(), 3U);
  EXPECT_EQ(pop[1].fitness, pop[2].fitness);
  return pop[1].fitness;
}

TEST(GeneticAlgorithmTest, OffspringFitnessIsTheWholeOrOneMicroClassifiersShare) {
  EXPECT_DOUBLE_EQ(OffspringFitnessWith(OffspringFitness::kWhole), 0.08);
  EXPECT_DOUBLE_EQ(OffspringFitnessWith(OffspringFitness::kPerMicro), 0.02);
}

// An inexperienced parent cannot subsume its copies; with the fallback an accurate, experienced,
// more general rule elsewhere in the population absorbs them (xcspp), without it they are
// inserted (and merge with the identical parent).
TEST(GeneticAlgorithmTest, SubsumptionFallbackSearchesThePopulation) {
  for (const bool fallback : {false, true}) {
    Parameters p;
    p.ga_subsumption_fallback = fallback;
    p.chi = 0;
    p.mu = 0;
    Population pop(3);
    pop.Add(MakeClassifier("10#", 0, 500, 0, 0.5, 0, 1, 1, 0));   // the parent, [A]
    pop.Add(MakeClassifier("1##", 0, 500, 0, 0.5, 30, 1, 1, 0));  // a subsumer outside [A]
    IndexSet set = {0};
    IndexSet* tracked[] = {&set};
    Random random(4);
    RunGa(pop, set, BitString::FromString("101"), 2, 50, p, random, tracked);
    ASSERT_EQ(pop.size(), 2U);
    EXPECT_EQ(pop[0].numerosity, fallback ? 1 : 3) << "fallback " << fallback;
    EXPECT_EQ(pop[1].numerosity, fallback ? 3 : 1) << "fallback " << fallback;
  }
}

TEST(GeneticAlgorithmTest, CrossedOffspringTakeParentMeans) {
  Parameters p;
  p.chi = 1;
  p.mu = 0;
  p.do_ga_subsumption = false;
  p.selection = ParentSelection::kTournament;
  p.tau = 1;
  p.crossover = CrossoverKind::kUniform;
  Population pop(8);
  // Tournament with tau = 1 always picks the highest micro fitness: both parents are classifier 1.
  pop.Add(MakeClassifier("1#######", 0, 100, 10, 0.1, 5, 1, 1, 0));
  pop.Add(MakeClassifier("1######0", 0, 300, 30, 0.9, 5, 1, 1, 0));
  IndexSet set = {0, 1};
  IndexSet* tracked[] = {&set};
  Random random(2);
  RunGa(pop, set, BitString::FromString("10000000"), 2, 40, p, random, tracked);
  const auto child = pop.FindIdentical(Condition::FromString("1######0"), 0);
  ASSERT_TRUE(child.has_value());
  // The two copies of parent 1 were merged into it: it keeps its statistics, numerosity 3.
  EXPECT_EQ(pop[*child].numerosity, 3);
  EXPECT_EQ(pop.micro_size(), 4);
}

TEST(GeneticAlgorithmTest, NewOffspringStatistics) {
  Parameters p;
  p.offspring_fitness = OffspringFitness::kWhole;  // per-micro: OffspringFitnessIs... above
  p.chi = 1;
  p.mu = 0;
  p.do_ga_subsumption = false;
  p.crossover = CrossoverKind::kTwoPoint;
  Population pop(20);
  pop.Add(MakeClassifier(std::string(20, '0'), 1, 100, 10, 0.2, 50, 2, 3, 0));
  pop.Add(MakeClassifier(std::string(20, '#'), 1, 300, 30, 0.4, 50, 1, 5, 0));
  IndexSet set = {0, 1};
  IndexSet* tracked[] = {&set};
  Random random(3);
  RunGa(pop, set, BitString(20), 2, 40, p, random, tracked);
  for (std::size_t i = 2; i < pop.size(); ++i) {
    const Classifier& c = pop[i];
    EXPECT_EQ(c.experience, 0);
    EXPECT_EQ(c.numerosity, 1);
    EXPECT_EQ(c.time_stamp, 40);
    if (pop[0].condition != c.condition && pop[1].condition != c.condition) {
      // Crossed over from different parents: the means, fitness reduced tenfold.
      EXPECT_DOUBLE_EQ(c.prediction, 200);
      EXPECT_DOUBLE_EQ(c.error, 20);
      EXPECT_DOUBLE_EQ(c.fitness, 0.1 * 0.3);
    }
  }
  EXPECT_EQ(pop.micro_size(), 5);
}

TEST(GeneticAlgorithmTest, GaSubsumptionGivesNumerosityToTheParent) {
  Parameters p;
  p.chi = 0;
  p.mu = 1;  // every position flips: '#' becomes the input bit, so offspring are more specific
  p.do_ga_subsumption = true;
  Population pop(2);
  pop.Add(MakeClassifier("##", 0, 1000, 0, 0.9, 100, 1));
  IndexSet set = {0};
  IndexSet* tracked[] = {&set};
  Random random(4);
  RunGa(pop, set, BitString::FromString("10"), 1, 30, p, random, tracked);
  ASSERT_EQ(pop.size(), 1U);
  EXPECT_EQ(pop[0].numerosity, 3);
}

TEST(GeneticAlgorithmTest, NeverExceedsPopulationLimit) {
  Parameters p;
  p.population_size = 3;
  p.chi = 1;
  p.mu = 0.5;
  Population pop(6);
  pop.Add(MakeClassifier("1#0#1#", 0, 500, 5, 0.5, 10, 2));
  pop.Add(MakeClassifier("1##0##", 0, 400, 5, 0.5, 10, 1));
  IndexSet set = {0, 1};
  IndexSet* tracked[] = {&set};
  Random random(5);
  for (int i = 0; i < 50; ++i) {
    if (set.empty()) {
      break;
    }
    RunGa(pop, set, BitString::FromString("100010"), 2, i, p, random, tracked);
    EXPECT_LE(pop.micro_size(), 3);
  }
}

}  // namespace
}  // namespace naoxcs::xcs
