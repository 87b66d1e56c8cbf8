#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/messages.hpp"

namespace naoxcs::console {

/// One kind of trial (explore or exploit) folded into a PlotBucket: how many, and the least,
/// summed and greatest steps and payoff.
struct PlotKindSummary {
  std::uint32_t count = 0;
  double steps_min = 0.0;
  double steps_sum = 0.0;
  double steps_max = 0.0;
  double payoff_min = 0.0;
  double payoff_sum = 0.0;
  double payoff_max = 0.0;

  void Add(const msg::LearningProgress& trial);
  void Merge(const PlotKindSummary& other);
};

/// Consecutive older trials folded into one point of the plots: the trial numbers it spans, the
/// explore and the exploit trials apart, and the population sizes after its last trial.
struct PlotBucket {
  std::uint32_t first_trial = 0;
  std::uint32_t last_trial = 0;
  std::uint32_t trials = 0;
  PlotKindSummary explore;
  PlotKindSummary exploit;
  std::uint32_t macro_population = 0;
  std::uint32_t micro_population = 0;

  void Add(const msg::LearningProgress& trial);
  /// Appends `later`, the bucket right after this one.
  void Merge(const PlotBucket& later);
};

/// The plots' history of a session, bounded however long it runs: the newest `recent` trials in
/// full, and every older one folded into at most `max_buckets` buckets of equal width (in
/// trials). A bucket holds `width()` trials; when the buckets would exceed `max_buckets`,
/// neighbours are merged pairwise and the width doubles, so the buckets always cover every
/// trial since the first, oldest first. Memory: `recent` trials plus `max_buckets` buckets.
class PlotHistory {
 public:
  /// Throws std::invalid_argument unless recent >= 1 and max_buckets >= 2.
  PlotHistory(std::size_t recent, std::size_t max_buckets);

  void Add(const msg::LearningProgress& trial);

  const std::deque<msg::LearningProgress>& recent() const { return recent_; }
  const std::vector<PlotBucket>& buckets() const { return buckets_; }
  /// Trials per bucket (the last bucket may hold fewer).
  std::uint64_t width() const { return width_; }
  /// Trials added so far.
  std::uint64_t total() const { return total_; }
  std::size_t recent_limit() const { return recent_limit_; }
  std::size_t max_buckets() const { return max_buckets_; }

  /// {"trials", "recent_limit", "max_buckets", "bucket_width", "buckets": [{first_trial,
  /// last_trial, trials, explore: {count, steps: {min, mean, max}, payoff: {…}}, exploit: {…},
  /// macro_population, micro_population}], "recent": [trial, …]} (see docs/console.md).
  nlohmann::json ToJson() const;

 private:
  void Fold(const msg::LearningProgress& trial);

  std::size_t recent_limit_;
  std::size_t max_buckets_;
  std::deque<msg::LearningProgress> recent_;
  std::vector<PlotBucket> buckets_;
  std::uint64_t width_ = 1;
  std::uint64_t total_ = 0;
};

}  // namespace naoxcs::console
