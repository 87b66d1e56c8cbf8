#include "client/controller/trial_runner.hpp"

#include <array>

namespace naoxcs::controller {

xcs::BitString ToBitString(const Observation& observation) {
  std::array<std::uint8_t, 9> bits{};
  for (std::size_t i = 0; i < bits.size(); ++i) bits[i] = observation.bits[i] ? 1 : 0;
  return xcs::BitString(std::span<const std::uint8_t>(bits));
}

PredictionValues ToPredictionValues(const xcs::PredictionArray& array) {
  PredictionValues values(static_cast<std::size_t>(array.action_count()));
  for (int a = 0; a < array.action_count(); ++a) {
    if (array.advocated(a)) values[static_cast<std::size_t>(a)] = array.value(a);
  }
  return values;
}

double TrialRunner::MatchingShareOfPrevious(const xcs::BitString& input) const {
  const xcs::Population& population = xcs_.population();
  double matching = 0.0;
  double total = 0.0;
  for (std::uint32_t index : xcs_.previous_action_set().indices()) {
    const xcs::Classifier& c = population[index];
    const double weight = c.numerosity * c.fitness;
    total += weight;
    if (population.Matches(index, input)) matching += weight;
  }
  return total > 0.0 ? matching / total : 0.0;
}

ActionChoice TrialRunner::Choose(TrialKind kind, ExploreStrategy strategy, double p_greedy) {
  const PredictionValues values = ToPredictionValues(xcs_.prediction_array());
  bool any = false;
  for (const auto& v : values) any = any || v.has_value();
  if (!any) {
    // Only a frozen XCS meets an input nothing matches; every move is then equally unknown.
    const PredictionValues all(values.size(), 0.0);
    return {selector_.Random(all).action, "unknown"};
  }
  if (kind != TrialKind::kExplore) return selector_.Greedy(values);
  switch (strategy) {
    case ExploreStrategy::kUniform:
    case ExploreStrategy::kConsistent:
      return selector_.Random(values);
    case ExploreStrategy::kSemiUniform:
      return selector_.SemiUniform(values, p_greedy);
  }
  return selector_.Random(values);
}

TrialResult TrialRunner::Run(std::uint32_t number, TrialKind kind, ExploreStrategy strategy,
                             double p_greedy) {
  const bool learning = kind == TrialKind::kExplore;
  const bool consistent = learning && strategy == ExploreStrategy::kConsistent;
  xcs_.set_mode(learning ? xcs::LearningMode::kLearn : xcs::LearningMode::kFrozen);
  xcs_.EndProblem();

  TrialResult result;
  TrialRecord& record = result.record;
  record.trial = number;
  record.kind = kind;

  Observation current = environment_.Reset();
  const std::int64_t start_ns = current.stamp_ns;
  const std::uint32_t max_steps = environment_.config().max_steps;

  // With consistent actions, `decided` is the input the current action was chosen on; the XCS
  // sees a new step only when the bits differ from it.
  int action = 0;
  ActionChoice choice;
  std::string decided;
  double predicted = 0.0;

  record.outcome = TrialOutcome::kStepLimit;
  for (std::uint32_t step = 1; step <= max_steps; ++step) {
    StepRecord s;
    s.trial = number;
    s.step = step;
    s.kind = kind;
    s.input = current.text;
    if (consistent && step > 1 && current.text == decided) {
      choice = {action, "same-input"};
    } else {
      const xcs::BitString input = ToBitString(current);
      xcs_.FormMatchSet(input);
      if (consistent && step > 1) {
        // The previous action set is now [A]-1: ask how much of it the new input still matches.
        const double share = MatchingShareOfPrevious(input);
        const xcs::SetMatch match = xcs_.PreviousActionSetMatch(input);
        const double effective =
            match == xcs::SetMatch::kAll ? 1.0 : (match == xcs::SetMatch::kNone ? 0.0 : share);
        choice = selector_.ConsistentOnChange(action, effective,
                                              ToPredictionValues(xcs_.prediction_array()));
      } else {
        choice = Choose(kind, strategy, p_greedy);
      }
      action = choice.action;
      const auto& array = xcs_.prediction_array();
      predicted = array.advocated(action) ? array.value(action) : 0.0;
      xcs_.FormActionSet(action);
      decided = current.text;
    }
    s.action = action;
    s.choice = std::string(choice.reason);
    s.predicted = predicted;

    const Observation next = environment_.Step(action);
    s.next_input = next.text;
    s.reward = next.reward;
    s.yaw_rad = next.pose.yaw_rad;
    s.pitch_rad = next.pose.pitch_rad;
    s.robot_time_ns = next.stamp_ns;
    s.goal = next.goal;
    s.boundary = !next.goal && environment_.AtBoundary(next.pose);
    record.payoff += next.reward;
    record.steps = step;

    const bool terminal = s.goal || s.boundary;
    const bool changed = next.text != decided;
    if (learning && (terminal || !consistent || changed)) {
      xcs_.Reward(next.reward, terminal);
      s.learned = true;
    }
    result.steps.push_back(s);
    if (observer_) observer_(result.steps.back());
    current = next;
    if (s.goal) {
      record.outcome = TrialOutcome::kGoal;
      record.goal_input = next.text;
      break;
    }
    if (s.boundary) {
      record.outcome = TrialOutcome::kBoundary;
      break;
    }
  }
  // A trial cut off at N_s steps is not a terminal state of the task: its last move is not
  // rewarded as if it were.
  xcs_.EndProblem();
  record.robot_seconds = static_cast<double>(current.stamp_ns - start_ns) * 1e-9;
  record.macro_population = static_cast<std::uint32_t>(xcs_.macro_size());
  record.micro_population = static_cast<std::uint32_t>(xcs_.micro_size());
  const xcs::Parameters& p = xcs_.parameters();
  record.rates = {p.beta_p, p.beta_eps, p.beta_f};
  return result;
}

}  // namespace naoxcs::controller
