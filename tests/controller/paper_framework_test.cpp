#include "client/controller/paper_framework.hpp"

#include <gtest/gtest.h>

namespace naoxcs::controller {
namespace {

TrialSummary Explore() {
  return {TrialKind::kExplore, false, "", 20};
}
TrialSummary Goal(std::uint32_t steps, std::string goal = "000010000") {
  return {TrialKind::kExploit, true, std::move(goal), steps};
}
TrialSummary Fail(std::uint32_t steps) {
  return {TrialKind::kExploit, false, "", steps};
}

TEST(PaperFrameworkTest, AlternatesWhileLearning) {
  PaperFramework framework;
  EXPECT_EQ(framework.state(), FrameworkState::kLearning);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExplore);
  framework.OnTrialEnd(Explore());
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExploit);
  const FrameworkDecision d = framework.OnTrialEnd(Fail(5));
  EXPECT_FALSE(d.request_change);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExplore);
  EXPECT_FALSE(framework.memory().valid);
}

TEST(PaperFrameworkTest, SuccessfulExploitEarnsAnExtraExploitAndIsRemembered) {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  const FrameworkDecision d = framework.OnTrialEnd(Goal(3));
  EXPECT_FALSE(d.request_change);
  EXPECT_EQ(framework.state(), FrameworkState::kLearning);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExploit);
  ASSERT_TRUE(framework.memory().valid);
  EXPECT_EQ(framework.memory().steps, 3u);
  EXPECT_EQ(framework.memory().goal_input, "000010000");
}

TEST(PaperFrameworkTest, RepeatedSequenceMeansLearnedAndAsksForChange) {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  framework.OnTrialEnd(Goal(2));
  const FrameworkDecision d = framework.OnTrialEnd(Goal(2));
  EXPECT_TRUE(d.request_change);
  EXPECT_TRUE(d.announce);
  EXPECT_EQ(framework.state(), FrameworkState::kLearned);
  framework.OnChangeRequested();
  EXPECT_EQ(framework.state(), FrameworkState::kWaitingForChange);
  // Exploration has stopped.
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExploit);
  framework.OnTrialEnd(Goal(2));
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExploit);
  EXPECT_EQ(framework.state(), FrameworkState::kWaitingForChange);
}

TEST(PaperFrameworkTest, DifferentStepsOrGoalDoNotCountAsHolding) {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  framework.OnTrialEnd(Goal(4));
  EXPECT_FALSE(framework.OnTrialEnd(Goal(2)).request_change);  // fewer steps: remembered anew
  EXPECT_EQ(framework.memory().steps, 2u);
  EXPECT_FALSE(framework.OnTrialEnd(Goal(2, "010010000")).request_change);  // other goal state
  EXPECT_TRUE(framework.OnTrialEnd(Goal(2, "010010000")).request_change);
}

TEST(PaperFrameworkTest, FailedExtraExploitReturnsToExploring) {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  framework.OnTrialEnd(Goal(2));
  framework.OnTrialEnd(Fail(20));
  EXPECT_EQ(framework.state(), FrameworkState::kLearning);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExplore);
  EXPECT_FALSE(framework.memory().valid);
  // A later single success is not enough again.
  framework.OnTrialEnd(Explore());
  EXPECT_FALSE(framework.OnTrialEnd(Goal(2)).request_change);
}

PaperFramework Learned() {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  framework.OnTrialEnd(Goal(2));
  framework.OnTrialEnd(Goal(2));
  framework.OnChangeRequested();
  return framework;
}

TEST(PaperFrameworkTest, OldSequenceStillReachingTheGoalAfterChangeMeansNoRelearning) {
  PaperFramework framework = Learned();
  EXPECT_FALSE(framework.OnEnvironmentChanged().start_relearning);
  EXPECT_EQ(framework.state(), FrameworkState::kVerifying);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExploit);
  const FrameworkDecision d = framework.OnTrialEnd(Goal(1));  // the paper's one step left
  EXPECT_FALSE(d.start_relearning);
  EXPECT_FALSE(d.request_change);
  EXPECT_EQ(framework.state(), FrameworkState::kWaitingForChange);
  EXPECT_EQ(framework.memory().steps, 1u);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExploit);
}

TEST(PaperFrameworkTest, OldSequenceFailingAfterChangeStartsRelearning) {
  PaperFramework framework = Learned();
  framework.OnEnvironmentChanged();
  const FrameworkDecision d = framework.OnTrialEnd(Fail(5));
  EXPECT_TRUE(d.start_relearning);
  EXPECT_EQ(framework.state(), FrameworkState::kRelearning);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExplore);
  EXPECT_FALSE(framework.memory().valid);
  // Relearning ends like learning: a success repeated by the extra exploit trial.
  framework.OnTrialEnd(Explore());
  framework.OnTrialEnd(Goal(3, "000010000"));
  EXPECT_TRUE(framework.OnTrialEnd(Goal(3, "000010000")).request_change);
  EXPECT_EQ(framework.state(), FrameworkState::kLearned);
}

TEST(PaperFrameworkTest, UnannouncedChangeDetectedByAFailedExploit) {
  PaperFramework framework = Learned();
  const FrameworkDecision d = framework.OnTrialEnd(Fail(5));
  EXPECT_TRUE(d.start_relearning);
  EXPECT_EQ(framework.state(), FrameworkState::kRelearning);
}

TEST(PaperFrameworkTest, ChangeWhileStillLearningKeepsLearning) {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  framework.OnEnvironmentChanged();
  EXPECT_EQ(framework.state(), FrameworkState::kLearning);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExploit);
}

}  // namespace
}  // namespace naoxcs::controller
