// Learning tests: XCS must reach the published performance on the standard benchmarks. Each test
// averages several fixed seeds; the sanitizer build (NAOXCS_XCS_FEW_SEEDS) runs fewer seeds so CI
// stays fast, with the same thresholds.
#include "client/xcs/learning_curve.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <string>

namespace naoxcs::xcs {
namespace {

#ifdef NAOXCS_XCS_FEW_SEEDS
constexpr int kSeeds = 1;
#else
constexpr int kSeeds = 3;
#endif

// The mean performance over the last `points` curve points.
double Tail(const LearningCurve& result, std::size_t points) {
  double sum = 0;
  const std::size_t n = std::min(points, result.curve.size());
  for (std::size_t i = result.curve.size() - n; i < result.curve.size(); ++i) {
    sum += result.curve[i].performance;
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

double MultiplexerPerformance(std::size_t bits, int population, std::int64_t problems) {
  double sum = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Parameters p;
    p.population_size = population;
    Xcs xcs(p, bits, 2, static_cast<std::uint64_t>(seed));
    Random inputs(static_cast<std::uint64_t>(1000 + seed));
    LearningCurveOptions options;
    options.problems = problems;
    const LearningCurve result = RunMultiplexer(xcs, Multiplexer(bits), inputs, options);
    EXPECT_EQ(result.explore_problems, problems);
    sum += Tail(result, 10);
  }
  return sum / kSeeds;
}

double MazeSteps(const std::string& map, int population, std::int64_t problems) {
  const Maze maze = Maze::FromFile(std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/" + map);
  double sum = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Parameters p;
    p.population_size = population;
    p.do_action_set_subsumption = false;
    Xcs xcs(p, maze.input_length(), Maze::kActionCount, static_cast<std::uint64_t>(seed));
    Random starts(static_cast<std::uint64_t>(1000 + seed));
    LearningCurveOptions options;
    options.problems = problems;
    options.exploit_mode = LearningMode::kUpdate;
    sum += Tail(RunMaze(xcs, maze, starts, options), 10);
  }
  return sum / kSeeds;
}

// Wilson (1995) and Butz & Wilson (2001): XCS solves the 6-multiplexer (100 %) within a few
// thousand explore problems with N = 400.
TEST(LearningCurveTest, LearnsSixMultiplexer) {
  const double performance = MultiplexerPerformance(6, 400, 6000);
  std::cout << "6-multiplexer: " << performance << " correct\n";
  EXPECT_GE(performance, 0.99);
}

// Same sources: the 11-multiplexer is solved within about 10 000 explore problems with N = 800.
TEST(LearningCurveTest, LearnsElevenMultiplexer) {
  const double performance = MultiplexerPerformance(11, 800, 12000);
  std::cout << "11-multiplexer: " << performance << " correct\n";
  EXPECT_GE(performance, 0.99);
}

// Wilson (1995): in Woods2 XCS reaches about 1.7 steps to food (optimum 1.69) with N = 800; the
// issue's acceptance threshold is 2.0 steps, averaged over the last 500 exploit problems.
TEST(LearningCurveTest, LearnsWoods2) {
  const double steps = MazeSteps("woods2.txt", 800, 1000);
  std::cout << "Woods2: " << steps << " steps\n";
  EXPECT_LE(steps, 2.0);
}

// Lanzi (1999): XCS reaches the optimum 3.5 steps in Maze4; the threshold is 4.0 steps.
TEST(LearningCurveTest, LearnsMaze4) {
  const double steps = MazeSteps("maze4.txt", 1600, 2000);
  std::cout << "Maze4: " << steps << " steps\n";
  EXPECT_LE(steps, 4.0);
}

// The mean over the last 500 exploit problems (10 points) and over the seeds of the steps above
// the optimum from the same start cells: 0 for a policy that is optimal on every start.
double MazeExcess(const std::string& map, const Parameters& p, std::int64_t problems) {
  const Maze maze = Maze::FromFile(std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/" + map);
  double sum = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Xcs xcs(p, maze.input_length(), Maze::kActionCount, static_cast<std::uint64_t>(seed));
    Random starts(static_cast<std::uint64_t>(1000 + seed));
    LearningCurveOptions options;
    options.problems = problems;
    options.exploit_mode = LearningMode::kUpdate;
    const LearningCurve result = RunMaze(xcs, maze, starts, options);
    double optimal = 0;
    for (std::size_t i = result.curve.size() - 10; i < result.curve.size(); ++i) {
      optimal += result.curve[i].optimal / 10;
    }
    sum += Tail(result, 10) - optimal;
  }
  return sum / kSeeds;
}

// Maze5 (optimum 4.61 steps) with the multi-step defaults (mu = 0.01) and N = 2500: the policy is
// optimal on practically every start cell after 3000 explore problems (measured, 10 seeds of
// naoxcs-xcs: 0.000-0.014 step above the optimum of the same starts). With the former maze
// settings, mu = 0.04 and N = 1600, the same runs stay 0.19-0.69 step above it (median 0.37), so
// the threshold of 0.1 step separates the two.
TEST(LearningCurveTest, MultiStepDefaultsLearnMaze5ToTheOptimum) {
  Parameters p = MultiStepDefaults();
  p.population_size = 2500;
  const double excess = MazeExcess("maze5.txt", p, 3000);
  std::cout << "Maze5: " << excess << " steps above the optimum\n";
  EXPECT_LE(excess, 0.1);
}

// The 37-multiplexer with the mux37 preset, one seed (a run of 100 000 problems is a few CPU
// seconds): with mu = 0.01 the last 1000 exploit problems are 69-70 % correct after 100 000
// explore problems (naoxcs-xcs, seeds 1-3), with the former mu = 0.04 53-54 %; 62 % separates them.
TEST(LearningCurveTest, Mux37PresetLearnsTheThirtySevenMultiplexer) {
  Xcs xcs(Preset("mux37"), 37, 2, 1);
  Random inputs(1001);
  LearningCurveOptions options;
  options.problems = 100000;
  options.window = 1000;
  const LearningCurve result = RunMultiplexer(xcs, Multiplexer(37), inputs, options);
  ASSERT_FALSE(result.curve.empty());
  std::cout << "37-multiplexer: " << result.curve.back().performance << " correct\n";
  EXPECT_GE(result.curve.back().performance, 0.62);
}

// The 20-multiplexer with the mux20 preset, seeded as `naoxcs-xcs mux --bits 20 --seed 1` (whose
// run it repeats: a few tenths of a CPU second): the first 1000-problem window at >= 99 % comes at
// 21 000 explore problems there, at 19 000-28 000 over seeds 1-40 of naoxcs-xcs, and with
// butz-wilson and N = 2000 at 34 000-50 000 over the same seeds; 30 000 separates the two.
TEST(LearningCurveTest, Mux20PresetLearnsTheTwentyMultiplexer) {
  constexpr std::uint64_t kSeed = 1;
  Xcs xcs(Preset("mux20"), 20, 2, kSeed);
  Random inputs(kSeed ^ 0x9e3779b97f4a7c15ULL);  // naoxcs-xcs's problem seed for --seed 1
  LearningCurveOptions options;
  options.problems = 30000;
  options.window = 1000;
  const LearningCurve result = RunMultiplexer(xcs, Multiplexer(20), inputs, options);
  std::int64_t first = -1;
  for (const CurvePoint& point : result.curve) {
    if (point.performance >= 0.99) {
      first = point.explore_problems;
      break;
    }
  }
  std::cout << "20-multiplexer: first >= 99 % at " << first << " explore problems\n";
  EXPECT_GT(first, 0) << "never >= 99 % within 30 000 explore problems";
}

// One empty cell walled in, food out of reach: every problem reaches the step limit (1 step).
Maze WalledIn() {
  return Maze::FromText("OOOOO\nO.OFO\nOOOOO\n", "walled-in");
}

// The summed experience of the population after `problems` explore/exploit pairs that all end at
// the step limit.
std::int64_t ExperienceAfterStepLimits(StepLimitEnd end, LearningMode exploit) {
  const Maze maze = WalledIn();
  Xcs xcs(Parameters{}, maze.input_length(), Maze::kActionCount, 1);
  Random starts(1);
  LearningCurveOptions options;
  options.problems = 3;
  options.window = 1;
  options.max_steps = 1;
  options.step_limit = end;
  options.exploit_mode = exploit;
  RunMaze(xcs, maze, starts, options);
  std::int64_t experience = 0;
  for (const Classifier& cl : xcs.population().classifiers()) {
    experience += cl.experience;
  }
  return experience;
}

// Dropping the last action set at the step limit (today's behaviour) never updates anything in a
// maze whose problems all end there; the terminal update with reward 0 (xcspp) updates every
// problem's last [A]; carrying [A]-1 updates it in the next problem, where that problem learns.
TEST(LearningCurveTest, StepLimitEndDecidesWhetherTheLastActionSetLearns) {
  EXPECT_EQ(ExperienceAfterStepLimits(StepLimitEnd::kDrop, LearningMode::kUpdate), 0);
  // 3 explore and 3 exploit problems, each updating one action set of at least one rule.
  EXPECT_GE(ExperienceAfterStepLimits(StepLimitEnd::kTerminal, LearningMode::kUpdate), 6);
  EXPECT_EQ(ExperienceAfterStepLimits(StepLimitEnd::kTerminal, LearningMode::kFrozen), 3);
  EXPECT_GE(ExperienceAfterStepLimits(StepLimitEnd::kCarry, LearningMode::kUpdate), 5);
}

// Exploit problems in kLearn mode learn fully: they advance the time step like explore problems
// (kUpdate ones do not) and so take part in the GA.
TEST(LearningCurveTest, LearningExploitProblemsAdvanceTheTimeStep) {
  const Maze maze = Maze::FromFile(std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/woods2.txt");
  for (const LearningMode exploit : {LearningMode::kUpdate, LearningMode::kLearn}) {
    Xcs xcs(Parameters{}, maze.input_length(), Maze::kActionCount, 1);
    Random starts(2);
    LearningCurveOptions options;
    options.problems = 20;
    options.window = 1;
    options.exploit_mode = exploit;
    const LearningCurve curve = RunMaze(xcs, maze, starts, options);
    std::int64_t exploit_steps = 0;
    for (const CurvePoint& point : curve.curve) {
      exploit_steps += static_cast<std::int64_t>(point.performance);
    }
    EXPECT_EQ(xcs.time_step() + (exploit == LearningMode::kLearn ? 0 : exploit_steps), curve.steps);
  }
}

// Each maze curve point carries the optimum over its own start cells: no policy can beat it, a
// window of one exploit problem holds one start cell's shortest distance (Woods2: 1 to 3 steps),
// and the unreachable start of the walled-in maze counts as the whole step limit.
TEST(LearningCurveTest, MazePointsCarryTheOptimumOfTheirOwnStartCells) {
  const Maze maze = Maze::FromFile(std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/woods2.txt");
  Xcs xcs(Parameters{}, maze.input_length(), Maze::kActionCount, 1);
  Random starts(3);
  LearningCurveOptions options;
  options.problems = 200;
  options.window = 1;
  options.exploit_mode = LearningMode::kUpdate;
  const LearningCurve curve = RunMaze(xcs, maze, starts, options);
  ASSERT_EQ(curve.curve.size(), 200U);
  for (const CurvePoint& point : curve.curve) {
    EXPECT_GE(point.performance, point.optimal);
    EXPECT_GE(point.optimal, 1.0);
    EXPECT_LE(point.optimal, 3.0);
  }
  const Maze walled = WalledIn();
  Xcs none(Parameters{}, walled.input_length(), Maze::kActionCount, 1);
  options.problems = 2;
  options.max_steps = 4;
  const LearningCurve stuck = RunMaze(none, walled, starts, options);
  ASSERT_EQ(stuck.curve.size(), 2U);
  EXPECT_EQ(stuck.curve.back().optimal, 4.0);
  EXPECT_EQ(stuck.curve.back().performance, 4.0);
}

TEST(LearningCurveTest, StopsWhenTheCallbackSaysSo) {
  Xcs xcs(Parameters{}, 6, 2, 1);
  Random inputs(1);
  LearningCurveOptions options;
  options.problems = 1000;
  options.window = 10;
  int points = 0;
  const auto result = RunMultiplexer(xcs, Multiplexer(6), inputs, options,
                                     [&](const CurvePoint&) { return ++points < 3; });
  EXPECT_EQ(result.curve.size(), 3U);
  EXPECT_EQ(result.explore_problems, 30);
}

}  // namespace
}  // namespace naoxcs::xcs
