// naoxcs-server --backend sim and naoxcs-client as separate processes: the paper's two-left task
// across the wire, and environment changes reported with their simulated time.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "client/link/dds_robot_link.hpp"
#include "client/vision/red_grid_encoder.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

// Generous for a sanitizer build on a busy 2-core machine; a healthy run takes about a second.
constexpr auto kSessionBound = 90s;
class SimServerTest : public ServerFixture {
 protected:
  static std::unique_ptr<ChildProcess> StartSimServer(const std::string& scenario) {
    return StartServer({"--backend", "sim", "--scenario", scenario, "--seed", "3"});
  }
};

TEST_F(SimServerTest, TwoLeftStepsReachTheGoalAcrossTwoProcesses) {
  auto server = StartSimServer("two-left");
  const std::string frame_path = OutputPrefix("frame") + ".png";
  ChildProcess client({Binary("naoxcs-client"), "observe", "--moves", "left,left", "--save-frame",
                       frame_path, "--connect-timeout-ms", "30000", "--json"},
                      OutputPrefix("client"));
  const auto code = client.WaitExit(kSessionBound);
  ASSERT_TRUE(code.has_value()) << "client did not finish\n" << Describe(client);
  ASSERT_EQ(*code, 0) << Describe(client) << "\nserver " << Describe(*server);
  const auto figures = nlohmann::json::parse(client.ReadStdout());
  const auto& steps = figures["steps"];
  ASSERT_GE(steps.size(), 2u) << figures.dump();
  const auto& first = steps[steps.size() - 2];
  const auto& second = steps[steps.size() - 1];
  EXPECT_EQ(first["move"], "left");
  EXPECT_EQ(first["bits"].get<std::string>()[4], '0') << figures.dump();
  EXPECT_EQ(first["reward"], 100.0);
  EXPECT_EQ(second["bits"].get<std::string>()[4], '1') << figures.dump();
  EXPECT_EQ(second["reward"], 1000.0);
  EXPECT_NEAR(second["yaw_rad"].get<double>(), 0.2, 1e-9);
  // Two 2 s moves and their frames on the simulated clock.
  EXPECT_GE(second["robot_time_s"].get<double>(), 4.2);

  const cv::Mat saved = cv::imread(frame_path, cv::IMREAD_COLOR);
  ASSERT_FALSE(saved.empty()) << "no frame written to " << frame_path;
  EXPECT_EQ(saved.cols, 320);
  EXPECT_EQ(saved.rows, 240);
  std::filesystem::remove(frame_path);
  StopServer(*server);
}

// A move at the slowest allowed speed over the longest step, paced like the robot, takes 100 s;
// Ctrl-C in the middle of it must stop the server within the stop bound.
TEST_F(SimServerTest, CtrlCDuringASlowPacedMoveStopsTheServerPromptly) {
  auto server = StartServer({"--backend", "sim", "--realtime", "1", "--log-level", "debug"});
  ChildProcess client(
      {Binary("naoxcs-client"), "probe", "--steps", "1", "--step-rad", "1.0", "--speed", "0.01",
       "--timeout-ms", "200000", "--connect-timeout-ms", "30000"},
      OutputPrefix("client"));
  ASSERT_TRUE(server->WaitForStderr("command 1: moving", kSessionBound)) << Describe(*server);
  server->Signal(SIGINT);
  const auto code = server->WaitExit(kStopBound);
  ASSERT_TRUE(code.has_value()) << "server ignored SIGINT during a slow move\n"
                                << Describe(*server);
  EXPECT_EQ(*code, 0) << Describe(*server);
}

TEST_F(SimServerTest, EnvironmentChangesAreAppliedAndReported) {
  auto server = StartSimServer("two-left");
  client::DdsLinkOptions link_options;
  link_options.connect_timeout = 30s;
  client::DdsRobotLink link(link_options);
  const vision::RedGridEncoder encoder;
  msg::EnvironmentChange rotate;
  rotate.kind = msg::EnvironmentChangeKind::kRotateBody;
  rotate.yaw_rad = 0.1;
  const msg::ServerStatus applied = link.RequestEnvironmentChange(rotate, 30s);
  EXPECT_EQ(applied.last_change_outcome, msg::ChangeOutcome::kApplied)
      << applied.last_change_detail;
  EXPECT_NE(applied.last_change_detail.find("rotated the body by 0.100 rad"), std::string::npos)
      << applied.last_change_detail;
  EXPECT_NE(applied.last_change_detail.find("at robot time"), std::string::npos);
  EXPECT_EQ(applied.backend, "sim");
  // With the body turned left by one step, one left step now reaches the goal.
  msg::HeadCommand left;
  left.kind = msg::HeadCommandKind::kStep;
  left.direction = msg::Direction::kLeft;
  const auto result = link.Execute(left, 30s);
  EXPECT_TRUE(vision::IsGoal(encoder.Encode(result.frame)));

  msg::EnvironmentChange unknown;
  unknown.kind = msg::EnvironmentChangeKind::kScenario;
  unknown.scenario = "no-such-scenario";
  const msg::ServerStatus refused = link.RequestEnvironmentChange(unknown, 30s);
  EXPECT_EQ(refused.last_change_outcome, msg::ChangeOutcome::kRejected);
  EXPECT_NE(refused.last_change_detail.find("unknown scenario"), std::string::npos)
      << refused.last_change_detail;
  StopServer(*server);
}

TEST_F(SimServerTest, BadScenarioFileStopsTheServerWithItsName) {
  const std::string path = OutputPrefix("bad") + ".scenario";
  { std::ofstream(path) << "naoxcs-scenario 1\nname = bad\n[target]\nradius_m = huge\n"; }
  const auto server = StartServer({"--backend", "sim", "--scenario", path});
  const auto code = server->WaitExit(kSessionBound);
  ASSERT_TRUE(code.has_value()) << "server kept running with a bad scenario";
  EXPECT_NE(*code, 0);
  EXPECT_NE(server->ReadStderr().find(path + ":4: 'radius_m' needs a number"), std::string::npos)
      << Describe(*server);
  std::filesystem::remove(path);
}

// A rogue participant asks for files by path: each is refused unread, without its content in the
// status, and the server goes on serving (a FIFO would block it, /dev/zero would grow it).
TEST_F(SimServerTest, ScenarioPathsOverTheWireAreRefusedUnread) {
  const std::string secret = OutputPrefix("secret") + ".scenario";
  { std::ofstream(secret) << "secret-first-line:x:0:0\n"; }
  const std::string fifo = OutputPrefix("fifo") + ".scenario";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto server = StartSimServer("two-left");
  client::DdsLinkOptions link_options;
  link_options.connect_timeout = 30s;
  client::DdsRobotLink link(link_options);
  for (const std::string& path :
       {secret, fifo, std::string("/dev/zero"), std::string("/etc/passwd")}) {
    msg::EnvironmentChange change;
    change.kind = msg::EnvironmentChangeKind::kScenario;
    change.scenario = path;
    const msg::ServerStatus status = link.RequestEnvironmentChange(change, 30s);
    EXPECT_EQ(status.last_change_outcome, msg::ChangeOutcome::kRejected) << path;
    EXPECT_NE(status.last_change_detail.find("never a path"), std::string::npos)
        << status.last_change_detail;
    EXPECT_EQ(status.last_change_detail.find("secret"), std::string::npos)
        << status.last_change_detail;
    EXPECT_EQ(status.last_change_detail.find("root"), std::string::npos)
        << status.last_change_detail;
  }
  StopServer(*server);
  std::filesystem::remove(secret);
  std::filesystem::remove(fifo);
}

// A device on the server's own command line is refused at once instead of read without end.
TEST_F(SimServerTest, ADeviceAsTheScenarioFileStopsTheServerAtOnce) {
  ChildProcess server({Binary("naoxcs-server"), "--backend", "sim", "--scenario", "/dev/zero"},
                      OutputPrefix("server"));
  const auto code = server.WaitExit(kSessionBound);
  if (!code.has_value()) server.Signal(SIGKILL);
  ASSERT_TRUE(code.has_value()) << "naoxcs-server --scenario /dev/zero kept running";
  EXPECT_NE(*code, 0);
  EXPECT_NE(server.ReadStderr().find("/dev/zero: not a regular file"), std::string::npos)
      << Describe(server);
}

}  // namespace
}  // namespace naoxcs::testing
