#include "client/controller/paper_framework.hpp"

#include <gtest/gtest.h>

namespace naoxcs::controller {
namespace {

TrialSummary Explore() {
  return {TrialKind::kExplore, false, "", 20};
}
TrialSummary Goal(std::uint32_t steps, std::string goal = "000010000") {
  return {TrialKind::kExploit, true, std::move(goal), steps, false};
}
// An exploit trial that reached the goal, but through a tie broken at random on its way.
TrialSummary GuessedGoal(std::uint32_t steps) {
  return {TrialKind::kExploit, true, "000010000", steps, true};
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
  PaperFramework framework(LearnedRule::kRepeatedExploit);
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
  PaperFramework framework(LearnedRule::kRepeatedExploit);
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
  PaperFramework framework(LearnedRule::kRepeatedExploit);
  framework.OnTrialEnd(Explore());
  framework.OnTrialEnd(Goal(4));
  EXPECT_FALSE(framework.OnTrialEnd(Goal(2)).request_change);  // fewer steps: remembered anew
  EXPECT_EQ(framework.memory().steps, 2u);
  EXPECT_FALSE(framework.OnTrialEnd(Goal(2, "010010000")).request_change);  // other goal state
  EXPECT_TRUE(framework.OnTrialEnd(Goal(2, "010010000")).request_change);
}

TEST(PaperFrameworkTest, FailedExtraExploitReturnsToExploring) {
  PaperFramework framework(LearnedRule::kRepeatedExploit);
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

// The default rule: one exploit trial without a guess on its path.
TEST(PaperFrameworkTest, OneExploitWithoutAGuessIsLearned) {
  PaperFramework framework;
  EXPECT_EQ(framework.rule(), LearnedRule::kOneExploit);
  framework.OnTrialEnd(Explore());
  const FrameworkDecision d = framework.OnTrialEnd(Goal(3));
  EXPECT_TRUE(d.request_change);
  EXPECT_TRUE(d.announce);
  EXPECT_EQ(framework.state(), FrameworkState::kLearned);
  ASSERT_TRUE(framework.memory().valid);
  EXPECT_EQ(framework.memory().steps, 3u);
  EXPECT_EQ(framework.memory().goal_input, "000010000");
}

TEST(PaperFrameworkTest, AGoalReachedByAGuessIsNotLearned) {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  EXPECT_FALSE(framework.OnTrialEnd(GuessedGoal(3)).request_change);
  EXPECT_EQ(framework.state(), FrameworkState::kLearning);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExplore);  // no extra exploit trial either
  EXPECT_FALSE(framework.memory().valid);
  // Nor is the repeat of a guess.
  framework.OnTrialEnd(Explore());
  EXPECT_FALSE(framework.OnTrialEnd(GuessedGoal(3)).request_change);
  framework.OnTrialEnd(Explore());
  EXPECT_TRUE(framework.OnTrialEnd(Goal(2)).request_change);
}

// Learned under `rule` on a 2-step sequence, with the change asked for.
PaperFramework Learned(LearnedRule rule = LearnedRule::kOneExploit) {
  PaperFramework framework(rule);
  framework.OnTrialEnd(Explore());
  framework.OnTrialEnd(Goal(2));
  if (rule == LearnedRule::kRepeatedExploit) framework.OnTrialEnd(Goal(2));
  EXPECT_EQ(framework.state(), FrameworkState::kLearned);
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
  // Relearning ends like learning: one exploit trial without a guess.
  framework.OnTrialEnd(Explore());
  EXPECT_TRUE(framework.OnTrialEnd(Goal(3, "000010000")).request_change);
  EXPECT_EQ(framework.state(), FrameworkState::kLearned);
}

// The paper's memory holds the goal state and its step count; the old sequence passes the check
// after the change only by reaching that state in at most that many steps.
TEST(PaperFrameworkTest, CheckAfterChangeComparesTheGoalStateAndTheSteps) {
  for (const LearnedRule rule : {LearnedRule::kOneExploit, LearnedRule::kRepeatedExploit}) {
    SCOPED_TRACE(std::string(ToString(rule)));
    {
      PaperFramework framework = Learned(rule);
      framework.OnEnvironmentChanged();
      EXPECT_TRUE(framework.OnTrialEnd(Goal(3)).start_relearning) << "more steps than stored";
      EXPECT_EQ(framework.state(), FrameworkState::kRelearning);
    }
    {
      PaperFramework framework = Learned(rule);
      framework.OnEnvironmentChanged();
      EXPECT_TRUE(framework.OnTrialEnd(Goal(2, "010010000")).start_relearning)
          << "another goal state";
      EXPECT_EQ(framework.state(), FrameworkState::kRelearning);
    }
    {
      PaperFramework framework = Learned(rule);
      framework.OnEnvironmentChanged();
      EXPECT_FALSE(framework.OnTrialEnd(Goal(2)).start_relearning) << "the same steps";
      EXPECT_EQ(framework.state(), FrameworkState::kWaitingForChange);
    }
  }
}

TEST(PaperFrameworkTest, UnannouncedChangeDetectedByAFailedExploit) {
  PaperFramework framework = Learned();
  const FrameworkDecision d = framework.OnTrialEnd(Fail(5));
  EXPECT_TRUE(d.start_relearning);
  EXPECT_EQ(framework.state(), FrameworkState::kRelearning);
}

// A change forced before anything was learned has no sequence to check: relearning starts, with
// the relearning rates.
TEST(PaperFrameworkTest, ChangeWhileStillLearningStartsRelearning) {
  PaperFramework framework;
  framework.OnTrialEnd(Explore());
  const FrameworkDecision d = framework.OnEnvironmentChanged();
  EXPECT_TRUE(d.start_relearning);
  EXPECT_FALSE(d.request_change);
  EXPECT_EQ(framework.state(), FrameworkState::kRelearning);
  EXPECT_EQ(framework.NextTrial(), TrialKind::kExplore);
  // Relearning then ends as learning does.
  framework.OnTrialEnd(Explore());
  EXPECT_TRUE(framework.OnTrialEnd(Goal(2)).request_change);
}

}  // namespace
}  // namespace naoxcs::controller
