#include "client/controller/trial_runner.hpp"

#include <gtest/gtest.h>

#include "client/xcs/parameters.hpp"
#include "tests/controller/grid_world_link.hpp"

namespace naoxcs::controller {
namespace {

using testing::GridWorldLink;

constexpr int kUp = 0;
constexpr int kRight = 1;
constexpr int kLeft = 3;

vision::GridConfig TestGrid() {
  vision::GridConfig grid;
  grid.scale_with_resolution = false;
  grid.min_pixels_per_cell = 20;  // a painted cell holds 100 red pixels
  return grid;
}

// An XCS whose only classifier advocates `action` everywhere, so greedy trials are scripted.
xcs::Xcs Scripted(int action) {
  xcs::Xcs x(xcs::Preset("nao-paper"), 9, 4, 7);
  xcs::Population population(9);
  xcs::Classifier c;
  c.condition = xcs::Condition::FromString("#########");
  c.action = action;
  c.prediction = 500.0;
  c.fitness = 1.0;
  c.experience = 50;
  population.Add(c);
  x.RestorePopulation(std::move(population), 100);
  return x;
}

struct Fixture {
  Fixture(int target_yaw_steps, int target_pitch_steps, xcs::Xcs xcs_in, TrialConfig config = {})
      : link(target_yaw_steps, target_pitch_steps),
        environment(link, TestGrid(), config),
        xcs(std::move(xcs_in)),
        selector(11),
        runner(environment, xcs, selector) {}
  GridWorldLink link;
  RobotEnvironment environment;
  xcs::Xcs xcs;
  ActionSelector selector;
  TrialRunner runner;
};

TEST(TrialRunnerTest, GoalEndsTheTrialWithThePapersRewards) {
  Fixture f(2, 0, Scripted(kLeft));
  const TrialResult r = f.runner.Run(1, TrialKind::kExploit, ExploreStrategy::kUniform);
  EXPECT_EQ(r.record.outcome, TrialOutcome::kGoal);
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.record.steps, 2u);
  EXPECT_EQ(r.steps[0].input, "000000000");
  EXPECT_EQ(r.steps[0].next_input, "000100000");  // the target in the middle-left cell
  EXPECT_DOUBLE_EQ(r.steps[0].reward, 100.0);
  EXPECT_EQ(r.steps[1].next_input, "000010000");
  EXPECT_DOUBLE_EQ(r.steps[1].reward, 1000.0);
  EXPECT_TRUE(r.steps[1].goal);
  EXPECT_DOUBLE_EQ(r.record.payoff, 1100.0);
  EXPECT_EQ(r.record.goal_input, "000010000");
  // Two 0.1 rad moves at 0.05 rad/s plus a 100 ms frame each, from the frame after the reset.
  EXPECT_NEAR(r.record.robot_seconds, 4.2, 1e-9);
  // The trial started with a reset to (0, 0).
  ASSERT_FALSE(f.link.commands.empty());
  EXPECT_EQ(f.link.commands.front().kind, msg::HeadCommandKind::kReset);
  EXPECT_DOUBLE_EQ(f.link.commands[1].step_rad, 0.1);
  EXPECT_DOUBLE_EQ(f.link.commands[1].speed_rad_per_s, 0.05);
}

// The reset to (0, 0) between trials costs robot time; it is recorded apart from the trial's.
TEST(TrialRunnerTest, ResetTimeIsRecordedFromTheSecondTrialOn) {
  Fixture f(2, 0, Scripted(kLeft));
  const TrialResult first = f.runner.Run(1, TrialKind::kExploit, ExploreStrategy::kUniform);
  EXPECT_DOUBLE_EQ(first.record.reset_seconds, 0.0);  // nothing before it
  const TrialResult second = f.runner.Run(2, TrialKind::kExploit, ExploreStrategy::kUniform);
  // From (0.2, 0) back to (0, 0) at 0.05 rad/s plus a 100 ms frame: the grid world's clock.
  EXPECT_NEAR(second.record.reset_seconds, 4.1, 1e-9);
  EXPECT_NEAR(second.record.robot_seconds, first.record.robot_seconds, 1e-9);
}

TEST(TrialRunnerTest, TouchingTheBoundaryFailsTheTrial) {
  Fixture f(2, 0, Scripted(kRight));
  const TrialResult r = f.runner.Run(1, TrialKind::kExploit, ExploreStrategy::kUniform);
  EXPECT_EQ(r.record.outcome, TrialOutcome::kBoundary);
  EXPECT_EQ(r.record.steps, 5u);  // 0.5 rad is five 0.1 rad steps from the centre
  EXPECT_TRUE(r.steps.back().boundary);
  EXPECT_NEAR(r.steps.back().yaw_rad, -0.5, 1e-9);
  EXPECT_DOUBLE_EQ(r.record.payoff, 0.0);
  EXPECT_TRUE(r.record.goal_input.empty());
}

TEST(TrialRunnerTest, StepLimitEndsTheTrial) {
  TrialConfig config;
  config.max_steps = 3;
  Fixture f(2, 0, Scripted(kUp), config);
  const TrialResult r = f.runner.Run(1, TrialKind::kExploit, ExploreStrategy::kUniform);
  EXPECT_EQ(r.record.outcome, TrialOutcome::kStepLimit);
  EXPECT_EQ(r.record.steps, 3u);
  EXPECT_FALSE(r.steps.back().boundary);
  EXPECT_FALSE(r.steps.back().goal);
}

// Section III-D: a trial cut off at N_s updates its last action set. The target is never in
// view, so a consistent explore trial keeps one input and learns nothing before its last step.
TEST(TrialRunnerTest, StepLimitUpdatesTheLastActionSet) {
  for (const bool learn : {true, false}) {
    SCOPED_TRACE(learn ? "learn_at_step_limit" : "without learn_at_step_limit");
    TrialConfig config;
    config.max_steps = 3;
    config.learn_at_step_limit = learn;
    Fixture f(9, 9, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, 5), config);
    const TrialResult r = f.runner.Run(1, TrialKind::kExplore, ExploreStrategy::kConsistent);
    ASSERT_EQ(r.record.outcome, TrialOutcome::kStepLimit);
    ASSERT_EQ(r.steps.size(), 3u);
    for (const StepRecord& s : r.steps) ASSERT_EQ(s.input, "000000000");
    EXPECT_FALSE(r.steps[0].learned);
    EXPECT_FALSE(r.steps[1].learned);
    EXPECT_EQ(r.steps.back().learned, learn);
    std::int64_t experience = 0;
    for (const xcs::Classifier& c : f.xcs.population().classifiers()) experience += c.experience;
    // Every classifier of [A] gains one experience from the update; without it none has any.
    if (learn) {
      EXPECT_GT(experience, 0);
    } else {
      EXPECT_EQ(experience, 0);
    }
  }
}

TEST(TrialRunnerTest, ExploitTrialsDoNotLearn) {
  Fixture f(2, 0, Scripted(kLeft));
  const auto before = f.xcs.population().classifiers()[0];
  const TrialResult r = f.runner.Run(1, TrialKind::kExploit, ExploreStrategy::kUniform);
  for (const StepRecord& s : r.steps) EXPECT_FALSE(s.learned);
  ASSERT_EQ(f.xcs.macro_size(), 1u);
  EXPECT_EQ(f.xcs.population().classifiers()[0], before);
}

TEST(TrialRunnerTest, UniformExploreLearnsOnEveryStep) {
  Fixture f(2, 0, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, 3));
  const TrialResult r = f.runner.Run(1, TrialKind::kExplore, ExploreStrategy::kUniform);
  ASSERT_FALSE(r.steps.empty());
  for (const StepRecord& s : r.steps) {
    EXPECT_TRUE(s.learned);
    EXPECT_EQ(s.choice, "random");
  }
  EXPECT_GT(f.xcs.macro_size(), 0u);  // covering created the population
  EXPECT_EQ(r.record.macro_population, f.xcs.macro_size());
}

TEST(TrialRunnerTest, ConsistentActionsKeepTheActionWhileTheInputStaysTheSame) {
  int same_input_steps = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Fixture f(2, 0, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, seed));
    f.selector = ActionSelector(seed);
    const TrialResult r = f.runner.Run(1, TrialKind::kExplore, ExploreStrategy::kConsistent);
    std::string decided;
    for (std::size_t i = 0; i < r.steps.size(); ++i) {
      const StepRecord& s = r.steps[i];
      if (i > 0 && s.input == decided) {
        EXPECT_EQ(s.choice, "same-input") << "seed " << seed << " step " << s.step;
        EXPECT_EQ(s.action, r.steps[i - 1].action);
        ++same_input_steps;
      } else {
        EXPECT_NE(s.choice, "same-input");
        decided = s.input;
      }
      // No learning while the view does not change, except at the end of the problem.
      const bool changed = s.next_input != decided;
      EXPECT_EQ(s.learned, changed || s.goal || s.boundary)
          << "seed " << seed << " step " << s.step;
    }
  }
  // From (0, 0) the view is empty for every move but left, so the runs above repeat actions.
  EXPECT_GT(same_input_steps, 10);
}

TEST(TrialRunnerTest, ConsistentChoiceOnAChangedInputIsRecorded) {
  // Left from (0, 0) changes the view; what happens next is one of the consistent choices.
  bool saw_change_choice = false;
  for (std::uint64_t seed = 1; seed <= 30 && !saw_change_choice; ++seed) {
    Fixture f(2, 0, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, seed));
    f.selector = ActionSelector(seed * 7);
    const TrialResult r = f.runner.Run(1, TrialKind::kExplore, ExploreStrategy::kConsistent);
    for (std::size_t i = 1; i < r.steps.size(); ++i) {
      const std::string& c = r.steps[i].choice;
      if (c == "continue" || c == "keep" || c == "reselect" || c == "drop") {
        saw_change_choice = true;
        if (c == "continue" || c == "keep") {
          EXPECT_EQ(r.steps[i].action, r.steps[i - 1].action);
        }
        if (c == "reselect") {
          EXPECT_NE(r.steps[i].action, r.steps[i - 1].action);
        }
      }
    }
  }
  EXPECT_TRUE(saw_change_choice);
}

TEST(TrialRunnerTest, RejectedCommandIsAnError) {
  Fixture f(2, 0, Scripted(kLeft));
  f.link.reject_all = true;
  EXPECT_THROW(f.runner.Run(1, TrialKind::kExploit, ExploreStrategy::kUniform), RobotError);
}

TEST(TrialRunnerTest, SameSeedSameTrial) {
  const auto run = [](std::uint64_t seed) {
    Fixture f(2, -2, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, seed));
    f.selector = ActionSelector(seed);
    std::vector<int> actions;
    for (std::uint32_t t = 1; t <= 5; ++t) {
      for (const StepRecord& s :
           f.runner.Run(t, TrialKind::kExplore, ExploreStrategy::kSemiUniform).steps) {
        actions.push_back(s.action);
      }
    }
    return actions;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

// Run() is a loop over Begin(), Step() and Finish(): stepping by hand gives the same trials, step
// for step, and leaves the same population behind.
TEST(TrialRunnerTest, SteppingByHandGivesTheSameTrialsAsRun) {
  constexpr std::uint64_t kSeed = 5;
  Fixture whole(2, -2, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, kSeed));
  Fixture stepped(2, -2, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, kSeed));
  whole.selector = ActionSelector(kSeed);
  stepped.selector = ActionSelector(kSeed);
  for (std::uint32_t t = 1; t <= 8; ++t) {
    const TrialKind kind = t % 2 == 1 ? TrialKind::kExplore : TrialKind::kExploit;
    const TrialResult a = whole.runner.Run(t, kind, ExploreStrategy::kConsistent);
    stepped.runner.Begin(t, kind, ExploreStrategy::kConsistent);
    std::vector<StepRecord> seen;
    while (!stepped.runner.done()) seen.push_back(stepped.runner.Step());
    const TrialResult b = stepped.runner.Finish();
    EXPECT_FALSE(stepped.runner.open());
    ASSERT_EQ(a.steps.size(), b.steps.size()) << "trial " << t;
    ASSERT_EQ(seen.size(), b.steps.size()) << "trial " << t;
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
      EXPECT_EQ(a.steps[i].action, b.steps[i].action) << "trial " << t << " step " << i;
      EXPECT_EQ(a.steps[i].input, b.steps[i].input);
      EXPECT_EQ(a.steps[i].next_input, seen[i].next_input);
      EXPECT_EQ(a.steps[i].choice, b.steps[i].choice);
      EXPECT_EQ(a.steps[i].predicted, b.steps[i].predicted);
      EXPECT_EQ(a.steps[i].learned, b.steps[i].learned);
    }
    EXPECT_EQ(a.record.outcome, b.record.outcome);
    EXPECT_EQ(a.record.steps, b.record.steps);
    EXPECT_EQ(a.record.payoff, b.record.payoff);
    EXPECT_EQ(a.record.robot_seconds, b.record.robot_seconds);
    EXPECT_EQ(a.record.micro_population, b.record.micro_population);
  }
  const auto pa = whole.xcs.population().classifiers();
  const auto pb = stepped.xcs.population().classifiers();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].prediction, pb[i].prediction) << "classifier " << i;
    EXPECT_EQ(pa[i].fitness, pb[i].fitness) << "classifier " << i;
  }
}

TEST(TrialRunnerTest, StepOutsideAnOpenTrialIsRefused) {
  Fixture f(2, 0, Scripted(kLeft));
  EXPECT_THROW(f.runner.Step(), std::logic_error);
  f.runner.Begin(1, TrialKind::kExploit, ExploreStrategy::kUniform);
  EXPECT_THROW(f.runner.Finish(), std::logic_error) << "the trial is not done yet";
  f.runner.Step();
  f.runner.Abandon();
  EXPECT_FALSE(f.runner.open());
  EXPECT_THROW(f.runner.Step(), std::logic_error);
}

}  // namespace
}  // namespace naoxcs::controller
