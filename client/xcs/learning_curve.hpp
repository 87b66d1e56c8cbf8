#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "client/xcs/maze.hpp"
#include "client/xcs/multiplexer.hpp"
#include "client/xcs/random.hpp"
#include "client/xcs/xcs.hpp"

namespace naoxcs::xcs {

/// What happens to the last action set of a multi-step problem that reaches the step limit without
/// food.
enum class StepLimitEnd {
  kDrop,      ///< The problem ends without an update: the last [A] (now [A]-1) is forgotten.
  kTerminal,  ///< The last step is treated as the end of the problem with reward 0: [A]-1 is
              ///< updated towards gamma * max PA and [A] towards 0 (xcspp).
  kCarry,     ///< [A]-1 is kept into the next problem and updated towards gamma * max PA of that
              ///< problem's first state (only where the next problem learns).
};

/// How a learning curve alternates explore and exploit problems, as the literature does: each
/// explore problem (learning, actions chosen by the explore selector) is followed by one exploit
/// problem (greedy actions) that measures performance, frozen, with reinforcement only (no GA), as
/// Wilson (1995) ran the Woods exploit problems, or learning fully.
struct LearningCurveOptions {
  std::int64_t problems = 10000;      ///< Explore problems (each followed by an exploit problem).
  int window = 50;                    ///< Exploit problems averaged into one curve point.
  int max_steps = 50;                 ///< Step limit of a multi-step problem.
  bool explore_semi_uniform = false;  ///< Explore with the semi-uniform selector (p_explr)
                                      ///< instead of purely random actions.
  LearningMode exploit_mode = LearningMode::kFrozen;  ///< Mode of the maze exploit problems.
  StepLimitEnd step_limit = StepLimitEnd::kDrop;      ///< A maze problem that reaches max_steps.
};

/// One point of a learning curve: the averages over the last `window` exploit problems.
struct CurvePoint {
  std::int64_t explore_problems = 0;  ///< Explore problems done so far.
  double performance = 0;             ///< Multiplexer: fraction correct; maze: mean steps to food.
  double system_error = 0;  ///< Mean |prediction - payoff| of the exploit steps, in reward units.
  std::size_t macro_size = 0;   ///< Macro-classifiers at this point.
  std::int64_t micro_size = 0;  ///< Micro-classifiers at this point.
  /// Maze: the mean shortest steps to food from this window's start cells, i.e. the performance an
  /// optimal policy shows on the same problems (the steps minus this is the policy's own excess,
  /// free of the sampling of start cells). Multiplexer: 1.
  double optimal = 1;
};

/// Called after every curve point; return false to stop the run early.
using CurveCallback = std::function<bool(const CurvePoint&)>;

/// A learning curve and what its run did.
struct LearningCurve {
  std::vector<CurvePoint> curve;      ///< One point per window.
  std::int64_t explore_problems = 0;  ///< Explore problems run.
  std::int64_t exploit_problems = 0;  ///< Exploit problems run.
  std::int64_t steps = 0;             ///< All steps (explore and exploit).
};

/// Runs `options.problems` explore/exploit pairs of the multiplexer. Inputs are drawn from
/// `problem_random`; `xcs` draws its own choices from its generator.
LearningCurve RunMultiplexer(Xcs& xcs, const Multiplexer& problem, Random& problem_random,
                             const LearningCurveOptions& options,
                             const CurveCallback& on_point = {});

/// Runs `options.problems` explore/exploit pairs in `maze`: each problem starts on a random empty
/// cell and ends on food or after max_steps steps (then as options.step_limit says). Exploit
/// problems in kLearn mode learn fully (GA included), kUpdate without GA, kFrozen not at all.
/// Start cells are drawn from `problem_random`.
LearningCurve RunMaze(Xcs& xcs, const Maze& maze, Random& problem_random,
                      const LearningCurveOptions& options, const CurveCallback& on_point = {});

}  // namespace naoxcs::xcs
