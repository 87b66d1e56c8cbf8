// naoxcs-server secured with a keystore made by scripts/make-keystore.sh, and participants with
// and without the right credentials against it (loopback, this process's own discovery tag).
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "client/link/dds_robot_link.hpp"
#include "common/dds/dds_error.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/security_config.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/dds_test_environment.hpp"
#include "tests/integration/child_process.hpp"
#include "tests/security/forked_participant.hpp"
#include "tests/security/test_keystore.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

// Generous for a sanitizer build on a busy 2-core machine: the secured handshake of a healthy
// run takes well under a second.
constexpr auto kConnectBound = 60s;
constexpr auto kExitBound = 30s;
constexpr auto kStepBound = 20s;
constexpr const char* kRobot = "secured";

std::string Binary(const char* name) {
  return std::string(NAOXCS_BINARY_DIR) + "/bin/" + name;
}

std::string OutputPrefix(const char* name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(NAOXCS_BINARY_DIR) + "/tests/security/" + info->name() + "-" + name + "-" +
         std::to_string(::getpid());
}

std::string Describe(const ChildProcess& process) {
  return "stdout:\n" + process.ReadStdout() + "\nstderr:\n" + process.ReadStderr();
}

void Replace(const std::filesystem::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  std::size_t at = content.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << file;
  for (; at != std::string::npos; at = content.find(from, at + to.size())) {
    content.replace(at, from.size(), to);
  }
  std::ofstream(file, std::ios::trunc) << content;
}

msg::HeadCommand Look(double yaw_rad) {
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kSetAngles;
  command.speed_rad_per_s = 1.0;
  command.target = {yaw_rad, 0.1};
  return command;
}

class SecureDdsTest : public ::testing::Test {
 protected:
  SecureDdsTest() { IsolateDds(); }
  ~SecureDdsTest() override { dds::SetDefaultSecurity(std::nullopt); }

  dds::SecurityConfig Identity(const std::string& name) const { return {keystore_.dir(), name}; }

  std::unique_ptr<ChildProcess> StartServer() {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{Binary("naoxcs-server"), "--backend", "mock", "--security",
                                 keystore_.dir().string(), "--identity", "server", "--robot-name",
                                 kRobot},
        OutputPrefix("server"));
  }

  /// The controlling client's lockstep link, secured as "controller".
  std::unique_ptr<client::DdsRobotLink> Controller() {
    dds::SetDefaultSecurity(Identity("controller"));
    return std::make_unique<client::DdsRobotLink>(client::DdsLinkOptions{0, kConnectBound, {}});
  }

  /// The server's commands_received once its status reports at least `at_least`.
  static std::uint64_t CommandsReceived(client::DdsRobotLink& link, std::uint64_t at_least) {
    const auto status = link.AwaitStatus(
        [&](const msg::ServerStatus& s) { return s.commands_received >= at_least; }, kStepBound);
    EXPECT_TRUE(status.has_value()) << "no server_status with commands_received >= " << at_least;
    return status ? status->commands_received : 0;
  }

  TestKeystore keystore_;
};

TEST_F(SecureDdsTest, SecuredServerAndClientRunLockstep) {
  auto server = StartServer();
  ChildProcess client(
      {Binary("naoxcs-client"), "probe", "--steps", "50", "--connect-timeout-ms", "60000", "--json",
       "--security", keystore_.dir().string(), "--identity", "controller"},
      OutputPrefix("client"));
  const auto code = client.WaitExit(kConnectBound + kExitBound);
  ASSERT_TRUE(code.has_value()) << "client did not finish\n" << Describe(client);
  ASSERT_EQ(*code, 0) << Describe(client) << "\nserver " << Describe(*server);
  const auto figures = nlohmann::json::parse(client.ReadStdout());
  EXPECT_EQ(figures["steps"], 50);
  EXPECT_EQ(figures["round_trip"]["count"], 50);
  EXPECT_EQ(figures["malformed_samples"], 0);
  EXPECT_GE(figures["server"]["commands_received"].get<int>(), 50);

  server->Signal(SIGTERM);
  const auto server_code = server->WaitExit(kExitBound);
  ASSERT_TRUE(server_code.has_value()) << "server ignored SIGTERM";
  EXPECT_EQ(*server_code, 0) << Describe(*server);
}

TEST_F(SecureDdsTest, ParticipantWithoutCredentialsSeesNothingAndMovesNothing) {
  auto server = StartServer();
  // An unsecured participant that reads the camera and status and writes a command every 10 ms,
  // numbered like the controller's, until told to stop.
  ForkedParticipant rogue([](int stop_fd) {
    dds::Participant participant(0, std::nullopt);
    const dds::Partition robot(participant, dds::RobotPartition(kRobot));
    dds::Topic<msg::CameraFrame> camera(participant);
    dds::Topic<msg::ServerStatus> status(participant);
    dds::Topic<msg::HeadCommand> commands(participant);
    dds::Reader<msg::CameraFrame> frames(robot, camera);
    dds::Reader<msg::ServerStatus> statuses(robot, status);
    dds::Writer<msg::HeadCommand> writer(robot, commands);
    std::size_t frames_seen = 0, statuses_seen = 0, matched = 0;
    std::uint64_t written = 0;
    pollfd stop{stop_fd, POLLIN, 0};
    for (std::uint64_t seq = 1; ::poll(&stop, 1, 10) == 0 && seq < 100000; ++seq) {
      msg::HeadCommand command = Look(-1.0);
      command.seq = seq;
      writer.Write(command);
      ++written;
      frames_seen += frames.Take().samples.size();
      statuses_seen += statuses.Take().samples.size();
      matched =
          std::max<std::size_t>(matched, writer.matched() + frames.matched() + statuses.matched());
    }
    return nlohmann::json{{"written", written},
                          {"matched", matched},
                          {"frames", frames_seen},
                          {"statuses", statuses_seen}}
        .dump();
  });
  rogue.Go();

  auto controller = Controller();
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(controller->Execute(Look(0.1 * i), kStepBound).state.status, msg::CommandStatus::kOk);
  }
  const auto report = nlohmann::json::parse(rogue.Finish(kExitBound));
  // By now the controller has discovered, matched and exchanged samples with the server ten
  // times over while the rogue wrote all along; the rogue got nothing in the same time.
  EXPECT_GT(report["written"].get<int>(), 0) << report;
  EXPECT_EQ(report["matched"], 0) << report;
  EXPECT_EQ(report["frames"], 0) << report;
  EXPECT_EQ(report["statuses"], 0) << report;
  const std::uint64_t sent = controller->counters().commands_sent;
  EXPECT_EQ(CommandsReceived(*controller, sent), sent)
      << "the server counted commands the controller did not send";
}

TEST_F(SecureDdsTest, WatcherReadsButCannotCommand) {
  auto server = StartServer();
  ForkedParticipant watcher([this](int) {
    dds::Participant participant(0, Identity("watcher"));
    const dds::Partition robot(participant, dds::RobotPartition(kRobot));
    dds::Topic<msg::CameraFrame> camera(participant);
    dds::Reader<msg::CameraFrame> frames(robot, camera);
    const bool matched = frames.WaitForWriters(1, kConnectBound);
    // The camera is transient-local: the frame answering the controller's command is there.
    std::size_t seen = 0;
    const auto deadline = std::chrono::steady_clock::now() + kStepBound;
    while (matched && seen == 0 && std::chrono::steady_clock::now() < deadline) {
      seen = frames.Take().samples.size();
      if (seen == 0) std::this_thread::sleep_for(10ms);
    }
    // Its permissions grant no publication: Cyclone refuses the topic (or the writer).
    dds_return_t refused = 0;
    try {
      dds::Topic<msg::HeadCommand> commands(participant);
      dds::Writer<msg::HeadCommand> writer(robot, commands);
    } catch (const dds::DdsError& e) {
      refused = e.code();
    }
    // Nor can it open a lockstep link, which writes commands.
    std::string link_error;
    try {
      dds::SetDefaultSecurity(Identity("watcher"));
      client::DdsRobotLink link(client::DdsLinkOptions{0, 5s, {}});
    } catch (const dds::DdsError& e) {
      link_error = e.what();
    }
    return nlohmann::json{
        {"matched", matched}, {"frames", seen}, {"refused", refused}, {"link_error", link_error}}
        .dump();
  });
  auto controller = Controller();
  ASSERT_EQ(controller->Execute(Look(0.3), kStepBound).state.status, msg::CommandStatus::kOk);
  watcher.Go();
  const auto report = nlohmann::json::parse(watcher.Finish(kConnectBound + kExitBound));
  EXPECT_EQ(report["matched"], true) << "the watcher never matched the camera: " << report;
  EXPECT_GT(report["frames"].get<int>(), 0) << report;
  EXPECT_EQ(report["refused"], DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) << report;
  EXPECT_NE(report["link_error"].get<std::string>().find("Not Allowed By Security"),
            std::string::npos)
      << report;

  const std::uint64_t sent = controller->counters().commands_sent;
  EXPECT_EQ(CommandsReceived(*controller, sent), sent);
}

TEST_F(SecureDdsTest, TamperedPermissionsAreRefused) {
  // A watcher that edits its signed permissions to grant itself what the controller may write.
  const auto tampered = keystore_.Copy("tampered");
  Replace(tampered / "watcher.permissions.p7s", "<subscribe>", "<publish>");
  Replace(tampered / "watcher.permissions.p7s", "</subscribe>", "</publish>");
  try {
    dds::Participant participant(0, dds::SecurityConfig{tampered, "watcher"});
    ADD_FAILURE() << "a participant was created with a tampered permissions document";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("identity 'watcher'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("DDS Security refused"), std::string::npos) << e.what();
  }

  // The server refuses to start on a tampered keystore, with the reason, and exits 1.
  Replace(tampered / "server.permissions.p7s", "naoxcs/camera", "naoxcs/cameraa");
  ChildProcess server({Binary("naoxcs-server"), "--backend", "mock", "--security",
                       tampered.string(), "--identity", "server"},
                      OutputPrefix("server"));
  const auto code = server.WaitExit(kExitBound);
  ASSERT_TRUE(code.has_value()) << "server kept running on a tampered keystore";
  EXPECT_EQ(*code, 1) << Describe(server);
  EXPECT_NE(server.ReadStderr().find("DDS Security refused"), std::string::npos)
      << Describe(server);
}

TEST_F(SecureDdsTest, StolenPermissionsDoNotFitAnotherIdentity) {
  // A validly signed document, but it names the controller's certificate, not the watcher's.
  const auto stolen = keystore_.Copy("stolen");
  std::filesystem::copy_file(stolen / "controller.permissions.p7s",
                             stolen / "watcher.permissions.p7s",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_THROW(dds::Participant(0, dds::SecurityConfig{stolen, "watcher"}), dds::DdsError);
}

// The same seeded experiment secured (sim server and controller with the keystore, over DDS)
// and without any network (in-process): the security plugins must not change what is learned.
TEST_F(SecureDdsTest, SecuredExperimentLearnsWhatAnUnsecuredOneLearns) {
  ChildProcess server({Binary("naoxcs-server"), "--backend", "sim", "--security",
                       keystore_.dir().string(), "--identity", "server", "--robot-name", kRobot},
                      OutputPrefix("server"));
  const std::filesystem::path secured = OutputPrefix("secured-out");
  const std::filesystem::path plain = OutputPrefix("in-process-out");
  std::filesystem::remove_all(secured);
  std::filesystem::remove_all(plain);
  const std::vector<std::string> experiment{
      Binary("naoxcs-client"), "experiment",       "--preset", "table2", "--runs",       "1",
      "--condition",           "consistent-paper", "--seed",   "11",     "--no-progress"};
  std::vector<std::string> over_dds = experiment;
  over_dds.insert(over_dds.end(),
                  {"--out", secured.string(), "--link", "dds", "--connect-timeout-ms", "60000",
                   "--security", keystore_.dir().string(), "--identity", "controller"});
  ChildProcess client(over_dds, OutputPrefix("client"));
  const auto code = client.WaitExit(kConnectBound + 4 * kExitBound);
  ASSERT_TRUE(code.has_value()) << "the secured experiment did not finish\n" << Describe(client);
  ASSERT_EQ(*code, 0) << Describe(client) << "\nserver " << Describe(server);

  std::vector<std::string> in_process = experiment;
  in_process.insert(in_process.end(),
                    {"--out", plain.string(), "--link", "inprocess", "--backend", "sim"});
  ChildProcess reference(in_process, OutputPrefix("reference"));
  const auto reference_code = reference.WaitExit(4 * kExitBound);
  ASSERT_TRUE(reference_code.has_value()) << "the in-process run did not finish";
  ASSERT_EQ(*reference_code, 0) << Describe(reference);

  const auto trials = [](const std::filesystem::path& out) {
    std::ifstream in(out / "consistent-paper" / "run-01" / "trials.csv");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const std::string secured_trials = trials(secured);
  ASSERT_FALSE(secured_trials.empty()) << "no trials.csv under " << secured;
  EXPECT_EQ(secured_trials, trials(plain));
  server.Signal(SIGTERM);
  EXPECT_TRUE(server.WaitExit(kExitBound).has_value()) << "server ignored SIGTERM";
}

TEST_F(SecureDdsTest, MissingKeystoreIsAUsageError) {
  ChildProcess server({Binary("naoxcs-server"), "--backend", "mock", "--security",
                       (keystore_.dir() / "nowhere").string()},
                      OutputPrefix("server"));
  const auto code = server.WaitExit(kExitBound);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 2) << Describe(server);
  EXPECT_NE(server.ReadStderr().find("keystore="), std::string::npos) << Describe(server);

  ChildProcess client({Binary("naoxcs-client"), "probe", "--security", keystore_.dir().string(),
                       "--identity", "nobody"},
                      OutputPrefix("client"));
  const auto client_code = client.WaitExit(kExitBound);
  ASSERT_TRUE(client_code.has_value());
  EXPECT_EQ(*client_code, 2) << Describe(client);
  EXPECT_NE(client.ReadStderr().find("nobody.cert.pem"), std::string::npos) << Describe(client);
}

}  // namespace
}  // namespace naoxcs::testing
