#include "client/console/plot_history.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoxcs::console {
namespace {

// Trial n: odd trials explore with n steps, even ones exploit with 1 step; payoff 10 n.
msg::LearningProgress Trial(std::uint32_t n) {
  msg::LearningProgress t;
  t.trial = n;
  t.exploit = n % 2 == 0;
  t.steps = t.exploit ? 1 : n;
  t.payoff = 10.0 * n;
  t.macro_population = n;
  t.micro_population = 2 * n;
  return t;
}

TEST(PlotHistoryTest, KeepsEveryTrialInFullWhileThereAreFewerThanTheRecentLimit) {
  PlotHistory h(5, 4);
  for (std::uint32_t n = 1; n <= 5; ++n) h.Add(Trial(n));
  EXPECT_TRUE(h.buckets().empty());
  ASSERT_EQ(h.recent().size(), 5u);
  EXPECT_EQ(h.recent().front().trial, 1u);
  EXPECT_EQ(h.recent().back(), Trial(5));
  EXPECT_EQ(h.total(), 5u);
}

TEST(PlotHistoryTest, OlderTrialsFoldIntoBucketsWithExploreAndExploitApart) {
  PlotHistory h(2, 4);
  for (std::uint32_t n = 1; n <= 6; ++n) h.Add(Trial(n));
  // Trials 1-4 are older than the newest two: one bucket each while the width is 1.
  ASSERT_EQ(h.buckets().size(), 4u);
  EXPECT_EQ(h.width(), 1u);
  ASSERT_EQ(h.recent().size(), 2u);
  EXPECT_EQ(h.recent().front().trial, 5u);
  // A fifth bucket would be one too many: pairs merge, the width doubles.
  h.Add(Trial(7));
  ASSERT_EQ(h.buckets().size(), 3u);
  EXPECT_EQ(h.width(), 2u);
  const PlotBucket& first = h.buckets()[0];
  EXPECT_EQ(first.first_trial, 1u);
  EXPECT_EQ(first.last_trial, 2u);
  EXPECT_EQ(first.trials, 2u);
  EXPECT_EQ(first.explore.count, 1u);
  EXPECT_DOUBLE_EQ(first.explore.steps_min, 1.0);
  EXPECT_EQ(first.exploit.count, 1u);
  EXPECT_DOUBLE_EQ(first.exploit.payoff_max, 20.0);
  EXPECT_EQ(first.macro_population, 2u) << "the population after the bucket's last trial";
  EXPECT_EQ(h.buckets()[2].first_trial, 5u);
  EXPECT_EQ(h.buckets()[2].trials, 1u) << "the last bucket fills up to the new width first";
}

TEST(PlotHistoryTest, StaysBoundedAndCoversEveryTrialHoweverManyArrive) {
  PlotHistory h(10, 8);
  const std::uint32_t total = 100000;
  double explore_steps = 0.0;
  std::uint32_t explore_count = 0;
  for (std::uint32_t n = 1; n <= total; ++n) {
    h.Add(Trial(n));
    ASSERT_LE(h.buckets().size(), 8u) << "after trial " << n;
    ASSERT_LE(h.recent().size(), 10u);
    if (n <= total - 10 && n % 2 == 1) {
      explore_steps += n;
      ++explore_count;
    }
  }
  EXPECT_GE(h.buckets().size(), 4u) << "merging halves the buckets, never fewer";
  // The buckets follow each other without gap or overlap, from trial 1 to the oldest recent one.
  std::uint32_t next = 1;
  std::uint64_t trials = 0, explore = 0, exploit = 0;
  double steps_sum = 0.0, steps_max = 0.0, steps_min = 1e300;
  for (const PlotBucket& b : h.buckets()) {
    EXPECT_EQ(b.first_trial, next);
    EXPECT_EQ(b.last_trial - b.first_trial + 1, b.trials);
    EXPECT_LE(b.trials, h.width());
    next = b.last_trial + 1;
    trials += b.trials;
    explore += b.explore.count;
    exploit += b.exploit.count;
    steps_sum += b.explore.steps_sum;
    steps_max = std::max(steps_max, b.explore.steps_max);
    steps_min = std::min(steps_min, b.explore.steps_min);
    EXPECT_DOUBLE_EQ(b.exploit.steps_min, 1.0);
    EXPECT_DOUBLE_EQ(b.exploit.steps_max, 1.0);
  }
  EXPECT_EQ(next, h.recent().front().trial);
  EXPECT_EQ(trials + h.recent().size(), total);
  EXPECT_EQ(explore, explore_count);
  EXPECT_EQ(explore + exploit, trials);
  EXPECT_DOUBLE_EQ(steps_sum, explore_steps);
  EXPECT_DOUBLE_EQ(steps_min, 1.0);
  EXPECT_DOUBLE_EQ(steps_max, total - 11.0) << "the last explore trial before the recent ten";
}

TEST(PlotHistoryTest, JsonHasMeansPerKindAndNullForAKindABucketLacks) {
  PlotHistory h(1, 4);
  for (std::uint32_t n : {1u, 3u, 4u}) h.Add(Trial(n));
  const nlohmann::json j = h.ToJson();
  EXPECT_EQ(j["trials"], 3);
  EXPECT_EQ(j["recent_limit"], 1);
  EXPECT_EQ(j["max_buckets"], 4);
  EXPECT_EQ(j["bucket_width"], 1);
  ASSERT_EQ(j["buckets"].size(), 2u);
  const nlohmann::json& b = j["buckets"][1];
  EXPECT_EQ(b["first_trial"], 3);
  EXPECT_EQ(b["explore"]["count"], 1);
  EXPECT_DOUBLE_EQ(b["explore"]["steps"]["mean"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(b["explore"]["payoff"]["max"].get<double>(), 30.0);
  EXPECT_EQ(b["exploit"]["count"], 0);
  EXPECT_TRUE(b["exploit"]["steps"].is_null());
  ASSERT_EQ(j["recent"].size(), 1u);
  EXPECT_EQ(j["recent"][0]["trial"], 4);
}

TEST(PlotHistoryTest, RefusesALimitItCannotKeep) {
  EXPECT_THROW(PlotHistory(0, 4), std::invalid_argument);
  EXPECT_THROW(PlotHistory(4, 1), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::console
