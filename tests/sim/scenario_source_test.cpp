// Where a scenario may come from: names over the wire, regular files of bounded size from the
// command line, and errors that never quote a file that is not a scenario.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include "sim/scenario_file.hpp"
#include "sim/simulated_robot.hpp"
#include "tests/sim/temp_directory.hpp"

namespace naoxcs::sim {
namespace {

class ScenarioSourceTest : public ::testing::Test {
 protected:
  // The error LoadScenario() throws for `name_or_path`, or "" if it loaded.
  static std::string ErrorOf(const std::string& name_or_path) {
    try {
      LoadScenario(name_or_path);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }

  // The detail of refusing a scenario change to `scenario` over the wire, or "" if it applied.
  static std::string WireErrorOf(const std::string& scenario) {
    SimulatedRobot robot(SimulatedRobotConfig{}, LoadScenario("two-left"));
    msg::EnvironmentChange change;
    change.kind = msg::EnvironmentChangeKind::kScenario;
    change.scenario = scenario;
    try {
      robot.ApplyChange(change);
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(robot.world().scenario().name, "two-left") << "a refused change changed the world";
      return e.what();
    }
    return "";
  }

  testing::TempDirectory temp_{"scenario-source"};
  const std::filesystem::path& dir_ = temp_.path();
};

TEST_F(ScenarioSourceTest, NamesAreLowerCaseWordsAndDashes) {
  EXPECT_TRUE(IsScenarioName("two-left"));
  EXPECT_TRUE(IsScenarioName("a"));
  EXPECT_TRUE(IsScenarioName(std::string(kMaxScenarioNameLength, 'x')));
  EXPECT_FALSE(IsScenarioName(""));
  EXPECT_FALSE(IsScenarioName(std::string(kMaxScenarioNameLength + 1, 'x')));
  for (const char* bad : {"../two-left", "/etc/passwd", "two-left.scenario", "Two-Left", "a b",
                          "two_left", "..", "x\n"}) {
    EXPECT_FALSE(IsScenarioName(bad)) << bad;
  }
}

TEST_F(ScenarioSourceTest, OverTheWireOnlyNamesAreAccepted) {
  EXPECT_EQ(WireErrorOf("three-right"), "");
  // A path is refused even when it names a shipped scenario file, and so is a secret's path.
  const std::string shipped = (ScenarioDirectory() / "three-right.scenario").string();
  const std::string secret_path = (dir_ / "secret.scenario").string();
  std::ofstream(secret_path) << "root-secret-line:x:0:0\n";
  for (const std::string& path :
       {shipped, secret_path, std::string("/etc/passwd"), std::string("/dev/zero"),
        std::string("../scenarios/two-left"), std::string("secret.scenario")}) {
    const std::string error = WireErrorOf(path);
    ASSERT_NE(error, "") << path << " was loaded over the wire";
    EXPECT_NE(error.find("never a path"), std::string::npos) << error;
    EXPECT_EQ(error.find(path), std::string::npos) << "the refused text is quoted: " << error;
    EXPECT_EQ(error.find("root"), std::string::npos) << error;
  }
  // A huge name is refused without being echoed back into the server's status.
  const std::string error = WireErrorOf(std::string(1 << 20, 'a'));
  EXPECT_LT(error.size(), 1000u) << "the error quotes the name";
}

TEST_F(ScenarioSourceTest, ErrorsNeverQuoteAFileThatIsNotAScenario) {
  const auto path = dir_ / "passwd";
  std::ofstream(path) << "root-secret-line:x:0:0:root:/root:/bin/bash\nsecond line\n";
  const std::string error = ErrorOf(path.string());
  EXPECT_NE(error.find("not a scenario file"), std::string::npos) << error;
  EXPECT_EQ(error.find("secret"), std::string::npos) << "the file's content leaked: " << error;
  if (std::filesystem::is_regular_file("/etc/passwd")) {
    std::ifstream passwd("/etc/passwd");
    std::string first;
    std::getline(passwd, first);
    const std::string passwd_error = ErrorOf("/etc/passwd");
    EXPECT_NE(passwd_error, "");
    if (!first.empty()) {
      EXPECT_EQ(passwd_error.find(first), std::string::npos) << passwd_error;
    }
  }
}

TEST_F(ScenarioSourceTest, DevicesDirectoriesAndLargeFilesAreRefused) {
  // /dev/zero would otherwise be read until memory runs out.
  const std::string zero = ErrorOf("/dev/zero");
  EXPECT_NE(zero.find("not a regular file"), std::string::npos) << zero;
  EXPECT_NE(ErrorOf(dir_.string() + "/").find("not a regular file"), std::string::npos);
  const auto big = dir_ / "big.scenario";
  {
    std::ofstream out(big);
    out << "naoxcs-scenario 1\n" << std::string(kMaxScenarioFileBytes, '#') << "\n";
  }
  const std::string error = ErrorOf(big.string());
  EXPECT_NE(error.find("more than the limit"), std::string::npos) << error;
}

TEST_F(ScenarioSourceTest, AFifoIsRefusedWithoutWaitingForAWriter) {
  const auto fifo = dir_ / "pipe.scenario";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto load = std::async(std::launch::async, [&] { return ErrorOf(fifo.string()); });
  if (load.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    // Let the blocked reader go (it sees end of file) so the test ends, then fail.
    const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (writer >= 0) ::close(writer);
    load.wait();
    FAIL() << "loading a FIFO blocked for 10 s waiting for a writer";
  }
  EXPECT_NE(load.get().find("not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace naoxcs::sim
