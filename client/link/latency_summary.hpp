#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace naoxcs::client {

/// Percentiles of a set of durations, in milliseconds.
struct LatencySummary {
  std::size_t count = 0;
  double mean_ms = 0.0;
  double min_ms = 0.0;
  double p50_ms = 0.0;
  double p90_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
};

/// Summarizes `samples_ms` (nearest-rank percentiles); all zero when empty.
LatencySummary Summarize(std::vector<double> samples_ms);

nlohmann::json ToJson(const LatencySummary& summary);

}  // namespace naoxcs::client
