#include "client/commands/operator_link.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "client/experiment/execute_run.hpp"
#include "common/atomic_file.hpp"

namespace naoxcs::client {
namespace {

using namespace std::chrono_literals;

// A robot that cannot change its world: every change request is for a person.
class RealRobot final : public RobotLink {
 public:
  StepResult Execute(msg::HeadCommand, std::chrono::milliseconds) override { return {}; }
  std::optional<msg::CameraFrame> LatestFrame() override { return std::nullopt; }
  void Say(const std::string&) override {}
  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange,
                                             std::chrono::milliseconds) override {
    ++requests;
    msg::ServerStatus status;
    status.last_change_outcome = outcome;
    status.last_change_detail = "set up the scene 'three-right', then confirm in the console";
    return status;
  }
  std::optional<msg::ServerStatus> LatestStatus() override { return msg::ServerStatus{}; }
  msg::ChangeOutcome outcome = msg::ChangeOutcome::kOperatorMustAct;
  int requests = 0;
};

msg::EnvironmentChange ThreeRight() {
  msg::EnvironmentChange change;
  change.kind = msg::EnvironmentChangeKind::kScenario;
  change.scenario = "three-right";
  change.yaw_rad = 0.25;
  return change;
}

TEST(OperatorLinkTest, CommandGetsTheRequestAndItsSuccessCountsAsApplied) {
  const auto file =
      std::filesystem::temp_directory_path() / ("naoxcs-operator-" + std::to_string(::getpid()));
  RealRobot robot;
  OperatorLink link(robot,
                    {.command = "echo \"$NAOXCS_CHANGE_KIND|$NAOXCS_CHANGE_SCENARIO|"
                                "$NAOXCS_CHANGE_YAW|$NAOXCS_CHANGE_PITCH|$NAOXCS_CHANGE_DETAIL|"
                                "$NAOXCS_ROBOT\" > '" +
                                file.string() + "'",
                     .prompt = false,
                     .timeout = 10s,
                     .robot = "nao1"},
                    {});
  const msg::ServerStatus status = link.RequestEnvironmentChange(ThreeRight(), 1s);
  EXPECT_EQ(status.last_change_outcome, msg::ChangeOutcome::kApplied);
  EXPECT_NE(status.last_change_detail.find("done by the operator"), std::string::npos);
  EXPECT_EQ(ReadFile(file),
            "scenario|three-right|0.25|0|set up the scene 'three-right', then confirm in the "
            "console|nao1\n");
  EXPECT_EQ(link.confirmed(), 1);
  std::filesystem::remove(file);
}

TEST(OperatorLinkTest, FailingCommandIsNamedWithItsExitCode) {
  RealRobot robot;
  OperatorLink link(robot, {.command = "exit 3", .prompt = false, .timeout = 10s, .robot = ""}, {});
  try {
    link.RequestEnvironmentChange(ThreeRight(), 1s);
    FAIL() << "a failed operator command must fail the request";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--operator-command 'exit 3' exited with code 3"),
              std::string::npos)
        << e.what();
  }
}

TEST(OperatorLinkTest, StopInterruptsTheWaitAndATimeoutFails) {
  RealRobot robot;
  std::atomic<int> polls{0};
  OperatorLink stopped(robot, {.command = "sleep 30", .prompt = false, .timeout = 20s, .robot = ""},
                       [&] { return ++polls > 3; });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(stopped.RequestEnvironmentChange(ThreeRight(), 1s), experiment::RunStopped);
  OperatorLink slow(robot, {.command = "sleep 30", .prompt = false, .timeout = 1s, .robot = ""},
                    {});
  EXPECT_THROW(slow.RequestEnvironmentChange(ThreeRight(), 1s), std::runtime_error);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s) << "the waits are not bounded";
}

TEST(OperatorLinkTest, AStoppedCommandEndsWhatItStarted) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("naoxcs-operator-child-" + std::to_string(::getpid()));
  std::filesystem::remove(file);
  RealRobot robot;
  std::atomic<int> polls{0};
  OperatorLink link(robot,
                    {.command = "sleep 60 & echo $! > '" + file.string() + "'; wait",
                     .prompt = false,
                     .timeout = 20s,
                     .robot = ""},
                    [&] { return ++polls > 5 && std::filesystem::exists(file); });
  EXPECT_THROW(link.RequestEnvironmentChange(ThreeRight(), 1s), experiment::RunStopped);
  const pid_t sleeper = std::stoi(ReadFile(file));
  bool gone = false;
  for (int i = 0; i < 50 && !gone; ++i) {
    gone = ::kill(sleeper, 0) != 0;
    if (!gone) std::this_thread::sleep_for(100ms);
  }
  if (!gone) ::kill(sleeper, SIGKILL);
  EXPECT_TRUE(gone) << "the operator command's child " << sleeper << " outlived the stop";
  std::filesystem::remove(file);
}

TEST(OperatorLinkTest, AnswersNotForAPersonAndNoOperatorPassUnchanged) {
  RealRobot robot;
  OperatorLink none(robot, {}, {});
  EXPECT_EQ(none.RequestEnvironmentChange(ThreeRight(), 1s).last_change_outcome,
            msg::ChangeOutcome::kOperatorMustAct);
  robot.outcome = msg::ChangeOutcome::kApplied;
  OperatorLink failing(robot, {.command = "exit 1", .prompt = false, .timeout = 1s, .robot = ""},
                       {});
  EXPECT_EQ(failing.RequestEnvironmentChange(ThreeRight(), 1s).last_change_outcome,
            msg::ChangeOutcome::kApplied);  // the command is not run
  EXPECT_EQ(failing.confirmed(), 0);
  // Around a link it owns, the same.
  robot.outcome = msg::ChangeOutcome::kOperatorMustAct;
  auto owned = std::make_unique<RealRobot>();
  RealRobot& inner = *owned;
  OperatorLink owner(std::move(owned),
                     {.command = "true", .prompt = false, .timeout = 5s, .robot = ""}, {});
  EXPECT_EQ(owner.RequestEnvironmentChange(ThreeRight(), 1s).last_change_outcome,
            msg::ChangeOutcome::kApplied);
  EXPECT_EQ(inner.requests, 1);
}

// The prompt reads stdin: here a pipe in its place.
TEST(OperatorLinkTest, PromptWaitsForEnterAndFailsAtEndOfInput) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const int saved = ::dup(STDIN_FILENO);
  ASSERT_EQ(::dup2(fds[0], STDIN_FILENO), STDIN_FILENO);
  RealRobot robot;
  OperatorLink link(robot, {.command = "", .prompt = true, .timeout = 10s, .robot = ""}, {});
  ASSERT_EQ(::write(fds[1], "ok\n", 3), 3);
  EXPECT_EQ(link.RequestEnvironmentChange(ThreeRight(), 1s).last_change_outcome,
            msg::ChangeOutcome::kApplied);
  ::close(fds[1]);
  EXPECT_THROW(link.RequestEnvironmentChange(ThreeRight(), 1s), std::runtime_error);
  ::dup2(saved, STDIN_FILENO);
  ::close(saved);
  ::close(fds[0]);
  EXPECT_EQ(link.confirmed(), 1);
}

}  // namespace
}  // namespace naoxcs::client
