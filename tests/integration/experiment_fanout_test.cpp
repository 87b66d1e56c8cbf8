// experiment --robots over several sim servers: the same records as over one, and a server that
// vanishes mid-run costs nothing but a redo.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "client/link/dds_robot_link.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// Generous for a sanitizer build on a busy 2-core machine; the runs take seconds.
constexpr auto kBound = 180s;
// One condition of Table II, few runs: small enough for a test, several runs per server.
const std::vector<std::string> kPreset = {"--preset",         "table2", "--condition",
                                          "consistent-paper", "--seed", "5"};

std::map<std::string, std::string> TrialFiles(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (entry.path().filename() != "trials.csv") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    files[fs::relative(entry.path(), out).string()] = text.str();
  }
  return files;
}

class ExperimentFanOutTest : public ServerFixture {
 protected:
  static std::unique_ptr<ChildProcess> Sim(const std::string& name,
                                           std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"--backend", "sim", "--robot-name", name};
    args.insert(args.end(), extra.begin(), extra.end());
    return StartServer(std::move(args));
  }
  // Runs the experiment with `args`; its JSON figures.
  static nlohmann::json Experiment(const fs::path& out, const std::string& runs,
                                   std::vector<std::string> args) {
    std::vector<std::string> argv = {
        Binary("naoxcs-client"), "experiment", "--runs",      runs,  "--out", out.string(),
        "--no-progress",         "--json",     "--log-level", "warn"};
    argv.insert(argv.end(), kPreset.begin(), kPreset.end());
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess client(argv, OutputPrefix("experiment-" + out.filename().string()));
    const auto code = client.WaitExit(kBound);
    EXPECT_TRUE(code.has_value()) << Describe(client);
    EXPECT_EQ(code.value_or(-1), 0) << Describe(client);
    if (!code || *code != 0) return nlohmann::json();
    return nlohmann::json::parse(client.ReadStdout());
  }
};

TEST_F(ExperimentFanOutTest, ThreeServersWriteTheSameTrialsAsOne) {
  auto a = Sim("fan-a");
  auto b = Sim("fan-b");
  auto c = Sim("fan-c");
  const fs::path one = OutputPrefix("one");
  const fs::path three = OutputPrefix("three");
  const auto alone = Experiment(one, "4", {"--robot", "fan-a"});
  const auto spread = Experiment(three, "4", {"--robots", "all"});
  ASSERT_FALSE(alone.is_null());
  ASSERT_FALSE(spread.is_null());
  EXPECT_EQ(spread["robots"].size(), 3u) << spread.dump();
  EXPECT_TRUE(spread["reassigned"].empty()) << spread.dump();
  const auto expected = TrialFiles(one);
  ASSERT_EQ(expected.size(), 4u);
  EXPECT_EQ(TrialFiles(three), expected) << "a run's records depend on the server that ran it";
}

TEST_F(ExperimentFanOutTest, AServerKilledMidRunHasItsRunRedoneElsewhere) {
  // Both paced (a 2 s move takes 50 ms, a run a few seconds): unpaced, a run takes a fraction of
  // a second, so "keep" could finish every run before "doomed" has opened its link, or a run
  // could end between the status seen and the kill. The pace changes only wall time, not the
  // simulated clock the trials are recorded in.
  auto a = Sim("keep", {"--realtime", "40"});
  auto b = Sim("doomed", {"--realtime", "40"});
  const fs::path reference = OutputPrefix("reference");
  ASSERT_FALSE(Experiment(reference, "3", {"--robot", "keep"}).is_null());

  const fs::path out = OutputPrefix("survived");
  std::vector<std::string> argv = {
      Binary("naoxcs-client"), "experiment", "--runs",      "3",    "--out",    out.string(),
      "--no-progress",         "--json",     "--log-level", "warn", "--robots", "all"};
  argv.insert(argv.end(), kPreset.begin(), kPreset.end());
  ChildProcess client(argv, OutputPrefix("experiment-survived"));
  // Kill "doomed" once it is executing a run's commands: its run is then half done.
  client::DdsRobotLink watch(client::DdsLinkOptions{0, 60s, {}, "doomed"});
  const auto running = watch.AwaitStatus(
      [](const msg::ServerStatus& s) { return s.busy && s.commands_received > 20; }, kBound);
  ASSERT_TRUE(running.has_value()) << Describe(client);
  b->Signal(SIGKILL);

  const auto code = client.WaitExit(kBound);
  ASSERT_TRUE(code.has_value()) << Describe(client);
  ASSERT_EQ(*code, 0) << Describe(client);
  const auto figures = nlohmann::json::parse(client.ReadStdout());
  ASSERT_EQ(figures["reassigned"].size(), 1u) << figures.dump();
  EXPECT_NE(figures["reassigned"][0].get<std::string>().find("robot 'doomed' vanished"),
            std::string::npos);
  EXPECT_EQ(TrialFiles(out), TrialFiles(reference)) << "the redone run differs";
  std::ifstream report(out / "report.md");
  std::ostringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("1 runs were reassigned"), std::string::npos) << text.str();
}

}  // namespace
}  // namespace naoxcs::testing
