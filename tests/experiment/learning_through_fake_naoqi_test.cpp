// Three processes as on a real NAO: naoxcs-fake-naoqi (the simulated head and camera behind
// naoqi_driver2's ROS 2 topics only), naoxcs-server --backend naoqi-ros2, and the learning
// controller in this process, all over loopback DDS on a domain of their own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>

#include "client/experiment/run_executor.hpp"
#include "client/link/dds_robot_link.hpp"
#include "tests/client/child_process.hpp"
#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::experiment {
namespace {

using namespace std::chrono_literals;

std::string Prefix(const std::string& name) {
  return std::string(NAOXCS_BINARY_DIR) + "/tests/experiment/fake-naoqi-" + name + "-" +
         std::to_string(::getpid());
}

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

TEST(LearningThroughFakeNaoqiTest, TwoLeftIsLearnedAcrossThreeProcesses) {
  const std::string domain = std::to_string(testing::IsolateDdsByDomain());
  const std::string bin = std::string(NAOXCS_BINARY_DIR) + "/bin/";
  testing::ChildProcess nao({bin + "naoxcs-fake-naoqi", "--scenario", "two-left", "--domain",
                             domain, "--log-level", "warn"},
                            Prefix("nao"));
  testing::ChildProcess server({bin + "naoxcs-server", "--backend", "naoqi-ros2", "--domain",
                                domain, "--require-driver", "--log-level", "warn"},
                               Prefix("server"));
  client::DdsLinkOptions options;
  options.domain_id = static_cast<std::uint32_t>(std::stoul(domain));
  options.connect_timeout = 30s;  // a sanitizer build on a busy machine starts slowly
  client::DdsRobotLink dds_link(options);
  ConfirmingOperator link(dds_link);

  PresetSpec preset = MakePreset("table2");
  std::erase_if(preset.conditions, [](const auto& c) { return c.name != "consistent-paper"; });
  // Seeds 1 and 2, fixed. Over the sim backend most seeds learn two-left (learning_over_dds_test:
  // at least 4 of seeds 1..5); here at least one of two must, by the same criterion.
  std::uint32_t learned = 0;
  for (std::uint32_t seed = 1; seed <= 2; ++seed) {
    const RunResult run = ExecuteRun(preset, preset.conditions[0], seed,
                                     RunSeed(seed, preset.name, "consistent-paper", 1), link,
                                     vision::GridConfig{}, {});
    ASSERT_EQ(run.trials.size(), 22u) << server.ReadStderr();
    bool optimal = false;
    for (const TrialRow& row : run.trials) {
      if (row.trials_since_change == 0 && row.record.kind == controller::TrialKind::kExploit &&
          row.record.outcome == controller::TrialOutcome::kGoal && row.record.steps == 2) {
        optimal = true;
      }
    }
    learned += optimal ? 1 : 0;
  }
  EXPECT_GE(learned, 1u) << "neither seed learned two-left through the fake NAO";
  EXPECT_GE(link.confirmed(), 2) << "each run asks the operator for its scene";
  const auto status = link.LatestStatus();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->backend, "naoqi-ros2");
  EXPECT_EQ(status->driver, "present");
  EXPECT_EQ(status->malformed_messages, 0u);
  EXPECT_EQ(status->commands_rejected, 0u) << server.ReadStderr();
}

}  // namespace
}  // namespace naoxcs::experiment
