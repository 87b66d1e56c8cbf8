// naoxcs-server and naoxcs-client on two test hosts (network namespaces) joined by a plain link
// or by frame_relay's impaired one: every experiment's trials.csv must equal the same seed's run
// with no network at all, byte for byte.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/integration/network/host_session.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

constexpr std::uint64_t kSeed = 11;

class LinkConditionsTest : public TestHostsTest {
 protected:
  // The relay's counters, printed when it stops.
  static nlohmann::json StopRelay(ChildProcess& relay) {
    relay.Signal(SIGTERM);
    EXPECT_EQ(relay.WaitExit(HostSession::kStartBound), 0) << Describe(relay);
    return nlohmann::json::parse(relay.ReadStdout());
  }
};

TEST_F(LinkConditionsTest, PlainLinkProbeAndExperiment) {
  HostSession session(TestHosts::Layout::kDirect, tag_);
  session.StartServer();
  const auto out = FreshFolder("out");
  session.RunExperiment(out, kSeed);
  EXPECT_EQ(HostSession::TrialsOf(out), HostSession::ReferenceTrials(kSeed));

  auto probe = session.StartClient(
      {"probe", "--steps", "200", "--json", "--connect-timeout-ms", "30000"}, 0, "probe");
  ASSERT_EQ(probe->WaitExit(HostSession::kRunBound), 0) << Describe(*probe);
  const auto figures = nlohmann::json::parse(probe->ReadStdout());
  EXPECT_EQ(figures["steps"], 200);
  EXPECT_EQ(figures["round_trip"]["count"], 200);
  EXPECT_EQ(figures["malformed_samples"], 0);
  EXPECT_EQ(figures["server"]["backend"], "sim");
}

// Cyclone drops 5% of the datagrams each side sends (Internal/Test/XmitLossiness).
TEST_F(LinkConditionsTest, FivePercentLossGivesTheSameTrials) {
  HostSession session(TestHosts::Layout::kDirect, tag_);
  session.StartServer(50);
  const auto out = FreshFolder("out");
  session.RunExperiment(out, kSeed, 50);
  EXPECT_EQ(HostSession::TrialsOf(out), HostSession::ReferenceTrials(kSeed));
}

TEST_F(LinkConditionsTest, DelayWithReorderingGivesTheSameTrials) {
  HostSession session(TestHosts::Layout::kRelayed, tag_);
  ChildProcess& relay = session.StartRelay({.delay_ms = 20, .reorder = 0.25});
  session.StartServer();
  const auto out = FreshFolder("out");
  session.RunExperiment(out, kSeed);
  EXPECT_EQ(HostSession::TrialsOf(out), HostSession::ReferenceTrials(kSeed));
  const auto counters = StopRelay(relay);
  EXPECT_GT(counters["overtaking"].get<int>(), 0) << counters.dump();
  EXPECT_GT(counters["forwarded"].get<int>(), 1000) << counters.dump();
}

TEST_F(LinkConditionsTest, ThirtyPercentLossGivesTheSameTrials) {
  HostSession session(TestHosts::Layout::kRelayed, tag_);
  ChildProcess& relay = session.StartRelay({.loss = 0.30});
  session.StartServer();
  const auto out = FreshFolder("out");
  session.RunExperiment(out, kSeed);
  EXPECT_EQ(HostSession::TrialsOf(out), HostSession::ReferenceTrials(kSeed));
  const auto counters = StopRelay(relay);
  EXPECT_GT(counters["lost"].get<int>(), 100) << counters.dump();
}

}  // namespace
}  // namespace naoxcs::testing
