// naoxcs-server and naoxcs-client as separate processes, as a user runs them.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/link/dds_robot_link.hpp"
#include "server/backends/mock_backend.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

// Generous for a sanitizer build on a busy 2-core machine; a healthy run takes well under 1 s.
constexpr auto kSessionBound = 60s;
constexpr auto kStartBound = 20s;

class TwoProcessTest : public ServerFixture {
 protected:
  static std::unique_ptr<ChildProcess> StartMockServer() {
    return StartServer({"--backend", "mock"});
  }
};

TEST_F(TwoProcessTest, LockstepSessionRejectsAndCountsBadCommands) {
  auto server = StartMockServer();
  ChildProcess client({Binary("naoxcs-client"), "probe", "--steps", "200", "--bad-every", "10",
                       "--connect-timeout-ms", "20000", "--json"},
                      OutputPrefix("client"));
  const auto code = client.WaitExit(kSessionBound);
  ASSERT_TRUE(code.has_value()) << "client did not finish\n" << Describe(client);
  ASSERT_EQ(*code, 0) << Describe(client) << "\nserver " << Describe(*server);
  const auto figures = nlohmann::json::parse(client.ReadStdout());
  EXPECT_EQ(figures["steps"], 200);
  EXPECT_EQ(figures["injected_bad"], 20);
  EXPECT_EQ(figures["rejected"], 20);
  EXPECT_EQ(figures["ok"].get<int>() + figures["clamped"].get<int>(), 180);
  EXPECT_EQ(figures["round_trip"]["count"], 200);
  EXPECT_EQ(figures["malformed_samples"], 0);
  EXPECT_EQ(figures["server"]["backend"], "mock");
  EXPECT_GE(figures["server"]["commands_rejected"].get<int>(), 20);

  StopServer(*server);
}

TEST_F(TwoProcessTest, EveryFrameAnswersItsCommand) {
  auto server = StartMockServer();
  client::DdsRobotLink link(client::DdsLinkOptions{0, 20s, {}});
  const server::HeadLimits limits;
  for (int i = 0; i < 30; ++i) {
    msg::HeadCommand command;
    command.kind = msg::HeadCommandKind::kSetAngles;
    command.speed_rad_per_s = 1.0;
    command.target = {-1.0 + 0.07 * i, 0.3 - 0.02 * i};
    const client::StepResult result = link.Execute(command, 10s);
    ASSERT_EQ(result.frame.answers_command_seq, result.state.last_command_seq);
    EXPECT_EQ(result.state.status, msg::CommandStatus::kOk);
    EXPECT_EQ(result.frame.pose, command.target);
    // The image itself shows the pose it answers.
    const auto [cx, cy] = server::MockBackend::MarkerCenter(command.target, limits, 320, 240);
    const std::uint8_t* centre =
        &result.frame.pixels[std::size_t(cy) * result.frame.step_bytes + std::size_t(cx) * 3];
    EXPECT_EQ(centre[1], 255) << "no marker at the pose of command " << i;
  }
}

TEST_F(TwoProcessTest, KillingTheServerMakesTheClientFailCleanly) {
  auto server = StartMockServer();
  ChildProcess client({Binary("naoxcs-client"), "probe", "--steps", "100000000", "--timeout-ms",
                       "2000", "--connect-timeout-ms", "20000"},
                      OutputPrefix("client"));
  ASSERT_TRUE(client.WaitForStderr("connected", kStartBound)) << Describe(client);
  server->Signal(SIGKILL);
  ASSERT_TRUE(server->WaitExit(kStartBound).has_value());
  const auto start = std::chrono::steady_clock::now();
  // The answer timeout (2 s) or the status liveliness lease (1 s) ends the wait, whichever
  // comes first; 20 s leaves room for a slow sanitizer build.
  const auto code = client.WaitExit(20s);
  ASSERT_TRUE(code.has_value()) << "client hangs after the server died\n" << Describe(client);
  EXPECT_EQ(*code, 1) << Describe(client);
  const std::string err = client.ReadStderr();
  EXPECT_TRUE(err.find("went away") != std::string::npos ||
              err.find("no answer") != std::string::npos)
      << err;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20s);
}

TEST_F(TwoProcessTest, StoppedServerMakesTheClientFailAtOnce) {
  auto server = StartMockServer();
  ChildProcess client({Binary("naoxcs-client"), "probe", "--steps", "100000000", "--timeout-ms",
                       "30000", "--connect-timeout-ms", "20000"},
                      OutputPrefix("client"));
  ASSERT_TRUE(client.WaitForStderr("connected", kStartBound)) << Describe(client);
  server->Signal(SIGTERM);
  // A server that shuts down cleanly unregisters its writers: the client must not wait for its
  // 30 s answer timeout.
  const auto code = client.WaitExit(20s);
  ASSERT_TRUE(code.has_value()) << Describe(client);
  EXPECT_EQ(*code, 1);
  EXPECT_NE(client.ReadStderr().find("went away"), std::string::npos) << Describe(client);
}

TEST_F(TwoProcessTest, CtrlCStopsTheClientPromptly) {
  auto server = StartMockServer();
  ChildProcess client(
      {Binary("naoxcs-client"), "probe", "--steps", "100000000", "--connect-timeout-ms", "20000"},
      OutputPrefix("client"));
  ASSERT_TRUE(client.WaitForStderr("connected", kStartBound)) << Describe(client);
  client.Signal(SIGINT);
  const auto code = client.WaitExit(kStartBound);
  ASSERT_TRUE(code.has_value()) << "client ignored SIGINT\n" << Describe(client);
  EXPECT_EQ(*code, 130) << Describe(client);
  EXPECT_NE(client.ReadStderr().find("interrupted"), std::string::npos);
}

TEST_F(TwoProcessTest, CtrlCWhileWaitingForAServerStopsTheClient) {
  ChildProcess client({Binary("naoxcs-client"), "probe", "--connect-timeout-ms", "60000"},
                      OutputPrefix("client"));
  // The signal may land before or during the connect wait; either way the client must end.
  client.Signal(SIGINT);
  const auto code = client.WaitExit(kStartBound);
  ASSERT_TRUE(code.has_value()) << "client ignored SIGINT while connecting";
  EXPECT_NE(*code, 0);
}

TEST_F(TwoProcessTest, ClientWithoutServerSaysSoAndFails) {
  ChildProcess client(
      {Binary("naoxcs-client"), "probe", "--steps", "5", "--connect-timeout-ms", "300"},
      OutputPrefix("client"));
  const auto code = client.WaitExit(kStartBound);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 1);
  EXPECT_NE(client.ReadStderr().find("no naoxcs-server answered"), std::string::npos)
      << Describe(client);
}

TEST_F(TwoProcessTest, BadFlagsExitWithCodeTwo) {
  const auto server = StartServer({"--backend", "no-such-robot"});
  ASSERT_EQ(server->WaitExit(kStartBound), 2);
  EXPECT_NE(server->ReadStderr().find("no-such-robot"), std::string::npos);
  ChildProcess client({Binary("naoxcs-client"), "probe", "--steps", "zero"},
                      OutputPrefix("client"));
  ASSERT_EQ(client.WaitExit(kStartBound), 2);
  ChildProcess bare({Binary("naoxcs-client")}, OutputPrefix("bare"));
  ASSERT_EQ(bare.WaitExit(kStartBound), 2) << "a subcommand is required";
}

std::string SimRender() {
  return std::string(NAOXCS_BINARY_DIR) + "/sim/naoxcs-sim-render";
}

// Values a range check alone lets through, or that would wrap or block: each is a usage error
// (exit 2) naming the flag, before anything starts.
TEST_F(TwoProcessTest, HostileFlagValuesExitWithCodeTwo) {
  const std::vector<std::vector<std::string>> cases = {
      {Binary("naoxcs-server"), "--realtime", "nan"},
      {Binary("naoxcs-server"), "--seed", "-1"},
      {Binary("naoxcs-server"), "--dds-config", "/dev/zero"},
      {Binary("naoxcs-server"), "--world-image", "/dev/zero"},
      {Binary("naoxcs-client"), "probe", "--step-rad", "nan"},
      {Binary("naoxcs-client"), "probe", "--speed", "inf"},
      {Binary("naoxcs-client"), "experiment", "--preset", "table2", "--out", ""},
      {Binary("naoxcs-client"), "experiment", "--preset", "table2", "--out", "x", "--seed", "-2"},
      {Binary("naoxcs-client"), "experiment", "--preset", "table2", "--out", "x", "--change",
       "rotate:x"},
      {Binary("naoxcs-client"), "observe", "--save-frame", "frame.txt"},
      {Binary("naoxcs-client"), "observe", "--save-frame", "/nonexistent-folder/frame.png"},
      {SimRender(), "--moves", "left,sideways"},
      {SimRender(), "--world-image", "/nonexistent/photo.png"},
      {SimRender(), "--out", "frame.nothing"},
  };
  for (const auto& args : cases) {
    const std::string flag = args[args.size() - 2];
    ChildProcess process(args, OutputPrefix("flag"));
    const auto code = process.WaitExit(kStartBound);
    ASSERT_TRUE(code.has_value()) << flag << " " << args.back() << ": still running";
    EXPECT_EQ(*code, 2) << flag << " " << args.back() << "\n" << Describe(process);
    EXPECT_NE(process.ReadStderr().find(flag), std::string::npos) << Describe(process);
  }
}

// A mistyped command or flag names what was probably meant, and still exits 2.
TEST_F(TwoProcessTest, MistypedCommandsAndFlagsNameTheNearestOne) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{Binary("naoxcs-client"), "consol"}, "did you mean 'console'?"},
      {{Binary("naoxcs-client"), "experiment", "--preset", "table2", "--seeed", "3"},
       "did you mean '--seed'?"},
  };
  for (const auto& [args, hint] : cases) {
    ChildProcess process(args, OutputPrefix("mistyped"));
    const auto code = process.WaitExit(kStartBound);
    ASSERT_TRUE(code.has_value()) << args[1] << ": still running";
    EXPECT_EQ(*code, 2) << Describe(process);
    EXPECT_NE(process.ReadStderr().find(hint), std::string::npos) << Describe(process);
  }
}

TEST_F(TwoProcessTest, AScenarioThatIsADeviceFailsAtOnce) {
  ChildProcess server({Binary("naoxcs-server"), "--scenario", "/dev/zero"}, OutputPrefix("server"));
  const auto code = server.WaitExit(kStartBound);
  ASSERT_TRUE(code.has_value()) << "naoxcs-server hangs on --scenario /dev/zero";
  EXPECT_EQ(*code, 1) << Describe(server);
  EXPECT_NE(server.ReadStderr().find("not a regular file"), std::string::npos) << Describe(server);
}

}  // namespace
}  // namespace naoxcs::testing
