// Benchmarks of the XCS library: match-set formation (packed against a one-character-per-position
// baseline measured in the same run) and whole learning problems.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "client/xcs/learning_curve.hpp"
#include "client/xcs/maze.hpp"
#include "client/xcs/multiplexer.hpp"
#include "client/xcs/population.hpp"
#include "client/xcs/xcs.hpp"

namespace naoxcs::xcs {
namespace {

// A population of `size` random conditions of `bits` positions with P# = 0.6, the generality
// typical of an evolved population.
Population RandomPopulation(std::size_t bits, int size, Random& random) {
  Population population(bits);
  for (int i = 0; i < size; ++i) {
    Classifier cl;
    cl.condition = Condition(bits);
    for (std::size_t b = 0; b < bits; ++b) {
      if (!random.Chance(0.6)) {
        cl.condition.Set(b, random.Chance(0.5) ? '1' : '0');
      }
    }
    cl.action = static_cast<int>(random.Below(2));
    population.Add(std::move(cl));
  }
  return population;
}

std::vector<BitString> RandomInputs(std::size_t bits, Random& random) {
  std::vector<BitString> inputs;
  for (int i = 0; i < 256; ++i) {
    BitString input(bits);
    for (std::size_t b = 0; b < bits; ++b) {
      input.Set(b, random.Chance(0.5));
    }
    inputs.push_back(input);
  }
  return inputs;
}

void BM_MatchSetPacked(benchmark::State& state) {
  const auto bits = static_cast<std::size_t>(state.range(0));
  const auto size = static_cast<int>(state.range(1));
  Random random(1);
  const Population population = RandomPopulation(bits, size, random);
  const auto inputs = RandomInputs(bits, random);
  IndexSet matched;
  std::size_t i = 0;
  for (auto _ : state) {
    population.Match(inputs[i++ & 255], matched);
    benchmark::DoNotOptimize(matched.data());
  }
  state.SetItemsProcessed(state.iterations() * size);
}

// The baseline: conditions as strings of '0', '1', '#', compared position by position with an
// early exit, as an unpacked XCS does.
void BM_MatchSetCharBaseline(benchmark::State& state) {
  const auto bits = static_cast<std::size_t>(state.range(0));
  const auto size = static_cast<int>(state.range(1));
  Random random(1);
  const Population population = RandomPopulation(bits, size, random);
  std::vector<std::string> conditions;
  for (const Classifier& cl : population.classifiers()) {
    conditions.push_back(cl.condition.ToString());
  }
  std::vector<std::string> inputs;
  for (const BitString& b : RandomInputs(bits, random)) {
    inputs.push_back(b.ToString());
  }
  std::vector<std::uint32_t> matched;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::string& input = inputs[k++ & 255];
    matched.clear();
    for (std::size_t c = 0; c < conditions.size(); ++c) {
      const std::string& cond = conditions[c];
      bool match = true;
      for (std::size_t b = 0; b < bits; ++b) {
        if (cond[b] != '#' && cond[b] != input[b]) {
          match = false;
          break;
        }
      }
      if (match) {
        matched.push_back(static_cast<std::uint32_t>(c));
      }
    }
    benchmark::DoNotOptimize(matched.data());
  }
  state.SetItemsProcessed(state.iterations() * size);
}

void MatchArgs(benchmark::internal::Benchmark* b) {
  for (int bits : {11, 20, 37, 70}) {
    for (int size : {400, 2000, 8000}) {
      b->Args({bits, size});
    }
  }
}

BENCHMARK(BM_MatchSetPacked)->Apply(MatchArgs);
BENCHMARK(BM_MatchSetCharBaseline)->Apply(MatchArgs);

// One explore plus one exploit multiplexer problem on a population that has already learned
// (20 000 problems for 20 bits, N = 2000): the steady-state cost the throughput figures count.
void BM_MultiplexerProblem(benchmark::State& state) {
  const auto bits = static_cast<std::size_t>(state.range(0));
  const auto n = static_cast<int>(state.range(1));
  Parameters p;
  p.population_size = n;
  Xcs xcs(p, bits, 2, 1);
  const Multiplexer mux(bits);
  Random inputs(2);
  LearningCurveOptions warmup;
  warmup.problems = state.range(2);
  RunMultiplexer(xcs, mux, inputs, warmup);
  LearningCurveOptions one;
  one.problems = 1;
  one.window = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(RunMultiplexer(xcs, mux, inputs, one).steps);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["macro"] = static_cast<double>(xcs.macro_size());
}
BENCHMARK(BM_MultiplexerProblem)
    ->Args({6, 400, 5000})
    ->Args({11, 800, 10000})
    ->Args({20, 2000, 20000});

// One explore plus one exploit Maze4 problem (N = 1600) after 1000 learning problems.
void BM_MazeProblem(benchmark::State& state) {
  const Maze maze = Maze::FromFile(std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/" +
                                   (state.range(0) == 0 ? "maze4.txt" : "woods2.txt"));
  Parameters p;
  p.population_size = state.range(0) == 0 ? 1600 : 800;
  p.do_action_set_subsumption = false;
  Xcs xcs(p, maze.input_length(), Maze::kActionCount, 1);
  Random starts(2);
  LearningCurveOptions options;
  options.exploit_mode = LearningMode::kUpdate;
  options.problems = 1000;
  RunMaze(xcs, maze, starts, options);
  options.problems = 1;
  options.window = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(RunMaze(xcs, maze, starts, options).steps);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "maze4" : "woods2");
}
BENCHMARK(BM_MazeProblem)->Arg(0)->Arg(1);

// Whole learning runs from an empty population, as naoxcs-xcs does them, with the behaviour of the
// previous release (Arg 0: prediction-first update, whole-parent offspring fitness, no subsumption
// fallback, step-limit drop) and with today's defaults (Arg 1), in the same run: the ratio of the
// two items-per-second figures is the speed kept (docs/performance.md). One item is one explore
// plus one exploit problem.
Parameters Behaviour(Parameters p, bool today) {
  if (!today) {
    p.update_order = UpdateOrder::kPredictionFirst;
    p.offspring_fitness = OffspringFitness::kWhole;
    p.ga_subsumption_fallback = false;
  }
  return p;
}

void BM_WholeMultiplexerRun(benchmark::State& state) {
  const bool today = state.range(0) == 1;
  const Multiplexer mux(20);
  Parameters p = Behaviour(Preset("butz-wilson"), today);
  p.population_size = 2000;
  LearningCurveOptions options;
  options.problems = 20000;
  options.window = 1000;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Xcs xcs(p, 20, 2, seed);
    Random inputs(seed++);
    benchmark::DoNotOptimize(RunMultiplexer(xcs, mux, inputs, options).steps);
  }
  state.SetItemsProcessed(state.iterations() * options.problems);
  state.SetLabel(today ? "20-mux, today's defaults" : "20-mux, previous behaviour");
}
BENCHMARK(BM_WholeMultiplexerRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_WholeMazeRun(benchmark::State& state) {
  const bool today = state.range(0) == 1;
  const Maze maze = Maze::FromFile(std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/maze5.txt");
  Parameters p = Behaviour(Preset("butz-wilson"), today);
  p.population_size = 1600;
  p.do_action_set_subsumption = false;
  LearningCurveOptions options;
  options.problems = 2000;
  options.exploit_mode = LearningMode::kUpdate;
  options.step_limit = today ? LearningCurveOptions{}.step_limit : StepLimitEnd::kDrop;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Xcs xcs(p, maze.input_length(), Maze::kActionCount, seed);
    Random starts(seed++);
    benchmark::DoNotOptimize(RunMaze(xcs, maze, starts, options).steps);
  }
  state.SetItemsProcessed(state.iterations() * options.problems);
  state.SetLabel(today ? "Maze5, today's defaults" : "Maze5, previous behaviour");
}
BENCHMARK(BM_WholeMazeRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace naoxcs::xcs

BENCHMARK_MAIN();
