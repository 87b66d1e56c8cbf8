// Many robots on one domain: servers with names, clients that choose one, one controller each.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "client/link/dds_robot_link.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

// Generous for a sanitizer build on a busy 2-core machine; each step takes well under a second.
constexpr auto kBound = 60s;

class FleetTest : public ServerFixture {
 protected:
  static std::unique_ptr<ChildProcess> StartSim(const std::string& name,
                                                const std::string& scenario) {
    return StartServer({"--backend", "sim", "--robot-name", name, "--scenario", scenario});
  }

  // Runs `naoxcs-client observe --json` with `extra`; its JSON when it exits 0, else null (and
  // its exit code and stderr in `code_out` and `err`).
  static nlohmann::json Observe(const std::vector<std::string>& extra, int* code_out = nullptr,
                                std::string* err = nullptr) {
    std::vector<std::string> args = {Binary("naoxcs-client"), "observe", "--connect-timeout-ms",
                                     "30000", "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    ChildProcess client(args, OutputPrefix("observe"));
    const auto code = client.WaitExit(kBound);
    EXPECT_TRUE(code.has_value()) << Describe(client);
    if (code_out) *code_out = code.value_or(-1);
    if (err) *err = client.ReadStderr();
    if (!code || *code != 0) return nlohmann::json();
    return nlohmann::json::parse(client.ReadStdout());
  }
};

TEST_F(FleetTest, EachRobotIsObservedByNameAndWithoutANameTheClientRefusesWithTheList) {
  auto a = StartSim("sim-a", "two-left");
  auto b = StartSim("sim-b", "three-right");
  // The same moves in each world: the target is two steps left only in sim-a's.
  const auto in_a = Observe({"--robot", "sim-a", "--moves", "left,left"});
  const auto in_b = Observe({"--robot", "sim-b", "--moves", "left,left"});
  ASSERT_FALSE(in_a.is_null());
  ASSERT_FALSE(in_b.is_null());
  EXPECT_EQ(in_a["robot"], "sim-a");
  EXPECT_EQ(in_a["scenario"], "two-left");
  EXPECT_EQ(in_b["robot"], "sim-b");
  EXPECT_EQ(in_b["scenario"], "three-right");
  EXPECT_EQ(in_a["steps"].back()["reward"], 1000.0) << in_a.dump();
  EXPECT_NE(in_b["steps"].back()["reward"], 1000.0) << in_b.dump();

  int code = 0;
  std::string err;
  Observe({}, &code, &err);
  EXPECT_EQ(code, 1) << err;
  EXPECT_NE(err.find("2 robots on domain 0: sim-a (sim), sim-b (sim); choose one with --robot"),
            std::string::npos)
      << err;
}

TEST_F(FleetTest, ASecondServerWithTheSameNameRefusesNamingTheFirst) {
  auto first = StartSim("twin", "two-left");
  client::DdsRobotLink watch(client::DdsLinkOptions{0, kBound, {}, "twin"});  // first is up
  ChildProcess second({Binary("naoxcs-server"), "--backend", "mock", "--robot-name", "twin"},
                      OutputPrefix("second"));
  const auto code = second.WaitExit(kBound);
  ASSERT_TRUE(code.has_value()) << "the second server did not refuse";
  EXPECT_NE(*code, 0);
  const std::string err = second.ReadStderr();
  EXPECT_NE(err.find("robot name 'twin' is taken"), std::string::npos) << err;
  EXPECT_NE(err.find("pid " + std::to_string(first->pid())), std::string::npos) << err;
  EXPECT_NE(err.find("scenario two-left"), std::string::npos) << err;
}

TEST_F(FleetTest, TwoUnnamedServersOnOneHostGetDistinctNames) {
  auto first = StartServer({"--backend", "mock"});
  client::DdsRobotLink watch(client::DdsLinkOptions{0, kBound, {}});  // the only one, so far
  auto second = StartServer({"--backend", "mock"});
  const std::string suffix = "-" + std::to_string(second->pid());
  client::DdsLinkOptions named{0, kBound, {}};
  named.robot = watch.robot_name() + suffix;
  client::DdsRobotLink other(named);
  EXPECT_EQ(other.LatestStatus()->robot_name, watch.robot_name() + suffix);
}

// `naoxcs-client probe` of the lease tests' robot "solo", for `steps` steps.
std::vector<std::string> ProbeOfSolo(const std::string& steps) {
  return {Binary("naoxcs-client"), "probe", "--robot", "solo", "--steps", steps,
          "--connect-timeout-ms",  "30000"};
}

// The holder is killed (no goodbye): its claim's liveliness lapses after 1 s and the server
// frees the lease at its next look (every 250 ms at most); 3 s bounds that with margin.
TEST_F(FleetTest, AKilledControllerReleasesTheLease) {
  auto server = StartServer({"--backend", "mock", "--robot-name", "solo"});
  ChildProcess probe(ProbeOfSolo("100000000"), OutputPrefix("probe"));
  client::DdsRobotLink watch(client::DdsLinkOptions{0, kBound, {}, "solo"});
  const auto busy = watch.AwaitStatus([](const msg::ServerStatus& s) { return s.busy; }, kBound);
  ASSERT_TRUE(busy.has_value()) << Describe(probe);
  EXPECT_NE(busy->lease_holder.find("probe on "), std::string::npos) << busy->lease_holder;
  EXPECT_NE(busy->lease_holder.find("pid " + std::to_string(probe.pid())), std::string::npos);

  // A second controller is refused, naming the holder.
  ChildProcess second(ProbeOfSolo("1"), OutputPrefix("second"));
  const auto second_code = second.WaitExit(kBound);
  ASSERT_TRUE(second_code.has_value());
  EXPECT_NE(*second_code, 0);
  EXPECT_NE(second.ReadStderr().find("is controlled by probe on "), std::string::npos)
      << Describe(second);

  probe.Signal(SIGKILL);
  const auto freed = watch.AwaitStatus([](const msg::ServerStatus& s) { return !s.busy; }, 3000ms);
  EXPECT_TRUE(freed.has_value()) << "the lease of a killed client was not released within 3 s";
}

// A controller started at once after the holder was killed (or after a holder whose goodbye was
// lost on a lossy link) finds the lease still held: it keeps its claim alive for the holder's
// liveliness period, with margin (DdsRobotLink::AcquireLease), and gets the lease, instead of
// being refused by a holder that is gone.
TEST_F(FleetTest, AControllerStartedRightAfterTheHolderDiedGetsTheLease) {
  auto server = StartServer({"--backend", "mock", "--robot-name", "solo"});
  ChildProcess probe(ProbeOfSolo("100000000"), OutputPrefix("probe"));
  client::DdsRobotLink watch(client::DdsLinkOptions{0, kBound, {}, "solo"});
  ASSERT_TRUE(watch.AwaitStatus([](const msg::ServerStatus& s) { return s.busy; }, kBound))
      << Describe(probe);
  probe.Signal(SIGKILL);
  ChildProcess next(ProbeOfSolo("3"), OutputPrefix("next"));
  const auto code = next.WaitExit(kBound);
  ASSERT_TRUE(code.has_value()) << Describe(next);
  EXPECT_EQ(*code, 0) << Describe(next);
  EXPECT_EQ(next.ReadStderr().find("is controlled by"), std::string::npos) << Describe(next);
}

}  // namespace
}  // namespace naoxcs::testing
