// The whole system as a user runs it: naoxcs-server with the simulator in its own process, and
// the learning controller in this one, talking over DDS (loopback only).
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>

#include "client/experiment/execute_run.hpp"
#include "client/link/dds_robot_link.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::experiment {
namespace {

using namespace std::chrono_literals;

class LearningOverDdsTest : public testing::ServerFixture {
 protected:
  void SetUp() override {
    server_ = StartServer({"--backend", "sim", "--log-level", "warn"});
    client::DdsLinkOptions options;
    options.connect_timeout = 30s;  // a sanitizer build on a busy machine starts slowly
    link_ = std::make_unique<client::DdsRobotLink>(options);
  }

  std::unique_ptr<testing::ChildProcess> server_;
  std::unique_ptr<client::DdsRobotLink> link_;
};

// Seeds 1..5, fixed; the issue asks that most of a fixed set of seeds learn the task.
constexpr std::uint32_t kSeeds = 5;

TEST_F(LearningOverDdsTest, TwoLeftIsLearnedWithinTwentyTrials) {
  PresetSpec preset = MakePreset("table2");
  std::erase_if(preset.conditions, [](const auto& c) { return c.name != "consistent-paper"; });
  std::uint32_t learned = 0;
  for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
    const RunResult run = ExecuteRun(preset, preset.conditions[0], seed,
                                     RunSeed(seed, preset.name, "consistent-paper", 1), *link_,
                                     vision::GridConfig{}, {});
    ASSERT_EQ(run.trials.size(), 22u);
    bool optimal = false;
    for (const TrialRow& row : run.trials) {
      // Before the change an exploit trial must find the goal in the optimal two steps.
      if (row.trials_since_change == 0 && row.record.kind == controller::TrialKind::kExploit &&
          row.record.outcome == controller::TrialOutcome::kGoal && row.record.steps == 2) {
        optimal = true;
      }
    }
    learned += optimal ? 1 : 0;
  }
  // "Most" of the seeds: at least 4 of 5.
  EXPECT_GE(learned, 4u) << "only " << learned << " of " << kSeeds << " seeds learned two-left";
}

TEST_F(LearningOverDdsTest, ThreeRightIsRelearnedAfterTheChange) {
  PresetSpec preset = MakePreset("relearn");
  std::erase_if(preset.conditions, [](const auto& c) { return c.name != "beta-0.8-0.2-0.2"; });
  preset.trials_after_change = 20;  // enough to relearn a 3-step task; keeps the test short
  preset.test_trials = 0;
  std::uint32_t relearned = 0;
  constexpr std::uint32_t kRelearnSeeds = 3;
  for (std::uint32_t seed = 1; seed <= kRelearnSeeds; ++seed) {
    const RunResult run = ExecuteRun(preset, preset.conditions[0], seed,
                                     RunSeed(seed, preset.name, "beta-0.8-0.2-0.2", 1), *link_,
                                     vision::GridConfig{}, {});
    ASSERT_GE(run.change_after_trial, 0) << "seed " << seed << ": no environment change";
    bool reached = false;
    for (const TrialRow& row : run.trials) {
      if (row.trials_since_change > 0 && row.record.kind != controller::TrialKind::kExplore &&
          row.record.outcome == controller::TrialOutcome::kGoal) {
        reached = true;
      }
    }
    relearned += reached ? 1 : 0;
  }
  // Most of the seeds (2 of 3) find the new goal again with a greedy trial within the run.
  EXPECT_GE(relearned, 2u) << "only " << relearned << " of " << kRelearnSeeds
                           << " seeds relearned three-right";
  // The server was told every change and counted no malformed traffic.
  const auto status = link_->LatestStatus();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->malformed_messages, 0u);
  EXPECT_EQ(status->commands_rejected, 0u);
}

}  // namespace
}  // namespace naoxcs::experiment
