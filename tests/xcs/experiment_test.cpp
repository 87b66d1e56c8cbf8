// Learning tests: XCS must reach the published performance on the standard benchmarks. Each test
// averages several fixed seeds; the sanitizer build (NAOXCS_XCS_FEW_SEEDS) runs fewer seeds so CI
// stays fast, with the same thresholds.
#include "client/xcs/experiment.hpp"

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
double Tail(const ExperimentResult& result, std::size_t points) {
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
    ExperimentOptions options;
    options.problems = problems;
    const ExperimentResult result = RunMultiplexer(xcs, Multiplexer(bits), inputs, options);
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
    ExperimentOptions options;
    options.problems = problems;
    options.exploit_mode = LearningMode::kUpdate;
    sum += Tail(RunMaze(xcs, maze, starts, options), 10);
  }
  return sum / kSeeds;
}

// Wilson (1995) and Butz & Wilson (2001): XCS solves the 6-multiplexer (100 %) within a few
// thousand explore problems with N = 400.
TEST(ExperimentTest, LearnsSixMultiplexer) {
  const double performance = MultiplexerPerformance(6, 400, 4000);
  std::cout << "6-multiplexer: " << performance << " correct\n";
  EXPECT_GE(performance, 0.99);
}

// Same sources: the 11-multiplexer is solved within about 10 000 explore problems with N = 800.
TEST(ExperimentTest, LearnsElevenMultiplexer) {
  const double performance = MultiplexerPerformance(11, 800, 12000);
  std::cout << "11-multiplexer: " << performance << " correct\n";
  EXPECT_GE(performance, 0.99);
}

// Wilson (1995): in Woods2 XCS reaches about 1.7 steps to food (optimum 1.69) with N = 800; the
// issue's acceptance threshold is 2.0 steps, averaged over the last 500 exploit problems.
TEST(ExperimentTest, LearnsWoods2) {
  const double steps = MazeSteps("woods2.txt", 800, 1000);
  std::cout << "Woods2: " << steps << " steps\n";
  EXPECT_LE(steps, 2.0);
}

// Lanzi (1999): XCS reaches the optimum 3.5 steps in Maze4; the threshold is 4.0 steps.
TEST(ExperimentTest, LearnsMaze4) {
  const double steps = MazeSteps("maze4.txt", 1600, 2000);
  std::cout << "Maze4: " << steps << " steps\n";
  EXPECT_LE(steps, 4.0);
}

TEST(ExperimentTest, StopsWhenTheCallbackSaysSo) {
  Xcs xcs(Parameters{}, 6, 2, 1);
  Random inputs(1);
  ExperimentOptions options;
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
