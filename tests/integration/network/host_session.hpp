#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tests/integration/child_process.hpp"
#include "tests/integration/network/test_hosts.hpp"

namespace naoxcs::testing {

/// What the tests between test hosts share: the hosts, the server in host `s`, the relay in `r`,
/// and the client commands run in host `c`. Every child is killed and reaped when this goes, and
/// the hosts are removed after them.
class HostSession {
 public:
  /// Generous for a sanitizer build on a busy 2-core machine.
  static constexpr std::chrono::seconds kStartBound{30};
  static constexpr std::chrono::seconds kRunBound{60};

  /// The link impairment the relay applies (kRelayed hosts only).
  struct Impairment {
    double delay_ms = 0, jitter_ms = 0, reorder = 0, loss = 0, outage_ms = 5000;
    std::uint64_t mark_frames = 0;  ///< the relay says "mark" after this many frames
  };

  HostSession(TestHosts::Layout layout, const std::string& tag);

  TestHosts& hosts() { return *hosts_; }

  /// Starts naoxcs-server --backend sim in host `s` (xmit_loss: Cyclone's own loss, per mille).
  ChildProcess& StartServer(int xmit_loss_permille = 0);
  ChildProcess* server() { return server_.get(); }
  /// Starts frame_relay between the two links in host `r` and waits for it to be ready.
  ChildProcess& StartRelay(const Impairment& impairment);
  ChildProcess* relay() { return relay_.get(); }

  /// Starts naoxcs-client `args` in host `c`; its output goes beside the other children's.
  std::unique_ptr<ChildProcess> StartClient(std::vector<std::string> args,
                                            int xmit_loss_permille = 0,
                                            const std::string& name = "client");

  /// Starts `naoxcs-client experiment` (table2, one run of consistent-paper, seed `seed`) in
  /// host `c` into `out`, plus `extra` arguments.
  std::unique_ptr<ChildProcess> StartExperiment(const std::filesystem::path& out,
                                                std::uint64_t seed, int xmit_loss_permille = 0,
                                                std::vector<std::string> extra = {});
  /// The same, waited for (bounded by kRunBound); fails the test unless it exits with 0.
  void RunExperiment(const std::filesystem::path& out, std::uint64_t seed,
                     int xmit_loss_permille = 0);

  /// The same experiment with the backend inside the client process, on no network at all: the
  /// reference every run between test hosts must equal.
  static std::string ReferenceTrials(std::uint64_t seed);

  /// Experiment arguments shared by every run.
  static std::vector<std::string> ExperimentArgs(const std::filesystem::path& out,
                                                 std::uint64_t seed);

  static std::string TrialsOf(const std::filesystem::path& out);

 private:
  std::unique_ptr<TestHosts> hosts_;
  std::unique_ptr<ChildProcess> relay_;
  std::unique_ptr<ChildProcess> server_;
};

/// The fixture of the tests between test hosts: skips loudly where test hosts cannot be made
/// (not root), and isolates this test process's DDS discovery tag before anything starts.
class TestHostsTest : public ::testing::Test {
 protected:
  void SetUp() override;
  std::string tag_;
};

/// A fresh, empty folder `<output prefix>-<what>` for a command's --out.
std::filesystem::path FreshFolder(const std::string& what);

/// Reads a whole file; empty if it does not exist.
std::string ReadWhole(const std::filesystem::path& path);

}  // namespace naoxcs::testing
