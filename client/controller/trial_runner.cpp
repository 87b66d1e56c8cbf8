#include "client/controller/trial_runner.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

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
    return {selector_.Random(all).action, kUnknown};
  }
  if (kind != TrialKind::kExplore) return selector_.Greedy(values);
  switch (strategy) {
    case ExploreStrategy::kConsistent:
      // Choose() makes only the first move of a consistent-action trial (Step()).
      if (explore_starts_ != nullptr) return FreshStart(values);
      return selector_.Random(values);
    case ExploreStrategy::kUniform:
      return selector_.Random(values);
    case ExploreStrategy::kSemiUniform:
      return selector_.SemiUniform(values, p_greedy);
  }
  return selector_.Random(values);
}

ActionChoice TrialRunner::FreshStart(const PredictionValues& values) {
  if (values.size() > 32) {
    throw std::logic_error("ExploreStart::kFresh keeps its moves in 32 bits; there are " +
                           std::to_string(values.size()));
  }
  std::uint32_t& started = (*explore_starts_)[current_.text];
  PredictionValues fresh(values.size());
  bool any = false;
  for (std::size_t a = 0; a < values.size(); ++a) {
    if (values[a] && (started & (1u << a)) == 0) {
      fresh[a] = values[a];
      any = true;
    }
  }
  if (!any) {
    // Every advocated move has started a trial from this view: a new round.
    started = 0;
    fresh = values;
  }
  const ActionChoice choice{selector_.Random(fresh).action, "fresh"};
  started |= 1u << static_cast<unsigned>(choice.action);
  return choice;
}

TrialResult TrialRunner::Run(std::uint32_t number, TrialKind kind, ExploreStrategy strategy,
                             double p_greedy) {
  Begin(number, kind, strategy, p_greedy);
  while (!done()) Step();
  return Finish();
}

void TrialRunner::Begin(std::uint32_t number, TrialKind kind, ExploreStrategy strategy,
                        double p_greedy) {
  if (open_) Abandon();
  learning_ = kind == TrialKind::kExplore;
  consistent_ = learning_ && strategy == ExploreStrategy::kConsistent;
  strategy_ = strategy;
  p_greedy_ = p_greedy;
  xcs_.set_mode(learning_ ? xcs::LearningMode::kLearn : xcs::LearningMode::kFrozen);
  xcs_.EndProblem();

  result_ = {};
  result_.record.trial = number;
  result_.record.kind = kind;
  result_.record.outcome = TrialOutcome::kStepLimit;
  action_ = 0;
  choice_ = {};
  decided_.clear();
  predicted_ = 0.0;
  done_ = false;
  open_ = false;  // until the head is at (0, 0): a reset that throws leaves no trial open
  current_ = environment_.Reset();
  start_ns_ = current_.stamp_ns;
  result_.record.reset_seconds =
      last_end_ns_ > 0 ? static_cast<double>(start_ns_ - last_end_ns_) * 1e-9 : 0.0;
  open_ = true;
}

const StepRecord& TrialRunner::Step() {
  if (!open_ || done_)
    throw std::logic_error("TrialRunner::Step() needs an open, unfinished trial");
  TrialRecord& record = result_.record;
  const std::uint32_t step = record.steps + 1;
  StepRecord s;
  s.trial = record.trial;
  s.step = step;
  s.kind = record.kind;
  s.input = current_.text;
  if (consistent_ && step > 1 && current_.text == decided_) {
    choice_ = {action_, "same-input"};
  } else {
    const xcs::BitString input = ToBitString(current_);
    xcs_.FormMatchSet(input);
    if (consistent_ && step > 1) {
      // The previous action set is now [A]-1: ask how much of it the new input still matches.
      const double share = MatchingShareOfPrevious(input);
      const xcs::SetMatch match = xcs_.PreviousActionSetMatch(input);
      const double effective =
          match == xcs::SetMatch::kAll ? 1.0 : (match == xcs::SetMatch::kNone ? 0.0 : share);
      choice_ = selector_.ConsistentOnChange(action_, effective,
                                             ToPredictionValues(xcs_.prediction_array()));
    } else {
      choice_ = Choose(record.kind, strategy_, p_greedy_);
    }
    action_ = choice_.action;
    const auto& array = xcs_.prediction_array();
    predicted_ = array.advocated(action_) ? array.value(action_) : 0.0;
    xcs_.FormActionSet(action_);
    decided_ = current_.text;
  }
  s.action = action_;
  s.choice = std::string(choice_.reason);
  s.predicted = predicted_;

  const Observation next = environment_.Step(action_);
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
  const bool cut_off = !terminal && step >= environment_.config().max_steps;
  const bool changed = next.text != decided_;
  if (learning_ && (terminal || !consistent_ || changed ||
                    (cut_off && environment_.config().learn_at_step_limit))) {
    // At N_s the trial ends: [A]-1 is updated towards r + gamma max PA, and [A] towards r.
    xcs_.Reward(next.reward, terminal || (cut_off && environment_.config().learn_at_step_limit));
    s.learned = true;
  }
  result_.steps.push_back(s);
  current_ = next;
  if (s.goal) {
    record.outcome = TrialOutcome::kGoal;
    record.goal_input = next.text;
  } else if (s.boundary) {
    record.outcome = TrialOutcome::kBoundary;
  }
  done_ = terminal || step >= environment_.config().max_steps;
  if (observer_) observer_(result_.steps.back());
  return result_.steps.back();
}

TrialResult TrialRunner::Finish() {
  if (!open_ || !done_) throw std::logic_error("TrialRunner::Finish() needs a done trial");
  // Whatever the last step left ([A] of a trial cut off at N_s without learn_at_step_limit) is
  // dropped here, unlearned.
  xcs_.EndProblem();
  TrialRecord& record = result_.record;
  record.robot_seconds = static_cast<double>(current_.stamp_ns - start_ns_) * 1e-9;
  last_end_ns_ = current_.stamp_ns;
  last_end_pose_ = current_.pose;
  record.macro_population = static_cast<std::uint32_t>(xcs_.macro_size());
  record.micro_population = static_cast<std::uint32_t>(xcs_.micro_size());
  const xcs::Parameters& p = xcs_.parameters();
  record.rates = {p.beta_p, p.beta_eps, p.beta_f};
  open_ = false;
  done_ = false;
  return std::move(result_);
}

void TrialRunner::ResumeAfter(const LastEnd& end) {
  if (open_) Abandon();
  last_end_pose_ = end.pose;
  last_end_ns_ = 0;
  if (end.stamp_ns == 0) return;  // no trial finished: the next reset is the run's first
  last_end_ns_ = environment_.MoveTo(end.pose).stamp_ns;
}

void TrialRunner::Abandon() {
  xcs_.EndProblem();
  open_ = false;
  done_ = false;
  result_ = {};
}

}  // namespace naoxcs::controller
