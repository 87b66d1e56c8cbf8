#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace naoxcs::experiment {

/// A sample mean and a confidence interval around it.
struct Interval {
  double mean = 0.0;  ///< the sample's own mean
  double low = 0.0;   ///< lower end of the interval
  double high = 0.0;  ///< upper end of the interval
  std::size_t n = 0;  ///< sample size
};

/// The mean of `values` with a percentile bootstrap interval at `level` (0.95: the 2.5% and 97.5%
/// quantiles of `resamples` resampled means, linearly interpolated between order statistics).
///
/// Deterministic: the resampled indices come from std::mt19937_64 seeded with `seed` through an
/// exact rejection-sampling formula of this file (not a standard-library distribution), so every
/// platform gives the same interval. n == 1 gives low == high == mean. Throws
/// std::invalid_argument for no values, a level outside (0, 1) or zero resamples.
Interval BootstrapMean(std::span<const double> values, double level = 0.95,
                       std::uint32_t resamples = 10000, std::uint64_t seed = 1);

/// A Wilcoxon signed-rank test of paired samples.
struct PairedTest {
  std::size_t n = 0;                ///< pairs
  std::size_t nonzero = 0;          ///< pairs whose difference is not zero: the test's n
  double median_difference = 0.0;   ///< median of every d = a - b, zeros included
  double mean_difference = 0.0;     ///< mean of every d, zeros included
  Interval difference;              ///< BootstrapMean() of every d
  double statistic = 0.0;           ///< W+: the sum of the ranks of the positive d's
  double expected_statistic = 0.0;  ///< W+'s mean without a difference: nonzero(nonzero + 1) / 4
  double p_value = 1.0;             ///< two-sided
  bool exact = true;                ///< p from the exact null distribution, else the normal one
};

/// Two-sided Wilcoxon signed-rank test on d = a[i] - b[i].
///
/// Zero differences are dropped (Wilcoxon's method); the others are ranked by |d|, tied |d|'s
/// sharing their average rank. With at most `exact_max` nonzero differences the p-value is exact:
/// the null distribution of W+ (every sign equally likely, the observed ranks kept, ties
/// included) is enumerated, p = min(1, 2 min(P(W+ <= w), P(W+ >= w))). With more, it is the
/// normal approximation with the tie correction of the variance and a continuity correction of
/// 0.5. No nonzero difference gives p = 1. Throws std::invalid_argument when the sizes differ or
/// there is no pair, or for an `exact_max` above 200.
PairedTest WilcoxonSignedRank(std::span<const double> a, std::span<const double> b,
                              std::size_t exact_max = 30);

}  // namespace naoxcs::experiment
