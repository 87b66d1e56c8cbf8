#include "client/xcs/learning_curve.hpp"

#include <cmath>

namespace naoxcs::xcs {

namespace {

// Accumulates exploit results into curve points.
class Curve {
 public:
  Curve(LearningCurve& result, int window, const CurveCallback& on_point)
      : result_(result), window_(window), on_point_(on_point) {}

  // Returns false when the callback asks to stop.
  bool Add(const Xcs& xcs, double performance, double error, double optimal = 1) {
    performance_sum_ += performance;
    error_sum_ += error;
    optimal_sum_ += optimal;
    if (++count_ < window_) {
      return true;
    }
    CurvePoint point;
    point.explore_problems = result_.explore_problems;
    point.performance = performance_sum_ / count_;
    point.system_error = error_sum_ / count_;
    point.optimal = optimal_sum_ / count_;
    point.macro_size = xcs.macro_size();
    point.micro_size = xcs.micro_size();
    result_.curve.push_back(point);
    performance_sum_ = error_sum_ = optimal_sum_ = 0;
    count_ = 0;
    return !on_point_ || on_point_(point);
  }

 private:
  LearningCurve& result_;
  int window_;
  const CurveCallback& on_point_;
  double performance_sum_ = 0;
  double error_sum_ = 0;
  double optimal_sum_ = 0;
  int count_ = 0;
};

ActionSelector ExploreSelector(const Xcs& xcs, const LearningCurveOptions& options) {
  return options.explore_semi_uniform ? SemiUniformActionSelector(xcs.parameters().p_explore)
                                      : RandomActionSelector();
}

// What every curve run sets up: the result and its curve, the explore and greedy selectors, and
// the learning mode to go back to at the end (a frozen system learns while its curve is drawn).
struct CurveRun {
  CurveRun(const Xcs& xcs, const LearningCurveOptions& options, const CurveCallback& on_point)
      : curve(result, options.window, on_point),
        explore(ExploreSelector(xcs, options)),
        learning(xcs.mode() == LearningMode::kFrozen ? LearningMode::kLearn : xcs.mode()) {}
  CurveRun(const CurveRun&) = delete;
  CurveRun& operator=(const CurveRun&) = delete;

  LearningCurve result;
  Curve curve;
  ActionSelector explore;
  ActionSelector greedy = GreedyActionSelector();
  LearningMode learning;
};

// Whether the step just taken ends the problem for the update: on food, or at the step limit when
// the limit is treated as a terminal state.
bool EndsProblem(const Maze::Outcome& outcome, int steps, const LearningCurveOptions& options) {
  return outcome.at_food ||
         (steps == options.max_steps && options.step_limit == StepLimitEnd::kTerminal);
}

// One explore problem from `position`; returns true if it reached the step limit with [A]-1 to be
// carried into the next problem.
bool RunMazeProblem(Xcs& xcs, const Maze& maze, Maze::Position& position,
                    const ActionSelector& explore, const LearningCurveOptions& options,
                    BitString& input, LearningCurve& result) {
  for (int step = 0; step < options.max_steps; ++step) {
    maze.Sense(position, input);
    xcs.FormMatchSet(input);
    const int action = xcs.SelectAction(explore);
    xcs.FormActionSet(action);
    const Maze::Outcome outcome = maze.Move(position, action);
    xcs.Reward(outcome.reward, EndsProblem(outcome, step + 1, options));
    ++result.steps;
    if (outcome.at_food) {
      return false;
    }
  }
  return options.step_limit == StepLimitEnd::kCarry;
}

}  // namespace

LearningCurve RunMultiplexer(Xcs& xcs, const Multiplexer& problem, Random& problem_random,
                             const LearningCurveOptions& options, const CurveCallback& on_point) {
  CurveRun run(xcs, options, on_point);
  LearningCurve& result = run.result;
  const LearningMode learning = run.learning;
  for (std::int64_t p = 0; p < options.problems; ++p) {
    xcs.set_mode(learning);
    BitString input = problem.RandomInput(problem_random);
    xcs.FormMatchSet(input);
    int action = xcs.SelectAction(run.explore);
    xcs.FormActionSet(action);
    xcs.Reward(problem.Reward(input, action), true);
    ++result.explore_problems;

    xcs.set_mode(LearningMode::kFrozen);
    input = problem.RandomInput(problem_random);
    xcs.FormMatchSet(input);
    action = xcs.SelectAction(run.greedy);
    const double reward = problem.Reward(input, action);
    const double error = std::abs(xcs.prediction_array().value(action) - reward);
    xcs.EndProblem();
    ++result.exploit_problems;
    result.steps += 2;
    if (!run.curve.Add(xcs, reward > 0 ? 1.0 : 0.0, error)) {
      break;
    }
  }
  xcs.set_mode(learning);
  return result;
}

LearningCurve RunMaze(Xcs& xcs, const Maze& maze, Random& problem_random,
                      const LearningCurveOptions& options, const CurveCallback& on_point) {
  CurveRun run(xcs, options, on_point);
  LearningCurve& result = run.result;
  const LearningMode learning = run.learning;
  BitString input(maze.input_length());
  for (std::int64_t p = 0; p < options.problems; ++p) {
    xcs.set_mode(learning);
    Maze::Position position = maze.RandomStart(problem_random);
    const bool carried = RunMazeProblem(xcs, maze, position, run.explore, options, input, result);
    if (!carried) {
      xcs.EndProblem();
    }
    ++result.explore_problems;

    xcs.set_mode(options.exploit_mode);
    position = maze.RandomStart(problem_random);
    // A start cell without a way to food costs the whole step limit even for an optimal policy.
    const int shortest = maze.StepsToFood(position);
    const double optimal = shortest > 0 ? shortest : options.max_steps;
    int steps = 0;
    double error_sum = 0;
    double last_prediction = 0;
    bool have_last = false;
    for (; steps < options.max_steps;) {
      maze.Sense(position, input);
      xcs.FormMatchSet(input);
      if (have_last) {
        error_sum +=
            std::abs(last_prediction - xcs.parameters().gamma * xcs.prediction_array().Max());
      }
      const int action = xcs.SelectAction(run.greedy);
      last_prediction = xcs.prediction_array().value(action);
      have_last = true;
      xcs.FormActionSet(action);
      const Maze::Outcome outcome = maze.Move(position, action);
      ++steps;
      xcs.Reward(outcome.reward, EndsProblem(outcome, steps, options));
      if (outcome.at_food) {
        error_sum += std::abs(last_prediction - outcome.reward);
        have_last = false;
        break;
      }
    }
    if (!(options.step_limit == StepLimitEnd::kCarry && steps == options.max_steps && have_last)) {
      xcs.EndProblem();
    }
    result.steps += steps;
    ++result.exploit_problems;
    if (!run.curve.Add(xcs, steps, error_sum / steps, optimal)) {
      break;
    }
  }
  xcs.set_mode(learning);
  return result;
}

}  // namespace naoxcs::xcs
