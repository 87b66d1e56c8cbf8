#include "client/link/latency_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace naoxcs::client {
namespace {

double NearestRank(const std::vector<double>& sorted, double percentile) {
  const auto rank = static_cast<std::size_t>(std::ceil(percentile / 100.0 * sorted.size()));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

}  // namespace

LatencySummary Summarize(std::vector<double> samples_ms) {
  LatencySummary summary;
  if (samples_ms.empty()) return summary;
  std::sort(samples_ms.begin(), samples_ms.end());
  summary.count = samples_ms.size();
  summary.mean_ms = std::accumulate(samples_ms.begin(), samples_ms.end(), 0.0) /
                    static_cast<double>(summary.count);
  summary.min_ms = samples_ms.front();
  summary.p50_ms = NearestRank(samples_ms, 50);
  summary.p90_ms = NearestRank(samples_ms, 90);
  summary.p99_ms = NearestRank(samples_ms, 99);
  summary.max_ms = samples_ms.back();
  return summary;
}

nlohmann::json ToJson(const LatencySummary& s) {
  return {{"count", s.count},   {"mean_ms", s.mean_ms}, {"min_ms", s.min_ms}, {"p50_ms", s.p50_ms},
          {"p90_ms", s.p90_ms}, {"p99_ms", s.p99_ms},   {"max_ms", s.max_ms}};
}

}  // namespace naoxcs::client
