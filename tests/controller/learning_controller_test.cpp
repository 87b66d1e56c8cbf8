#include "client/controller/learning_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "client/controller/paper_framework.hpp"
#include "client/link/forwarding_robot_link.hpp"
#include "client/xcs/parameters.hpp"
#include "tests/controller/grid_world_link.hpp"

namespace naoxcs::controller {
namespace {

using testing::GridWorldLink;

// The target shows in a side cell up to three steps away, about as wide as a NAO camera cell.
constexpr int kViewSteps = 3;

vision::GridConfig TestGrid() {
  vision::GridConfig grid;
  grid.scale_with_resolution = false;
  grid.min_pixels_per_cell = 20;
  return grid;
}

ControllerConfig PaperConsistent() {
  ControllerConfig config;
  config.strategy = ExploreStrategy::kConsistent;
  config.framework = FrameworkKind::kPaper;
  config.relearning_rates = {0.8, 0.2, 0.2};
  return config;
}

xcs::Xcs Empty(std::uint64_t seed) {
  return xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, seed);
}

// Runs trials until the controller reaches `state` or `limit` trials; returns the trials run.
std::vector<TrialResult> RunUntil(LearningController& controller, FrameworkState state, int limit) {
  std::vector<TrialResult> trials;
  while (controller.state() != state && static_cast<int>(trials.size()) < limit) {
    trials.push_back(controller.RunTrial());
  }
  return trials;
}

// The framework's trial kinds: explore/exploit alternate, a successful exploit earns another.
TEST(LearningControllerTest, PaperFrameworkSchedulesExtraExploitAfterSuccess) {
  GridWorldLink link(2, 0, kViewSteps);
  ControllerConfig config = PaperConsistent();
  config.learned_rule = LearnedRule::kRepeatedExploit;
  LearningController controller(link, Empty(1), TestGrid(), config, 1);
  const std::vector<TrialResult> trials =
      RunUntil(controller, FrameworkState::kWaitingForChange, 60);
  ASSERT_EQ(controller.state(), FrameworkState::kWaitingForChange)
      << "the two-left task was not learned in 60 trials";
  EXPECT_EQ(trials.front().record.kind, TrialKind::kExplore);
  for (std::size_t i = 1; i < trials.size(); ++i) {
    const TrialRecord& prev = trials[i - 1].record;
    const TrialKind expected = prev.kind == TrialKind::kExplore      ? TrialKind::kExploit
                               : prev.outcome == TrialOutcome::kGoal ? TrialKind::kExploit
                                                                     : TrialKind::kExplore;
    EXPECT_EQ(trials[i].record.kind, expected) << "trial " << i + 1;
  }
  // Learned means the last two exploit trials reached the same goal in the same steps.
  const TrialRecord& last = trials.back().record;
  const TrialRecord& before = trials[trials.size() - 2].record;
  EXPECT_EQ(last.outcome, TrialOutcome::kGoal);
  EXPECT_EQ(before.outcome, TrialOutcome::kGoal);
  EXPECT_EQ(last.steps, before.steps);
  // Without a change handler the request is only said.
  ASSERT_EQ(link.said.size(), 1u);
  EXPECT_EQ(link.said[0], PaperConsistent().change_request_text);
  EXPECT_EQ(controller.changes_requested(), 1u);
  EXPECT_EQ(controller.changes_made(), 0u);
  // No more exploration.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(controller.RunTrial().record.kind, TrialKind::kExploit);
}

// The default rule: learned at the first exploit trial that reaches the goal without a guess;
// every earlier exploit trial that reached it guessed somewhere, and explore/exploit alternate.
TEST(LearningControllerTest, OneExploitTrialWithoutAGuessIsLearned) {
  int guessed_successes = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    GridWorldLink link(2, 0, kViewSteps);
    LearningController controller(link, Empty(seed), TestGrid(), PaperConsistent(), seed);
    const std::vector<TrialResult> trials =
        RunUntil(controller, FrameworkState::kWaitingForChange, 60);
    ASSERT_EQ(controller.state(), FrameworkState::kWaitingForChange)
        << "the two-left task was not learned in 60 trials";
    const auto guessed = [](const TrialResult& t) {
      for (const StepRecord& s : t.steps) {
        if (IsGuess(s.choice)) return true;
      }
      return false;
    };
    for (std::size_t i = 0; i < trials.size(); ++i) {
      const TrialRecord& r = trials[i].record;
      EXPECT_EQ(r.kind, i % 2 == 0 ? TrialKind::kExplore : TrialKind::kExploit)
          << "trial " << i + 1;
      if (i + 1 < trials.size() && r.kind == TrialKind::kExploit &&
          r.outcome == TrialOutcome::kGoal) {
        EXPECT_TRUE(guessed(trials[i])) << "trial " << i + 1 << " reached the goal without a guess";
        ++guessed_successes;
      }
    }
    const TrialResult& last = trials.back();
    EXPECT_EQ(last.record.kind, TrialKind::kExploit);
    EXPECT_EQ(last.record.outcome, TrialOutcome::kGoal);
    EXPECT_FALSE(guessed(last));
    EXPECT_EQ(link.said.size(), 1u);
  }
  // How often a guess reached the goal first varies with the seeds (none on these five); the
  // refusal itself is PaperFrameworkTest.AGoalReachedByAGuessIsNotLearned.
  std::cout << guessed_successes << " exploit trials reached the goal by a guess first\n";
}

// The check after the change compares the steps as well: the old two-left sequence still
// reaches the target after the body turns it one step farther left, but in three steps, not two.
TEST(LearningControllerTest, OldSequenceNeedingMoreStepsAfterTheChangeIsRelearned) {
  GridWorldLink link(2, 0, kViewSteps);
  LearningController controller(link, Empty(4), TestGrid(), PaperConsistent(), 4);
  controller.set_change_handler([&]() {
    msg::EnvironmentChange change;
    change.kind = msg::EnvironmentChangeKind::kRotateBody;
    change.yaw_rad = -0.1;  // the target is now three steps left
    link.RequestEnvironmentChange(change, std::chrono::milliseconds(100));
    return true;
  });
  RunUntil(controller, FrameworkState::kVerifying, 60);
  ASSERT_EQ(controller.state(), FrameworkState::kVerifying);
  ASSERT_EQ(dynamic_cast<const PaperFramework&>(controller.framework()).memory().steps, 2u);
  const TrialResult verify = controller.RunTrial();
  ASSERT_EQ(verify.record.outcome, TrialOutcome::kGoal)
      << "the scenario needs the old sequence to reach the moved target";
  EXPECT_EQ(verify.record.steps, 3u);
  EXPECT_EQ(controller.state(), FrameworkState::kRelearning);
  EXPECT_EQ(controller.learning_rates(), (LearningRates{0.8, 0.2, 0.2}));
}

// A change forced before the robot learned (an experiment's trial limit) switches on the
// relearning rates too.
TEST(LearningControllerTest, ForcedChangeBeforeLearningUsesTheRelearningRates) {
  GridWorldLink link(2, -2, kViewSteps);
  LearningController controller(link, Empty(5), TestGrid(), PaperConsistent(), 5);
  controller.RunTrial();
  ASSERT_EQ(controller.state(), FrameworkState::kLearning);
  controller.NotifyEnvironmentChanged();
  EXPECT_EQ(controller.state(), FrameworkState::kRelearning);
  EXPECT_EQ(controller.learning_rates(), (LearningRates{0.8, 0.2, 0.2}));
  EXPECT_EQ(controller.RunTrial().record.kind, TrialKind::kExplore);
}

TEST(LearningControllerTest, ChangeTheOldSequenceStillSolvesIsNotRelearned) {
  GridWorldLink link(2, 0, kViewSteps);
  LearningController controller(link, Empty(2), TestGrid(), PaperConsistent(), 2);
  int handler_calls = 0;
  controller.set_change_handler([&]() {
    ++handler_calls;
    msg::EnvironmentChange change;
    change.kind = msg::EnvironmentChangeKind::kRotateBody;
    change.yaw_rad = 0.1;  // the target is now one step left
    link.RequestEnvironmentChange(change, std::chrono::milliseconds(100));
    return true;
  });
  RunUntil(controller, FrameworkState::kVerifying, 60);
  ASSERT_EQ(controller.state(), FrameworkState::kVerifying);
  EXPECT_EQ(handler_calls, 1);
  const TrialResult verify = controller.RunTrial();
  EXPECT_TRUE(verify.record.environment_changed);
  EXPECT_EQ(verify.record.state, FrameworkState::kVerifying);
  EXPECT_EQ(verify.record.kind, TrialKind::kExploit);
  EXPECT_EQ(verify.record.outcome, TrialOutcome::kGoal);
  EXPECT_EQ(verify.record.steps, 1u);
  EXPECT_EQ(controller.state(), FrameworkState::kWaitingForChange);
  EXPECT_EQ(controller.learning_rates(), (LearningRates{0.2, 0.2, 0.2}));
  EXPECT_EQ(controller.RunTrial().record.kind, TrialKind::kExploit);
}

TEST(LearningControllerTest, ChangeTheOldSequenceFailsIsRelearnedWithRelearningRates) {
  GridWorldLink link(2, -2, kViewSteps);  // two up, two left
  LearningController controller(link, Empty(3), TestGrid(), PaperConsistent(), 3);
  bool changed = false;
  controller.set_change_handler([&]() {
    if (changed) return false;
    msg::EnvironmentChange change;
    change.kind = msg::EnvironmentChangeKind::kScenario;
    change.scenario = "three-right";
    link.RequestEnvironmentChange(change, std::chrono::milliseconds(100));
    changed = true;
    return true;
  });
  RunUntil(controller, FrameworkState::kVerifying, 120);
  ASSERT_EQ(controller.state(), FrameworkState::kVerifying)
      << "two-up-two-left was not learned in 120 trials";
  const TrialResult verify = controller.RunTrial();
  EXPECT_NE(verify.record.outcome, TrialOutcome::kGoal);
  EXPECT_EQ(controller.state(), FrameworkState::kRelearning);
  EXPECT_EQ(controller.learning_rates(), (LearningRates{0.8, 0.2, 0.2}));
  EXPECT_EQ(controller.RunTrial().record.kind, TrialKind::kExplore);
  // Relearning ends like learning did: the robot asks again (and nobody changes anything).
  RunUntil(controller, FrameworkState::kWaitingForChange, 150);
  EXPECT_EQ(controller.state(), FrameworkState::kWaitingForChange)
      << "three-right was not relearned in 150 trials";
  EXPECT_EQ(link.said.size(), 2u);
  EXPECT_EQ(controller.changes_made(), 1u);
  const TrialResult exploit = controller.RunTrial();
  EXPECT_EQ(exploit.record.outcome, TrialOutcome::kGoal);
  EXPECT_EQ(exploit.record.steps, 3u);
}

TEST(LearningControllerTest, WilsonFrameworkAlternatesAndSwitchesRatesOnChange) {
  GridWorldLink link(2, 0, kViewSteps);
  ControllerConfig config = PaperConsistent();
  config.framework = FrameworkKind::kWilson;
  LearningController controller(link, Empty(4), TestGrid(), config, 4);
  int requests = 0;
  controller.set_change_handler([&]() {
    ++requests;
    return false;
  });
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(controller.RunTrial().record.kind,
              i % 2 == 0 ? TrialKind::kExplore : TrialKind::kExploit);
  }
  EXPECT_TRUE(link.said.empty());  // Wilson's framework does not speak
  EXPECT_LE(requests, 1);
  controller.NotifyEnvironmentChanged();
  EXPECT_EQ(controller.learning_rates(), (LearningRates{0.8, 0.2, 0.2}));
  EXPECT_TRUE(controller.RunTrial().record.environment_changed);
}

// The first moves of the next `count` explore trials (Wilson's framework alternates explore and
// exploit, so every second trial explores).
std::vector<int> ExploreStartMoves(LearningController& controller, int count) {
  std::vector<int> moves;
  while (static_cast<int>(moves.size()) < count) {
    const TrialResult trial = controller.RunTrial();
    if (trial.record.kind != TrialKind::kExplore) continue;
    if (trial.steps.empty()) {
      ADD_FAILURE() << "explore trial " << trial.record.trial << " made no step";
      return moves;
    }
    moves.push_back(trial.steps.front().action);
  }
  return moves;
}

bool IsPermutationOfTheFourMoves(std::vector<int> moves) {
  std::sort(moves.begin(), moves.end());
  return moves == std::vector<int>{0, 1, 2, 3};
}

// ExploreStart::kFresh: from the same start view, every four consistent-action explore trials
// start with each of the four moves once, and a change of the environment starts the rounds
// afresh. The uniform default repeats a move within four trials in most seeds (a permutation
// comes up with probability 4!/4^4 = 0.09), which is what this tells apart.
TEST(LearningControllerTest, FreshExploreStartTriesEveryFirstMoveBeforeRepeatingOne) {
  ControllerConfig config = PaperConsistent();
  config.framework = FrameworkKind::kWilson;
  int uniform_permutations = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // The target out of view (5 steps right, 5 down), so the start view is the same empty one
    // in every trial and the explore trials run long.
    {
      GridWorldLink link(-5, 5, kViewSteps);
      config.explore_start = ExploreStart::kUniform;
      LearningController uniform(link, Empty(seed), TestGrid(), config, seed);
      if (IsPermutationOfTheFourMoves(ExploreStartMoves(uniform, 4))) ++uniform_permutations;
    }
    GridWorldLink link(-5, 5, kViewSteps);
    config.explore_start = ExploreStart::kFresh;
    LearningController controller(link, Empty(seed), TestGrid(), config, seed);
    EXPECT_TRUE(IsPermutationOfTheFourMoves(ExploreStartMoves(controller, 4)));
    // Half of a second round; the memory is part of a checkpoint taken there: going back
    // repeats the same two starts that complete the round.
    std::vector<int> round = ExploreStartMoves(controller, 2);
    const LearningController::Checkpoint checkpoint = controller.SaveCheckpoint();
    const std::vector<int> rest = ExploreStartMoves(controller, 2);
    round.insert(round.end(), rest.begin(), rest.end());
    EXPECT_TRUE(IsPermutationOfTheFourMoves(round));
    controller.RestoreCheckpoint(checkpoint);
    controller.ResumeOnRobot();
    EXPECT_EQ(ExploreStartMoves(controller, 2), rest);
    // One start of a third round, then a change: the round restarts with all four moves.
    ExploreStartMoves(controller, 1);
    controller.NotifyEnvironmentChanged();
    EXPECT_TRUE(IsPermutationOfTheFourMoves(ExploreStartMoves(controller, 4)));
  }
  EXPECT_LE(uniform_permutations, 2) << "the uniform start should repeat a move in most seeds";
}

TEST(LearningControllerTest, RejectsAnXcsOfTheWrongShape) {
  GridWorldLink link(2, 0, kViewSteps);
  EXPECT_THROW(LearningController(link, xcs::Xcs(xcs::Preset("nao-paper"), 6, 4, 1), TestGrid(),
                                  PaperConsistent(), 1),
               std::invalid_argument);
  ControllerConfig bad = PaperConsistent();
  bad.relearning_rates.prediction = 1.5;
  EXPECT_THROW(LearningController(link, Empty(1), TestGrid(), bad, 1), std::invalid_argument);
}

// A trial redone from a checkpoint is the trial run from it the first time: the same moves, the
// same outcome and robot times, and the same state afterwards, even on a new robot whose head
// starts at (0, 0) and whose clock starts at 0 (a restarted server).
TEST(LearningControllerTest, TrialRedoneFromACheckpointEqualsTheFirstOne) {
  const auto same = [](const TrialResult& a, const TrialResult& b) {
    EXPECT_EQ(a.record.trial, b.record.trial);
    EXPECT_EQ(a.record.kind, b.record.kind);
    EXPECT_EQ(a.record.outcome, b.record.outcome);
    EXPECT_EQ(a.record.steps, b.record.steps);
    EXPECT_EQ(a.record.payoff, b.record.payoff);
    EXPECT_EQ(a.record.robot_seconds, b.record.robot_seconds);
    EXPECT_EQ(a.record.reset_seconds, b.record.reset_seconds);
    EXPECT_EQ(a.record.macro_population, b.record.macro_population);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
      EXPECT_EQ(a.steps[i].input, b.steps[i].input) << "step " << i + 1;
      EXPECT_EQ(a.steps[i].action, b.steps[i].action) << "step " << i + 1;
      EXPECT_EQ(a.steps[i].choice, b.steps[i].choice) << "step " << i + 1;
      EXPECT_EQ(a.steps[i].predicted, b.steps[i].predicted) << "step " << i + 1;
    }
  };
  GridWorldLink first(2, -2, kViewSteps);
  client::ForwardingRobotLink robot(first);
  LearningController controller(robot, Empty(6), TestGrid(), PaperConsistent(), 6);
  for (int i = 0; i < 7; ++i) controller.RunTrial();
  const LearningController::Checkpoint checkpoint = controller.SaveCheckpoint();
  ASSERT_NE(checkpoint.last_end.stamp_ns, 0);
  ASSERT_TRUE(first.pose().yaw_rad != 0.0 || first.pose().pitch_rad != 0.0)
      << "seed 6's 7th trial ends at (0, 0), which would not test the move back: pick another";
  const TrialResult eighth = controller.RunTrial();
  const TrialResult ninth = controller.RunTrial();
  const std::int64_t time_step = controller.xcs().time_step();

  // Broken off in its third step: the robot is left where that step took it.
  controller.BeginTrial();
  controller.StepTrial();
  controller.StepTrial();
  EXPECT_THROW(controller.SaveCheckpoint(), std::logic_error);

  for (const bool restarted : {false, true}) {
    SCOPED_TRACE(restarted ? "a restarted robot" : "the same robot");
    GridWorldLink fresh(2, -2, kViewSteps);
    if (restarted) robot.Rebind(fresh);
    controller.RestoreCheckpoint(checkpoint);
    EXPECT_FALSE(controller.trial_open());
    EXPECT_EQ(controller.trials_run(), 7u);
    controller.ResumeOnRobot();
    same(controller.RunTrial(), eighth);
    same(controller.RunTrial(), ninth);
    EXPECT_EQ(controller.xcs().time_step(), time_step);
    if (restarted) robot.Rebind(first);
  }
}

}  // namespace
}  // namespace naoxcs::controller
