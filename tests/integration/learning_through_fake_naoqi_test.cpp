// Three processes as on a real NAO: naoxcs-fake-naoqi (the simulated head and camera behind
// naoqi_driver2's ROS 2 topics only), naoxcs-server --backend naoqi-ros2, and the learning
// controller in this process, all over loopback DDS on a domain of their own.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "client/experiment/execute_run.hpp"
#include "client/link/dds_robot_link.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::experiment {
namespace {

using namespace std::chrono_literals;

// The operator at a real NAO: the backend asks a person to set up the scene and later to make the
// environment change; this one confirms every request without touching the fake NAO's world, so
// only the trials before the change say anything about learning.
class ConfirmingOperator final : public client::RobotLink {
 public:
  explicit ConfirmingOperator(client::RobotLink& inner) : inner_(inner) {}
  client::StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override {
    return inner_.Execute(std::move(command), timeout);
  }
  std::optional<msg::CameraFrame> LatestFrame() override { return inner_.LatestFrame(); }
  void Say(const std::string& text) override { inner_.Say(text); }
  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds timeout) override {
    msg::ServerStatus status = inner_.RequestEnvironmentChange(std::move(change), timeout);
    if (status.last_change_outcome == msg::ChangeOutcome::kOperatorMustAct) {
      status.last_change_outcome = msg::ChangeOutcome::kApplied;
      ++confirmed_;
    }
    return status;
  }
  std::optional<msg::ServerStatus> LatestStatus() override { return inner_.LatestStatus(); }
  bool ServerAlive() override { return inner_.ServerAlive(); }
  int confirmed() const { return confirmed_; }

 private:
  client::RobotLink& inner_;
  int confirmed_ = 0;
};

// naoqi-ros2 refuses a tagged DDS configuration, so the three processes share a domain of this
// test process's own.
class LearningThroughFakeNaoqiTest : public testing::ServerFixture {
 protected:
  LearningThroughFakeNaoqiTest() : ServerFixture(Isolation::kDomain) {}

  void SetUp() override {
    const std::string domain = std::to_string(this->domain());
    nao_ = std::make_unique<testing::ChildProcess>(
        std::vector<std::string>{testing::Binary("naoxcs-fake-naoqi"), "--scenario", "two-left",
                                 "--domain", domain, "--log-level", "warn"},
        testing::OutputPrefix("nao"));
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

  std::unique_ptr<testing::ChildProcess> nao_;
  std::unique_ptr<testing::ChildProcess> server_;
  std::unique_ptr<client::DdsRobotLink> link_;
};

TEST_F(LearningThroughFakeNaoqiTest, TwoLeftIsLearnedAcrossThreeProcesses) {
  ConfirmingOperator link(*link_);
  PresetSpec preset = MakePreset("table2");
  std::erase_if(preset.conditions, [](const auto& c) { return c.name != "consistent-paper"; });
  // One run, seed 1 (fixed): over the sim backend it learns two-left (learning_over_dds_test
  // asks at least 4 of seeds 1..5 to), by the same criterion as there.
  constexpr std::uint32_t kSeed = 1;
  const RunResult run = ExecuteRun(preset, preset.conditions[0], kSeed,
                                   RunSeed(kSeed, preset.name, "consistent-paper", 1), link,
                                   vision::GridConfig{}, {});
  ASSERT_EQ(run.trials.size(), 22u) << testing::Describe(*server_);
  bool optimal = false;
  for (const TrialRow& row : run.trials) {
    // Before the change an exploit trial must find the goal in the optimal two steps.
    if (row.trials_since_change == 0 && row.record.kind == controller::TrialKind::kExploit &&
        row.record.outcome == controller::TrialOutcome::kGoal && row.record.steps == 2) {
      optimal = true;
    }
  }
  EXPECT_TRUE(optimal) << "seed " << kSeed << " did not learn two-left through the fake NAO";
  EXPECT_GE(link.confirmed(), 1) << "the run asks the operator for its scene";
  const auto status = link.LatestStatus();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->backend, "naoqi-ros2");
  EXPECT_EQ(status->driver, "present");
  EXPECT_EQ(status->malformed_messages, 0u);
  EXPECT_EQ(status->commands_rejected, 0u) << testing::Describe(*server_);
}

}  // namespace
}  // namespace naoxcs::experiment
