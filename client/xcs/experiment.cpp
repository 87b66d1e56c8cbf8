#include "client/xcs/experiment.hpp"

#include <cmath>

namespace naoxcs::xcs {

namespace {

// Accumulates exploit results into curve points.
class Curve {
 public:
  Curve(ExperimentResult& result, int window, const CurveCallback& on_point)
      : result_(result), window_(window), on_point_(on_point) {}

  // Returns false when the callback asks to stop.
  bool Add(const Xcs& xcs, double performance, double error) {
    performance_sum_ += performance;
    error_sum_ += error;
    if (++count_ < window_) {
      return true;
    }
    CurvePoint point;
    point.explore_problems = result_.explore_problems;
    point.performance = performance_sum_ / count_;
    point.system_error = error_sum_ / count_;
    point.macro_size = xcs.macro_size();
    point.micro_size = xcs.micro_size();
    result_.curve.push_back(point);
    performance_sum_ = error_sum_ = 0;
    count_ = 0;
    return !on_point_ || on_point_(point);
  }

 private:
  ExperimentResult& result_;
  int window_;
  const CurveCallback& on_point_;
  double performance_sum_ = 0;
  double error_sum_ = 0;
  int count_ = 0;
};

ActionSelector ExploreSelector(const Xcs& xcs, const ExperimentOptions& options) {
  return options.explore_semi_uniform ? SemiUniformActionSelector(xcs.parameters().p_explore)
                                      : RandomActionSelector();
}

}  // namespace

ExperimentResult RunMultiplexer(Xcs& xcs, const Multiplexer& problem, Random& problem_random,
                                const ExperimentOptions& options, const CurveCallback& on_point) {
  ExperimentResult result;
  Curve curve(result, options.window, on_point);
  const ActionSelector explore = ExploreSelector(xcs, options);
  const ActionSelector greedy = GreedyActionSelector();
  const LearningMode learning =
      xcs.mode() == LearningMode::kFrozen ? LearningMode::kLearn : xcs.mode();
  for (std::int64_t p = 0; p < options.problems; ++p) {
    xcs.set_mode(learning);
    BitString input = problem.RandomInput(problem_random);
    xcs.FormMatchSet(input);
    int action = xcs.SelectAction(explore);
    xcs.FormActionSet(action);
    xcs.Reward(problem.Reward(input, action), true);
    ++result.explore_problems;

    xcs.set_mode(LearningMode::kFrozen);
    input = problem.RandomInput(problem_random);
    xcs.FormMatchSet(input);
    action = xcs.SelectAction(greedy);
    const double reward = problem.Reward(input, action);
    const double error = std::abs(xcs.prediction_array().value(action) - reward);
    xcs.EndProblem();
    ++result.exploit_problems;
    result.steps += 2;
    if (!curve.Add(xcs, reward > 0 ? 1.0 : 0.0, error)) {
      break;
    }
  }
  xcs.set_mode(learning);
  return result;
}

ExperimentResult RunMaze(Xcs& xcs, const Maze& maze, Random& problem_random,
                         const ExperimentOptions& options, const CurveCallback& on_point) {
  ExperimentResult result;
  Curve curve(result, options.window, on_point);
  const ActionSelector explore = ExploreSelector(xcs, options);
  const ActionSelector greedy = GreedyActionSelector();
  const LearningMode learning =
      xcs.mode() == LearningMode::kFrozen ? LearningMode::kLearn : xcs.mode();
  BitString input(maze.input_length());
  for (std::int64_t p = 0; p < options.problems; ++p) {
    xcs.set_mode(learning);
    Maze::Position position = maze.RandomStart(problem_random);
    for (int step = 0; step < options.max_steps; ++step) {
      maze.Sense(position, input);
      xcs.FormMatchSet(input);
      const int action = xcs.SelectAction(explore);
      xcs.FormActionSet(action);
      const Maze::Outcome outcome = maze.Move(position, action);
      xcs.Reward(outcome.reward, outcome.at_food);
      ++result.steps;
      if (outcome.at_food) {
        break;
      }
    }
    xcs.EndProblem();
    ++result.explore_problems;

    xcs.set_mode(options.exploit_mode == LearningMode::kLearn ? LearningMode::kUpdate
                                                              : options.exploit_mode);
    position = maze.RandomStart(problem_random);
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
      const int action = xcs.SelectAction(greedy);
      last_prediction = xcs.prediction_array().value(action);
      have_last = true;
      xcs.FormActionSet(action);
      const Maze::Outcome outcome = maze.Move(position, action);
      xcs.Reward(outcome.reward, outcome.at_food);
      ++steps;
      if (outcome.at_food) {
        error_sum += std::abs(last_prediction - outcome.reward);
        have_last = false;
        break;
      }
    }
    xcs.EndProblem();
    result.steps += steps;
    ++result.exploit_problems;
    if (!curve.Add(xcs, steps, error_sum / steps)) {
      break;
    }
  }
  xcs.set_mode(learning);
  return result;
}

}  // namespace naoxcs::xcs
