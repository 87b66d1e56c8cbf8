#include "client/experiment/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace naoxcs::experiment {
namespace {

// Largest exact_max: the enumeration holds n(n + 1) + 1 probabilities and takes n passes.
constexpr std::size_t kMaxExact = 200;

// A uniform integer in [0, n), n > 0, from the full 64-bit outputs of `engine`. Outputs below
// 2^64 mod n are rejected; the 2^64 - (2^64 mod n) others are a multiple of n, so x mod n is
// exactly uniform.
std::uint64_t UniformIndex(std::mt19937_64& engine, std::uint64_t n) {
  const std::uint64_t rejected = (std::uint64_t{0} - n) % n;  // 2^64 mod n
  for (;;) {
    const std::uint64_t x = engine();
    if (x >= rejected) return x % n;
  }
}

double Mean(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// The q-quantile of sorted values, interpolated linearly between order statistics.
double Quantile(const std::vector<double>& sorted, double q) {
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(below);
  return sorted[below] + frac * (sorted[below + 1] - sorted[below]);
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// P(W+ <= w) and P(W+ >= w) under the null, W+ the sum of a random subset of `ranks2` (doubled
// ranks: integers even for average ranks), each subset equally likely.
struct Tails {
  double lower = 0.0;
  double upper = 0.0;
};

Tails ExactTails(const std::vector<std::uint64_t>& ranks2, std::uint64_t observed2) {
  std::uint64_t total = 0;
  for (std::uint64_t r : ranks2) total += r;
  // probability[s]: the chance that the ranks seen so far with a positive sign sum to s.
  std::vector<double> probability(total + 1, 0.0);
  probability[0] = 1.0;
  std::uint64_t reach = 0;
  for (std::uint64_t r : ranks2) {
    reach += r;
    for (std::uint64_t s = reach + 1; s-- > 0;) {
      const double with = s >= r ? probability[s - r] : 0.0;
      probability[s] = 0.5 * (probability[s] + with);
    }
  }
  Tails t;
  for (std::uint64_t s = 0; s <= total; ++s) {
    if (s <= observed2) t.lower += probability[s];
    if (s >= observed2) t.upper += probability[s];
  }
  return t;
}

}  // namespace

Interval BootstrapMean(std::span<const double> values, double level, std::uint32_t resamples,
                       std::uint64_t seed) {
  if (values.empty()) throw std::invalid_argument("BootstrapMean: no values");
  if (!(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("BootstrapMean: level " + std::to_string(level) +
                                " is not in (0, 1)");
  }
  if (resamples == 0) throw std::invalid_argument("BootstrapMean: resamples = 0");
  Interval interval;
  interval.n = values.size();
  interval.mean = Mean(values);
  if (values.size() == 1) {
    interval.low = interval.high = interval.mean;
    return interval;
  }
  std::mt19937_64 engine(seed);
  std::vector<double> means(resamples);
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i)
      sum += values[UniformIndex(engine, values.size())];
    m = sum / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  const double tail = 0.5 * (1.0 - level);
  interval.low = Quantile(means, tail);
  interval.high = Quantile(means, 1.0 - tail);
  return interval;
}

PairedTest WilcoxonSignedRank(std::span<const double> a, std::span<const double> b,
                              std::size_t exact_max) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("WilcoxonSignedRank: " + std::to_string(a.size()) +
                                " values against " + std::to_string(b.size()));
  }
  if (a.empty()) throw std::invalid_argument("WilcoxonSignedRank: no pairs");
  if (exact_max > kMaxExact) {
    throw std::invalid_argument("WilcoxonSignedRank: exact_max " + std::to_string(exact_max) +
                                " is above " + std::to_string(kMaxExact));
  }
  PairedTest test;
  test.n = a.size();
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  test.mean_difference = Mean(d);
  test.median_difference = Median(d);
  test.difference = BootstrapMean(d);

  std::vector<double> nonzero;
  for (double x : d) {
    if (x != 0.0) nonzero.push_back(x);
  }
  const std::size_t n = nonzero.size();
  test.nonzero = n;
  test.expected_statistic = static_cast<double>(n) * static_cast<double>(n + 1) / 4.0;
  if (n == 0) {
    test.p_value = 1.0;
    test.exact = true;
    return test;
  }
  std::sort(nonzero.begin(), nonzero.end(),
            [](double x, double y) { return std::abs(x) < std::abs(y); });
  // Doubled average ranks: a tie group over the 1-based positions i..j gets rank (i + j) / 2.
  std::vector<std::uint64_t> ranks2(n);
  double tie_term = 0.0;  // sum of t^3 - t over the tie groups
  std::uint64_t observed2 = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && std::abs(nonzero[j + 1]) == std::abs(nonzero[i])) ++j;
    const std::uint64_t rank2 = (i + 1) + (j + 1);
    const auto t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    for (std::size_t k = i; k <= j; ++k) {
      ranks2[k] = rank2;
      if (nonzero[k] > 0.0) observed2 += rank2;
    }
    i = j + 1;
  }
  test.statistic = static_cast<double>(observed2) / 2.0;
  if (n <= exact_max) {
    const Tails t = ExactTails(ranks2, observed2);
    test.exact = true;
    test.p_value = std::min(1.0, 2.0 * std::min(t.lower, t.upper));
    return test;
  }
  const auto nn = static_cast<double>(n);
  const double variance = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - tie_term / 48.0;
  const double z =
      std::max(0.0, std::abs(test.statistic - test.expected_statistic) - 0.5) / std::sqrt(variance);
  test.exact = false;
  test.p_value = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
  return test;
}

}  // namespace naoxcs::experiment
