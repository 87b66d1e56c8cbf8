#include "client/console/controller_learner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "client/link/in_process_robot_link.hpp"
#include "client/vision/grid_config.hpp"
#include "client/xcs/parameters.hpp"
#include "server/backends/mock_backend.hpp"

namespace naoxcs::console {
namespace {

// The mock backend shows no red target, so every trial ends at the boundary or after N_s steps:
// enough to check the stepping, not the learning (the controller's own tests do that).
struct ControllerRig {
  ControllerRig()
      : link(std::make_unique<server::MockBackend>(server::BackendOptions{})),
        controller(link, xcs::Xcs(xcs::Preset("nao-paper"), 9, 4, 11), vision::GridConfig{},
                   controller::ControllerConfig{}, 5),
        learner(controller) {}
  client::InProcessRobotLink link;
  controller::LearningController controller;
  ControllerLearner learner;
};

TEST(ControllerLearnerTest, StepsOneHeadMoveAtATime) {
  ControllerRig rig;
  const StepReport first = rig.learner.Step();
  EXPECT_EQ(first.trial, 1u);
  EXPECT_EQ(first.step_in_trial, 1u);
  EXPECT_EQ(first.bits.size(), 9u);
  const std::uint64_t commands = rig.link.LatestStatus()->commands_received;
  // Parked between two Step() calls: the controller makes no move of its own.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(rig.link.LatestStatus()->commands_received, commands);
  const StepReport second = rig.learner.Step();
  EXPECT_EQ(second.trial, 1u);
  EXPECT_EQ(second.step_in_trial, 2u);
  EXPECT_FALSE(rig.learner.Population().empty()) << "covering made classifiers";
}

TEST(ControllerLearnerTest, ReportsEveryTrialEndWithItsRecord) {
  ControllerRig rig;
  std::uint32_t ended = 0;
  for (int i = 0; i < 200 && ended < 3; ++i) {
    const StepReport r = rig.learner.Step();
    if (!r.trial_ended) continue;
    ++ended;
    ASSERT_TRUE(r.trial_result) << "a trial's last step carries its record";
    EXPECT_EQ(r.trial_result->trial, ended);
    EXPECT_EQ(r.trial_result->steps, r.step_in_trial);
    EXPECT_GT(r.trial_result->macro_population, 0u);
  }
  EXPECT_EQ(ended, 3u) << "three trials of at most N_s = 20 steps end within 200 steps";
  EXPECT_EQ(rig.learner.Step().step_in_trial, 1u) << "the next step opens a new trial";
}

TEST(ControllerLearnerTest, AbortEndsTheTrialWithoutLeavingAnUpdateBehind) {
  ControllerRig rig;
  rig.learner.Step();
  rig.learner.Step();
  rig.learner.AbortTrial();
  EXPECT_TRUE(rig.controller.xcs().previous_action_set().indices().empty());
  const StepReport next = rig.learner.Step();
  EXPECT_EQ(next.trial, 2u);
  EXPECT_EQ(next.step_in_trial, 1u);
}

TEST(ControllerLearnerTest, SettingsReachTheController) {
  ControllerRig rig;
  rig.learner.SetStrategy(controller::ExploreStrategy::kUniform);
  EXPECT_EQ(rig.controller.config().strategy, controller::ExploreStrategy::kUniform);
  rig.learner.SetLearningRates({0.8, 0.3, 0.4});
  EXPECT_DOUBLE_EQ(rig.controller.xcs().parameters().beta_p, 0.8);
  EXPECT_DOUBLE_EQ(rig.learner.learning_rates().fitness, 0.4);
  rig.learner.SetMode(RunMode::kExploit);
  EXPECT_TRUE(rig.learner.Step().exploit);
  rig.learner.SetMode(RunMode::kAlternate);
  EXPECT_EQ(rig.controller.config().framework, controller::FrameworkKind::kWilson);
  EXPECT_EQ(rig.learner.framework().state, "alternating");
  rig.learner.SetMode(RunMode::kPaper);
  EXPECT_EQ(rig.learner.framework().state, "learning");
}

TEST(ControllerLearnerTest, SaveLoadRoundTripAndABadFileKeepsThePopulation) {
  ControllerRig rig;
  for (int i = 0; i < 30; ++i) rig.learner.Step();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("naoxcs-controller-learner-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream saved_file(dir / "p.xcs");
    rig.learner.SavePopulation(saved_file);
  }
  const auto saved = rig.learner.Population();
  for (int i = 0; i < 30; ++i) rig.learner.Step();
  rig.learner.LoadPopulation(dir / "p.xcs");
  const auto loaded = rig.learner.Population();
  ASSERT_EQ(loaded.size(), saved.size());
  for (std::size_t i = 0; i < saved.size(); ++i) {
    EXPECT_EQ(loaded[i].condition, saved[i].condition);
    EXPECT_DOUBLE_EQ(loaded[i].prediction, saved[i].prediction);
  }
  std::ofstream(dir / "bad.xcs") << "this is not a population\n";
  EXPECT_THROW(rig.learner.LoadPopulation(dir / "bad.xcs"), std::runtime_error);
  EXPECT_EQ(rig.learner.Population().size(), saved.size());
  rig.learner.Step();  // still runs after the refused load
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace naoxcs::console
