// Three processes as on a real NAO: naoxcs-fake-naoqi (the simulated head and camera behind
// naoqi_driver2's ROS 2 topics only), naoxcs-server --backend naoqi-ros2, and the learning
// controller in this process, all over loopback DDS on a domain of their own. The same runs are
// made over the sim backend in this process for comparison (printed, for docs/naoqi.md).
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "client/experiment/execute_run.hpp"
#include "client/link/dds_robot_link.hpp"
#include "client/link/in_process_robot_link.hpp"
#include "server/backend_registry.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::experiment {
namespace {

using namespace std::chrono_literals;

// The operator at a real NAO: the backend asks a person to set up the scene and later to make the
// environment change. This one confirms the initial scene (the fake NAO starts with it) and makes
// a scenario change by signalling the fake NAO (SIGUSR1: its --change-scenario), waiting for it
// to say so; any other change it confirms without touching the fake NAO's world.
class TestOperator final : public client::RobotLink {
 public:
  TestOperator(client::RobotLink& inner, testing::ChildProcess& nao, std::string change_scenario)
      : inner_(inner), nao_(nao), change_scenario_(std::move(change_scenario)) {}
  client::StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override {
    return inner_.Execute(std::move(command), timeout);
  }
  std::optional<msg::CameraFrame> LatestFrame() override { return inner_.LatestFrame(); }
  void Say(const std::string& text) override { inner_.Say(text); }
  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds timeout) override {
    msg::ServerStatus status = inner_.RequestEnvironmentChange(change, timeout);
    if (status.last_change_outcome != msg::ChangeOutcome::kOperatorMustAct) return status;
    ++confirmed_;
    if (change.kind == msg::EnvironmentChangeKind::kScenario && !change_scenario_.empty() &&
        change.scenario == change_scenario_) {
      nao_.Signal(SIGUSR1);
      if (!nao_.WaitForStderr("environment changed", 10s)) {
        ADD_FAILURE() << "the fake NAO did not change to " << change_scenario_;
        return status;
      }
      ++scenes_changed_;
    }
    status.last_change_outcome = msg::ChangeOutcome::kApplied;
    return status;
  }
  std::optional<msg::ServerStatus> LatestStatus() override { return inner_.LatestStatus(); }
  bool ServerAlive() override { return inner_.ServerAlive(); }
  int confirmed() const { return confirmed_; }
  int scenes_changed() const { return scenes_changed_; }

 private:
  client::RobotLink& inner_;
  testing::ChildProcess& nao_;
  std::string change_scenario_;
  int confirmed_ = 0;
  int scenes_changed_ = 0;
};

// What a run shows: the first training trial, before and after the environment change, at which
// an exploit trial found the goal in the optimal number of steps (-1: none did).
// The first exploit trial (-1: none) that took the optimal steps, before and after the change,
// and the first that reached the goal at all.
struct Learning {
  int before = -1;
  int after = -1;
  int reached_before = -1;
  int reached_after = -1;
};

Learning Summarize(const RunResult& run, std::uint32_t optimal_before,
                   std::uint32_t optimal_after) {
  Learning learning;
  for (const TrialRow& row : run.trials) {
    const auto& r = row.record;
    if (r.kind != controller::TrialKind::kExploit || r.outcome != controller::TrialOutcome::kGoal) {
      continue;
    }
    const bool changed = row.trials_since_change > 0;
    int& first = changed ? learning.after : learning.before;
    int& reached = changed ? learning.reached_after : learning.reached_before;
    if (reached < 0) reached = static_cast<int>(r.trial);
    if (first < 0 && r.steps == (changed ? optimal_after : optimal_before)) {
      first = static_cast<int>(r.trial);
    }
  }
  return learning;
}

// The same run over the sim backend in this process (lockstep), for the comparison.
RunResult RunOverSim(const PresetSpec& preset, std::uint32_t run, std::uint64_t seed) {
  server::BackendOptions options;
  options.sim.seed = 1;  // the fake NAO's --seed
  client::InProcessRobotLink link(server::MakeBackend("sim", options));
  return ExecuteRun(preset, preset.conditions[0], run, seed, link, vision::GridConfig{}, {});
}

// Moves at 4 rad/s and 60 frames/s instead of the paper's 0.05 rad/s and NAO's 10: a step then
// takes a tenth of a second of wall time instead of two, and what is learned does not depend on
// how fast the head turns (the frame that answers a step is the second one after the head
// stopped, whatever the rate).
void FastHead(PresetSpec& preset) {
  for (ConditionSpec& c : preset.conditions) c.controller.trial.speed_rad_per_s = 4.0;
}

// naoqi-ros2 refuses a tagged DDS configuration, so the three processes share a domain of this
// test process's own.
class LearningThroughFakeNaoqiTest : public testing::ServerFixture {
 protected:
  LearningThroughFakeNaoqiTest() : ServerFixture(Isolation::kDomain) {}

  void StartAll(const std::string& scenario, const std::string& change_scenario) {
    const std::string domain = std::to_string(this->domain());
    std::vector<std::string> nao{testing::Binary("naoxcs-fake-naoqi"),
                                 "--scenario",
                                 scenario,
                                 "--domain",
                                 domain,
                                 "--fps",
                                 "60",
                                 "--joint-state-hz",
                                 "250",
                                 "--log-level",
                                 "info"};
    if (!change_scenario.empty()) {
      nao.insert(nao.end(), {"--change-scenario", change_scenario});
    }
    nao_ = std::make_unique<testing::ChildProcess>(nao, testing::OutputPrefix("nao"));
    server_ = StartServer(
        {"--backend", "naoqi-ros2", "--domain", domain, "--require-driver", "--log-level", "warn"});
    client::DdsLinkOptions options;
    options.domain_id = this->domain();
    options.connect_timeout = 30s;  // a sanitizer build on a busy machine starts slowly
    link_ = std::make_unique<client::DdsRobotLink>(options);
  }

  void TearDown() override {
    link_.reset();
    if (server_) StopServer(*server_);
  }

  void ExpectCleanStatus() {
    const auto status = link_->LatestStatus();
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(status->backend, "naoqi-ros2");
    EXPECT_EQ(status->driver, "present");
    EXPECT_EQ(status->malformed_messages, 0u);
    EXPECT_EQ(status->commands_rejected, 0u) << testing::Describe(*server_);
  }

  std::unique_ptr<testing::ChildProcess> nao_;
  std::unique_ptr<testing::ChildProcess> server_;
  std::unique_ptr<client::DdsRobotLink> link_;
};

TEST_F(LearningThroughFakeNaoqiTest, TwoLeftIsLearnedAcrossThreeProcesses) {
  StartAll("two-left", "");
  TestOperator link(*link_, *nao_, "");
  PresetSpec preset = MakePreset("table2");
  std::erase_if(preset.conditions, [](const auto& c) { return c.name != "consistent-paper"; });
  FastHead(preset);
  // One run, seed 1 (fixed): over the sim backend it learns two-left (learning_over_dds_test
  // asks at least 4 of seeds 1..5 to), by the same criterion as there: before the change an
  // exploit trial finds the goal in the optimal two steps.
  constexpr std::uint32_t kSeed = 1;
  const std::uint64_t seed = RunSeed(kSeed, preset.name, "consistent-paper", 1);
  const RunResult run =
      ExecuteRun(preset, preset.conditions[0], kSeed, seed, link, vision::GridConfig{}, {});
  ASSERT_EQ(run.trials.size(), 22u) << testing::Describe(*server_);
  const Learning fake = Summarize(run, 2, 2);
  const Learning sim = Summarize(RunOverSim(preset, kSeed, seed), 2, 2);
  std::cout << "two-left seed " << kSeed << ": first optimal exploit trial " << fake.before
            << " through the fake NAO, " << sim.before << " over the sim backend\n";
  EXPECT_GE(fake.before, 0) << "seed " << kSeed << " did not learn two-left through the fake NAO";
  EXPECT_GE(link.confirmed(), 1) << "the run asks the operator for its scene";
  ExpectCleanStatus();
}

// A short relearn (Fig. 4's condition beta_p = 0.8, 20 trials at most before the change and 12
// after): learn two-up-two-left, the fake NAO switches to three-right when the controller asks for
// the change (or when it is forced after trial 20), relearn. An exploit trial must reach the goal
// before the change and one after it. The paper's framework asks for the change at the first
// exploit trial that reaches the goal without a guess, whatever its length, and exploits only
// from then on, so the optimal paths (4 and 3 steps) are printed, not required; docs/naoqi.md has
// the figures. Run 2 of the preset's paired seeds; a run costs 20-40 s here, so one run is what
// fits a test.
class RelearnThroughFakeNaoqiTest : public LearningThroughFakeNaoqiTest {
 protected:
  void Relearn(std::uint32_t run_number) {
    StartAll("two-up-two-left", "three-right");
    TestOperator link(*link_, *nao_, "three-right");
    PresetSpec preset = MakePreset("relearn");
    std::erase_if(preset.conditions, [](const auto& c) { return c.name != "beta-0.8-0.2-0.2"; });
    ASSERT_EQ(preset.conditions.size(), 1u);
    preset.trials_before_change_max = 20;
    preset.trials_after_change = 12;
    FastHead(preset);
    const std::uint64_t seed = ConditionRunSeed(preset, 1, preset.conditions[0].name, run_number);
    const RunResult run =
        ExecuteRun(preset, preset.conditions[0], run_number, seed, link, vision::GridConfig{}, {});
    const Learning fake = Summarize(run, 4, 3);
    const RunResult over_sim = RunOverSim(preset, run_number, seed);
    const Learning sim = Summarize(over_sim, 4, 3);
    std::cout << "relearn run " << run_number << ": change after trial " << run.change_after_trial
              << " (sim " << over_sim.change_after_trial
              << "); first exploit trial at the goal before/after the change "
              << fake.reached_before << "/" << fake.reached_after << " (optimal " << fake.before
              << "/" << fake.after << ") through the fake NAO, " << sim.reached_before << "/"
              << sim.reached_after << " (optimal " << sim.before << "/" << sim.after
              << ") over the sim backend\n";
    EXPECT_EQ(link.scenes_changed(), 1) << "the fake NAO switched to three-right once";
    EXPECT_GE(fake.reached_before, 0) << "run " << run_number << " did not learn two-up-two-left";
    EXPECT_GE(fake.reached_after, 0) << "run " << run_number << " did not relearn three-right";
    ExpectCleanStatus();
  }
};

TEST_F(RelearnThroughFakeNaoqiTest, RelearnsThreeRightAcrossThreeProcesses) {
  Relearn(2);
}

}  // namespace
}  // namespace naoxcs::experiment
