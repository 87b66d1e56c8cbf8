#include "client/experiment/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace naoxcs::experiment {
namespace {

// The differences d as the pair (a = d, b = 0).
PairedTest TestOf(const std::vector<double>& d, std::size_t exact_max = 30) {
  const std::vector<double> zero(d.size(), 0.0);
  return WilcoxonSignedRank(d, zero, exact_max);
}

// The two-sided p-value by brute force: every one of the 2^n sign patterns of the nonzero |d|'s,
// ranked here by counting (rank = #smaller + (#equal + 1) / 2, the average rank of a tie group).
double BruteForceP(const std::vector<double>& d) {
  std::vector<double> nonzero;
  for (double x : d) {
    if (x != 0.0) nonzero.push_back(x);
  }
  const std::size_t n = nonzero.size();
  std::vector<double> rank(n);
  double observed = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double smaller = 0.0, equal = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (std::abs(nonzero[j]) < std::abs(nonzero[i])) smaller += 1.0;
      if (std::abs(nonzero[j]) == std::abs(nonzero[i])) equal += 1.0;
    }
    rank[i] = smaller + (equal + 1.0) / 2.0;
    if (nonzero[i] > 0.0) observed += rank[i];
  }
  double below = 0.0, above = 0.0;
  const std::uint64_t patterns = std::uint64_t{1} << n;
  for (std::uint64_t mask = 0; mask < patterns; ++mask) {
    double w = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (mask >> i & 1U) w += rank[i];
    }
    if (w <= observed) below += 1.0;
    if (w >= observed) above += 1.0;
  }
  return std::min(1.0, 2.0 * std::min(below, above) / static_cast<double>(patterns));
}

TEST(WilcoxonTest, FiveAllPositiveDifferencesGiveTwoOverThirtyTwo) {
  // W+ = 1 + 2 + 3 + 4 + 5 = 15, the largest of the 32 equally likely sign patterns, so the
  // one-sided tail is 1/32 and the two-sided p is 2/32.
  const std::vector<double> a = {10.0, 12.0, 13.0, 15.0, 16.0};
  const std::vector<double> b = {9.0, 10.0, 10.0, 11.0, 11.0};
  const PairedTest t = WilcoxonSignedRank(a, b);
  EXPECT_EQ(t.n, 5u);
  EXPECT_EQ(t.nonzero, 5u);
  EXPECT_DOUBLE_EQ(t.statistic, 15.0);
  EXPECT_DOUBLE_EQ(t.expected_statistic, 7.5);
  EXPECT_DOUBLE_EQ(t.p_value, 2.0 / 32.0);
  EXPECT_TRUE(t.exact);
  EXPECT_DOUBLE_EQ(t.mean_difference, 3.0);
  EXPECT_DOUBLE_EQ(t.median_difference, 3.0);
  EXPECT_DOUBLE_EQ(t.difference.mean, 3.0);
  EXPECT_EQ(t.difference.n, 5u);
  // The reversed pairs: W+ = 0, the same two-sided p.
  const PairedTest r = WilcoxonSignedRank(b, a);
  EXPECT_DOUBLE_EQ(r.statistic, 0.0);
  EXPECT_DOUBLE_EQ(r.p_value, 2.0 / 32.0);
}

TEST(WilcoxonTest, ZeroDifferencesAreDropped) {
  const PairedTest t = TestOf({0.0, 1.0, 0.0, 2.0, 3.0, 4.0, 5.0});
  EXPECT_EQ(t.n, 7u);
  EXPECT_EQ(t.nonzero, 5u);
  EXPECT_DOUBLE_EQ(t.statistic, 15.0);
  EXPECT_DOUBLE_EQ(t.p_value, 2.0 / 32.0);
  EXPECT_DOUBLE_EQ(t.mean_difference, 15.0 / 7.0);  // zeros count in the mean and median
  EXPECT_DOUBLE_EQ(t.median_difference, 2.0);
}

TEST(WilcoxonTest, HandEnumeratedTies) {
  // d = 1, 1, 2, -3: ranks 1.5, 1.5, 3, 4 and W+ = 1.5 + 1.5 + 3 = 6. The 16 subset sums of the
  // ranks: 0, 1.5, 1.5, 3, 3, 4, 4.5, 4.5, 5.5, 5.5, 6, 7, 7, 8.5, 8.5, 10. Six are >= 6 and
  // eleven <= 6, so p = 2 * 6 / 16 = 0.75.
  const PairedTest t = TestOf({1.0, 1.0, 2.0, -3.0});
  EXPECT_EQ(t.nonzero, 4u);
  EXPECT_DOUBLE_EQ(t.statistic, 6.0);
  EXPECT_DOUBLE_EQ(t.p_value, 0.75);
  EXPECT_TRUE(t.exact);
  // d = 2, 2, 2, 2, 2, 2: one tie group of six, ranks 3.5 each, W+ = 21 = the largest sum, which
  // only the all-positive pattern reaches: p = 2 / 64.
  const PairedTest all_tied = TestOf({2.0, 2.0, 2.0, 2.0, 2.0, 2.0});
  EXPECT_DOUBLE_EQ(all_tied.statistic, 21.0);
  EXPECT_DOUBLE_EQ(all_tied.p_value, 2.0 / 64.0);
}

TEST(WilcoxonTest, ExactPMatchesBruteForceWithTiesAndZeros) {
  // Small integers give many ties and some zeros.
  std::mt19937_64 engine(42);
  for (int sample = 0; sample < 200; ++sample) {
    const std::size_t n = 1 + engine() % 14;
    std::vector<double> d(n);
    const bool shifted = sample % 2 == 0;
    for (double& x : d) x = static_cast<double>(engine() % 7) - (shifted ? 2.0 : 3.0);
    const PairedTest t = TestOf(d);
    EXPECT_NEAR(t.p_value, BruteForceP(d), 1e-12) << "sample " << sample;
    EXPECT_TRUE(t.exact);
  }
}

TEST(WilcoxonTest, SymmetricDifferencesGiveOne) {
  // W+ = 1.5 + 3.5 + 5.5 = 10.5, the middle of the distribution (half of 21).
  const PairedTest t = TestOf({-3.0, -2.0, -1.0, 1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(t.statistic, 10.5);
  EXPECT_DOUBLE_EQ(t.p_value, 1.0);
  EXPECT_DOUBLE_EQ(TestOf({-4.0, -2.5, 2.5, 4.0, 1.0, -1.0, 7.0, -7.0}, 0).p_value, 1.0);
}

TEST(WilcoxonTest, NoNonzeroDifferenceGivesOne) {
  const std::vector<double> a = {1.0, 2.0, 3.0};
  const PairedTest t = WilcoxonSignedRank(a, a);
  EXPECT_EQ(t.nonzero, 0u);
  EXPECT_DOUBLE_EQ(t.p_value, 1.0);
  EXPECT_DOUBLE_EQ(t.difference.low, 0.0);
  EXPECT_DOUBLE_EQ(t.difference.high, 0.0);
}

TEST(WilcoxonTest, NormalApproximationAgreesWithExactAtThirtyWithoutTies) {
  // |d| = 1..30 (no ties) with signs chosen so that W+ ranges from the middle to the far tail.
  // Enumerating every W+ at n = 30 puts the continuity-corrected normal p within 0.0055 of the
  // exact one (largest near p = 0.45); 0.01 leaves room for that and nothing more.
  std::mt19937_64 engine(7);
  int far = 0;
  for (int sample = 0; sample < 60; ++sample) {
    std::vector<double> d(30);
    const std::uint64_t negative_share = 2 + sample % 9;  // 1 in 2 .. 1 in 10 negative
    for (std::size_t i = 0; i < d.size(); ++i) {
      d[i] = static_cast<double>(i + 1) * (engine() % negative_share == 0 ? -1.0 : 1.0);
    }
    const PairedTest exact = TestOf(d, 30);
    const PairedTest normal = TestOf(d, 0);
    ASSERT_TRUE(exact.exact);
    ASSERT_FALSE(normal.exact);
    EXPECT_DOUBLE_EQ(exact.statistic, normal.statistic);
    EXPECT_NEAR(exact.p_value, normal.p_value, 0.01) << "W+ = " << exact.statistic;
    if (exact.p_value < 0.05) ++far;
  }
  EXPECT_GT(far, 10);  // the comparison did reach the region where verdicts change
}

TEST(WilcoxonTest, NormalApproximationCorrectsForTies) {
  // 40 differences of +-1: one tie group of 40, rank 20.5 each, so W+ = 20.5 K with K the number
  // of positive signs, K ~ Binomial(40, 1/2) without a difference: variance 20.5^2 * 40 / 4.
  std::vector<double> d(40, -1.0);
  for (std::size_t i = 0; i < 28; ++i) d[i] = 1.0;  // K = 28
  const PairedTest t = TestOf(d);
  EXPECT_FALSE(t.exact);  // 40 > 30
  EXPECT_DOUBLE_EQ(t.statistic, 20.5 * 28.0);
  const double sd = 20.5 * std::sqrt(10.0);
  const double z = (std::abs(20.5 * 28.0 - 20.5 * 20.0) - 0.5) / sd;
  EXPECT_NEAR(t.p_value, std::erfc(z / std::sqrt(2.0)), 1e-12);
}

TEST(WilcoxonTest, RefusesMismatchedOrEmptyInput) {
  const std::vector<double> two = {1.0, 2.0}, three = {1.0, 2.0, 3.0}, none;
  EXPECT_THROW(WilcoxonSignedRank(two, three), std::invalid_argument);
  EXPECT_THROW(WilcoxonSignedRank(none, none), std::invalid_argument);
  EXPECT_THROW(WilcoxonSignedRank(two, two, 201), std::invalid_argument);
}

// The standard normal quantile, by bisection on its distribution function.
double NormalQuantile(double p) {
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(BootstrapTest, ConstantSampleHasZeroWidth) {
  const std::vector<double> values(12, 2.5);
  const Interval i = BootstrapMean(values);
  EXPECT_DOUBLE_EQ(i.mean, 2.5);
  EXPECT_EQ(i.low, i.high);
  EXPECT_DOUBLE_EQ(i.low, 2.5);
  EXPECT_EQ(i.n, 12u);
}

TEST(BootstrapTest, OneValueIsItsOwnInterval) {
  const std::vector<double> one = {4.25};
  const Interval i = BootstrapMean(one);
  EXPECT_EQ(i.mean, 4.25);
  EXPECT_EQ(i.low, 4.25);
  EXPECT_EQ(i.high, 4.25);
  EXPECT_EQ(i.n, 1u);
}

TEST(BootstrapTest, NormalSampleIntervalHasTheTextbookWidth) {
  // 30 evenly spaced normal quantiles: a fixed sample shaped like N(0, 1) draws, mean 0.
  std::vector<double> values;
  for (int i = 1; i <= 30; ++i) values.push_back(NormalQuantile((i - 0.5) / 30.0));
  double sum = 0.0, squares = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / 30.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  // The bootstrap resamples the sample itself, so its mean's spread is the plug-in sd / sqrt(n).
  const double sd = std::sqrt(squares / 30.0);
  const double expected_width = 2.0 * 1.96 * sd / std::sqrt(30.0);
  const Interval i = BootstrapMean(values);
  EXPECT_NEAR(i.mean, 0.0, 1e-12);
  EXPECT_LT(i.low, mean);
  EXPECT_GT(i.high, mean);
  // 5%: the 2.5% and 97.5% quantiles of 10000 resampled means each carry a Monte Carlo standard
  // error of about 1.4% of the half-width (sqrt(0.025 * 0.975 / 10000) over the density there),
  // and the resampled means of 30 values are close to, not exactly, normal.
  EXPECT_NEAR(i.high - i.low, expected_width, 0.05 * expected_width);
  EXPECT_NEAR(0.5 * (i.low + i.high), mean, 0.05 * expected_width);  // symmetric sample
  // A 90% interval is narrower, by about 1.645 / 1.96.
  const Interval ninety = BootstrapMean(values, 0.90);
  EXPECT_NEAR((ninety.high - ninety.low) / (i.high - i.low), 1.645 / 1.96, 0.05);
}

TEST(BootstrapTest, SameSeedSameInterval) {
  const std::vector<double> values = {3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0, 3.0};
  const Interval a = BootstrapMean(values, 0.95, 10000, 11);
  const Interval b = BootstrapMean(values, 0.95, 10000, 11);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  const Interval other = BootstrapMean(values, 0.95, 2000, 12);
  EXPECT_TRUE(other.low != a.low || other.high != a.high);
  EXPECT_DOUBLE_EQ(a.mean, 3.9);
}

TEST(BootstrapTest, ResamplingIsTheDocumentedOne) {
  // Computed outside this code base from the documented procedure alone: std::mt19937_64 as the
  // standard defines it (checked by its 10000th output, 9981545732273789042), indices by
  // rejecting outputs below 2^64 mod n and taking x mod n, means summed in draw order, and the
  // quantiles interpolated between order statistics. Another index formula or quantile rule would
  // move these values (the rejection itself almost never fires at n = 10: 6 of 2^64 outputs); the
  // tolerance only allows for contracted multiply-adds.
  std::vector<double> values;
  for (int i = 1; i <= 10; ++i) values.push_back(std::sqrt(static_cast<double>(i)));
  const Interval i = BootstrapMean(values, 0.95, 1000, 11);
  EXPECT_NEAR(i.low, 1.8029606802199216, 1e-12);
  EXPECT_NEAR(i.high, 2.635724730996571, 1e-12);
  const Interval j = BootstrapMean(values, 0.95, 1000, 12);
  EXPECT_NEAR(j.low, 1.8159251855199789, 1e-12);
  EXPECT_NEAR(j.high, 2.6460365695403261, 1e-12);
}

TEST(BootstrapTest, RefusesBadArguments) {
  const std::vector<double> none, some = {1.0, 2.0};
  EXPECT_THROW(BootstrapMean(none), std::invalid_argument);
  EXPECT_THROW(BootstrapMean(some, 0.0), std::invalid_argument);
  EXPECT_THROW(BootstrapMean(some, 1.0), std::invalid_argument);
  EXPECT_THROW(BootstrapMean(some, 0.95, 0), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::experiment
