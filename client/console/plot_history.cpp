#include "client/console/plot_history.hpp"

#include <algorithm>
#include <stdexcept>

#include "client/console/api_json.hpp"

namespace naoxcs::console {

using nlohmann::json;

void PlotKindSummary::Add(const msg::LearningProgress& trial) {
  const double steps = trial.steps;
  if (count == 0) {
    steps_min = steps_max = steps;
    payoff_min = payoff_max = trial.payoff;
  }
  ++count;
  steps_min = std::min(steps_min, steps);
  steps_max = std::max(steps_max, steps);
  steps_sum += steps;
  payoff_min = std::min(payoff_min, trial.payoff);
  payoff_max = std::max(payoff_max, trial.payoff);
  payoff_sum += trial.payoff;
}

void PlotKindSummary::Merge(const PlotKindSummary& other) {
  if (other.count == 0) return;
  if (count == 0) {
    *this = other;
    return;
  }
  count += other.count;
  steps_min = std::min(steps_min, other.steps_min);
  steps_max = std::max(steps_max, other.steps_max);
  steps_sum += other.steps_sum;
  payoff_min = std::min(payoff_min, other.payoff_min);
  payoff_max = std::max(payoff_max, other.payoff_max);
  payoff_sum += other.payoff_sum;
}

void PlotBucket::Add(const msg::LearningProgress& trial) {
  if (trials == 0) first_trial = trial.trial;
  last_trial = trial.trial;
  ++trials;
  (trial.exploit ? exploit : explore).Add(trial);
  macro_population = trial.macro_population;
  micro_population = trial.micro_population;
}

void PlotBucket::Merge(const PlotBucket& later) {
  if (later.trials == 0) return;
  if (trials == 0) first_trial = later.first_trial;
  last_trial = later.last_trial;
  trials += later.trials;
  explore.Merge(later.explore);
  exploit.Merge(later.exploit);
  macro_population = later.macro_population;
  micro_population = later.micro_population;
}

PlotHistory::PlotHistory(std::size_t recent, std::size_t max_buckets)
    : recent_limit_(recent), max_buckets_(max_buckets) {
  if (recent < 1) throw std::invalid_argument("the plots must keep at least 1 recent trial");
  if (max_buckets < 2) throw std::invalid_argument("the plots need at least 2 buckets");
}

void PlotHistory::Add(const msg::LearningProgress& trial) {
  ++total_;
  recent_.push_back(trial);
  while (recent_.size() > recent_limit_) {
    Fold(recent_.front());
    recent_.pop_front();
  }
}

void PlotHistory::Fold(const msg::LearningProgress& trial) {
  if (buckets_.empty() || buckets_.back().trials >= width_) buckets_.emplace_back();
  buckets_.back().Add(trial);
  if (buckets_.size() <= max_buckets_) return;
  // Twice as wide: each pair of neighbours becomes one bucket (an odd last one stays alone,
  // holding fewer trials than the new width, and fills up first).
  std::vector<PlotBucket> merged;
  merged.reserve(buckets_.size() / 2 + 1);
  for (std::size_t i = 0; i < buckets_.size(); i += 2) {
    PlotBucket b = buckets_[i];
    if (i + 1 < buckets_.size()) b.Merge(buckets_[i + 1]);
    merged.push_back(b);
  }
  buckets_ = std::move(merged);
  width_ *= 2;
}

namespace {

json KindJson(const PlotKindSummary& k) {
  if (k.count == 0) return {{"count", 0}, {"steps", nullptr}, {"payoff", nullptr}};
  const double n = k.count;
  return {{"count", k.count},
          {"steps", {{"min", k.steps_min}, {"mean", k.steps_sum / n}, {"max", k.steps_max}}},
          {"payoff", {{"min", k.payoff_min}, {"mean", k.payoff_sum / n}, {"max", k.payoff_max}}}};
}

}  // namespace

json PlotHistory::ToJson() const {
  json buckets = json::array();
  for (const PlotBucket& b : buckets_) {
    buckets.push_back({{"first_trial", b.first_trial},
                       {"last_trial", b.last_trial},
                       {"trials", b.trials},
                       {"explore", KindJson(b.explore)},
                       {"exploit", KindJson(b.exploit)},
                       {"macro_population", b.macro_population},
                       {"micro_population", b.micro_population}});
  }
  json recent = json::array();
  for (const msg::LearningProgress& t : recent_) recent.push_back(t);
  return {{"trials", total_},
          {"recent_limit", recent_limit_},
          {"max_buckets", max_buckets_},
          {"bucket_width", width_},
          {"buckets", buckets},
          {"recent", recent}};
}

}  // namespace naoxcs::console
