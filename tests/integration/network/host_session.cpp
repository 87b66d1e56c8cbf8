#include "tests/integration/network/host_session.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <utility>

#include "tests/dds/dds_test_environment.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {

void TestHostsTest::SetUp() {
  if (const std::string why = TestHosts::WhyUnavailable(); !why.empty()) {
    GTEST_SKIP() << "SKIPPED, NOT RUN: " << why;
  }
  tag_ = IsolateDds();
}

std::filesystem::path FreshFolder(const std::string& what) {
  const std::filesystem::path dir = OutputPrefix(what);
  std::filesystem::remove_all(dir);
  return dir;
}

std::string ReadWhole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

HostSession::HostSession(TestHosts::Layout layout, const std::string& tag)
    : hosts_(std::make_unique<TestHosts>(layout, tag)) {}

ChildProcess& HostSession::StartServer(int xmit_loss_permille) {
  server_ = std::make_unique<ChildProcess>(
      hosts_->InHost('s', {Binary("naoxcs-server"), "--backend", "sim", "--log-level", "warn"},
                     xmit_loss_permille),
      OutputPrefix("server"));
  return *server_;
}

ChildProcess& HostSession::StartRelay(const Impairment& impairment) {
  relay_ = std::make_unique<ChildProcess>(
      hosts_->InNamespace(
          'r', {Binary("frame_relay"), "--a", hosts_->RelayInterface('s'), "--b",
                hosts_->RelayInterface('c'), "--delay-ms", std::to_string(impairment.delay_ms),
                "--jitter-ms", std::to_string(impairment.jitter_ms), "--reorder",
                std::to_string(impairment.reorder), "--loss", std::to_string(impairment.loss),
                "--outage-ms", std::to_string(impairment.outage_ms), "--mark-frames",
                std::to_string(impairment.mark_frames), "--max-seconds", "300"}),
      OutputPrefix("relay"));
  EXPECT_TRUE(relay_->WaitForStderr("ready", kStartBound)) << Describe(*relay_);
  return *relay_;
}

std::unique_ptr<ChildProcess> HostSession::StartClient(std::vector<std::string> args,
                                                       int xmit_loss_permille,
                                                       const std::string& name) {
  args.insert(args.begin(), Binary("naoxcs-client"));
  return std::make_unique<ChildProcess>(hosts_->InHost('c', std::move(args), xmit_loss_permille),
                                        OutputPrefix(name));
}

std::vector<std::string> HostSession::ExperimentArgs(const std::filesystem::path& out,
                                                     std::uint64_t seed) {
  return {"experiment",
          "--preset",
          "table2",
          "--runs",
          "1",
          "--condition",
          "consistent-paper",
          "--seed",
          std::to_string(seed),
          "--out",
          out.string(),
          "--no-progress"};
}

std::string HostSession::TrialsOf(const std::filesystem::path& out) {
  return ReadWhole(out / "consistent-paper" / "run-01" / "trials.csv");
}

std::unique_ptr<ChildProcess> HostSession::StartExperiment(const std::filesystem::path& out,
                                                           std::uint64_t seed,
                                                           int xmit_loss_permille,
                                                           std::vector<std::string> extra) {
  auto args = ExperimentArgs(out, seed);
  args.insert(args.end(), {"--link", "dds", "--connect-timeout-ms", "30000"});
  args.insert(args.end(), extra.begin(), extra.end());
  return StartClient(std::move(args), xmit_loss_permille, "experiment");
}

void HostSession::RunExperiment(const std::filesystem::path& out, std::uint64_t seed,
                                int xmit_loss_permille) {
  auto client = StartExperiment(out, seed, xmit_loss_permille);
  const auto code = client->WaitExit(kRunBound);
  ASSERT_TRUE(code.has_value()) << "experiment did not finish\n" << Describe(*client);
  ASSERT_EQ(*code, 0) << Describe(*client) << "\nserver " << Describe(*server_);
}

std::string HostSession::ReferenceTrials(std::uint64_t seed) {
  const auto out = FreshFolder("reference");
  std::vector<std::string> argv{Binary("naoxcs-client")};
  for (auto& arg : ExperimentArgs(out, seed)) argv.push_back(std::move(arg));
  argv.insert(argv.end(), {"--link", "inprocess", "--backend", "sim"});
  ChildProcess client(std::move(argv), OutputPrefix("reference"));
  const auto code = client.WaitExit(kRunBound);
  EXPECT_EQ(code, 0) << Describe(client);
  const std::string trials = TrialsOf(out);
  EXPECT_FALSE(trials.empty()) << "the reference run wrote no trials.csv in " << out;
  return trials;
}

}  // namespace naoxcs::testing
