// scripts/fleet.sh --hosts: K sim servers, each in a network namespace of its own on a bridge of
// this host. A client on this host reaches each of them by name with the URI the script prints;
// SIGTERM removes every namespace and link the script made, and a fleet.sh killed outright has
// its leftovers (and its servers) removed by the next one, by its own prefix only.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/integration/network/host_session.hpp"
#include "tests/integration/network/shell_export.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

constexpr auto kScriptBound = 60s;  // build check, namespaces, two servers on a loaded machine

const std::string kScript = NAOXCS_SOURCE_DIR "/scripts/fleet.sh";

// Waits for `text` in a file (the script's stdout), bounded.
bool WaitForFile(const std::string& path, const std::string& text,
                 std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (ReadWhole(path).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

// What `ip` lists (namespaces, or links) whose name starts with `prefix`.
std::vector<std::string> IpNamesWith(const std::string& prefix) {
  std::vector<std::string> names;
  for (const char* what : {"netns list", "-o link show"}) {
    const std::string out = OutputPrefix("ip-list") + ".txt";
    const std::string command = std::string("ip ") + what + " > " + out + " 2>&1";
    if (std::system(command.c_str()) != 0) continue;
    std::istringstream lines(ReadWhole(out));
    for (std::string line; std::getline(lines, line);) {
      std::istringstream fields(line);
      std::string first, second;
      fields >> first >> second;
      std::string name = std::string(what).starts_with("netns") ? first : second;
      if (!name.empty() && name.back() == ':') name.pop_back();
      name = name.substr(0, name.find('@'));
      if (name.starts_with(prefix)) names.push_back(name);
    }
  }
  return names;
}

// The value of `name='...'` in the script's export line.
struct Fleet {
  std::unique_ptr<naoxcs::ChildProcess> script;
  std::string out;   // its stdout file
  std::string logs;  // its --logs folder
  std::string prefix;
};

Fleet StartFleet(const std::string& what, const std::string& tag) {
  Fleet f;
  f.logs = FreshFolder(what + "-logs").string();
  f.out = OutputPrefix(what) + ".out";
  ChildProcessOptions options{.stdout_path = f.out,
                              .stderr_path = OutputPrefix(what) + ".err",
                              .stop_signal = SIGTERM,
                              .own_process_group = false};
  ::setenv("NAOXCS_BIN", NAOXCS_BINARY_DIR "/bin", 1);
  f.script = std::make_unique<naoxcs::ChildProcess>(
      std::vector<std::string>{"/bin/bash", kScript, "2", "--hosts", "--prefix", "fh", "--tag",
                               tag + "-" + what, "--logs", f.logs},
      ChildProcessOptions(options));
  f.prefix = "nxf" + std::to_string(f.script->pid());
  return f;
}

std::string ScriptOutput(const Fleet& f) {
  return "fleet.sh stdout:\n" + ReadWhole(f.out) + "\nstderr:\n" + f.script->ReadStderr();
}

// The network namespace a process is in (the inode of /proc/PID/ns/net).
std::optional<ino_t> NetNamespaceOf(pid_t pid) {
  struct stat st {};
  if (::stat(("/proc/" + std::to_string(pid) + "/ns/net").c_str(), &st) != 0) return std::nullopt;
  return st.st_ino;
}

using FleetHostsTest = TestHostsTest;

TEST_F(FleetHostsTest, ServersInTheirOwnHostsAreReachedByNameAndRemovedAfterwards) {
  Fleet fleet = StartFleet("fleet", tag_);
  ASSERT_TRUE(WaitForFile(fleet.out, "export CYCLONEDDS_URI=", kScriptBound))
      << ScriptOutput(fleet);
  const std::string line = ReadWhole(fleet.out);
  const std::string uri = ExportedValue(line, "CYCLONEDDS_URI");
  const std::string interface = ExportedValue(line, "NAOXCS_DDS_INTERFACE");
  ASSERT_FALSE(uri.empty()) << line;
  EXPECT_EQ(interface, fleet.prefix + "br") << line;
  ASSERT_NE(uri.find("cyclonedds-network.xml"), std::string::npos) << uri;

  // Each server runs in a namespace of its own, not in this test's.
  const std::optional<ino_t> ours = NetNamespaceOf(::getpid());
  std::vector<ino_t> theirs;
  for (const char* name : {"fh-1", "fh-2"}) {
    // Its pid file is written when the script starts it; the process is the server (in its
    // namespace) once the server logs that it serves.
    ASSERT_TRUE(WaitForFile(fleet.logs + "/" + name + ".log",
                            std::string("serving robot '") + name + "'", kScriptBound))
        << ReadWhole(fleet.logs + "/" + name + ".log") << "\n"
        << ScriptOutput(fleet);
    const std::string pid_text = ReadWhole(fleet.logs + "/" + name + ".pid");
    ASSERT_FALSE(pid_text.empty()) << "no pid file for " << name << "\n" << ScriptOutput(fleet);
    const std::optional<ino_t> ns = NetNamespaceOf(static_cast<pid_t>(std::stol(pid_text)));
    ASSERT_TRUE(ns.has_value()) << name << " is not running\n" << ScriptOutput(fleet);
    EXPECT_NE(ns, ours) << name << " runs in the test's own network namespace";
    theirs.push_back(*ns);
  }
  EXPECT_NE(theirs[0], theirs[1]) << "both servers share one network namespace";

  // A client here reaches each of them by name over the bridge, with the printed settings.
  for (const char* name : {"fh-1", "fh-2"}) {
    ChildProcess probe({"/usr/bin/env", "CYCLONEDDS_URI=" + uri,
                        "NAOXCS_DDS_INTERFACE=" + interface, NAOXCS_BINARY_DIR "/bin/naoxcs-client",
                        "probe", "--robot", name, "--steps", "20", "--connect-timeout-ms", "20000"},
                       OutputPrefix(std::string("probe-") + name));
    const auto code = probe.WaitExit(60s);
    ASSERT_TRUE(code.has_value()) << "probe of " << name << " did not finish\n" << Describe(probe);
    EXPECT_EQ(*code, 0) << Describe(probe);
    EXPECT_NE(probe.ReadStdout().find("20 lockstep steps"), std::string::npos) << Describe(probe);
  }

  EXPECT_FALSE(IpNamesWith(fleet.prefix).empty());
  fleet.script->Signal(SIGTERM);
  const auto code = fleet.script->WaitExit(kScriptBound);
  ASSERT_TRUE(code.has_value()) << "fleet.sh ignored SIGTERM\n" << ScriptOutput(fleet);
  EXPECT_EQ(*code, 0) << ScriptOutput(fleet);
  EXPECT_EQ(IpNamesWith(fleet.prefix), std::vector<std::string>{})
      << "fleet.sh left namespaces or links behind";
}

TEST_F(FleetHostsTest, LeftoversOfAKilledFleetAreRemovedByTheNext) {
  Fleet killed = StartFleet("killed", tag_);
  ASSERT_TRUE(WaitForFile(killed.out, "export CYCLONEDDS_URI=", kScriptBound))
      << ScriptOutput(killed);
  const pid_t orphan = static_cast<pid_t>(std::stol(ReadWhole(killed.logs + "/fh-1.pid")));
  killed.script->Signal(SIGKILL);
  ASSERT_TRUE(killed.script->WaitExit(kScriptBound).has_value());
  // Killed outright, it could not clean up: its namespaces, bridge and servers remain.
  ASSERT_FALSE(IpNamesWith(killed.prefix).empty());
  ASSERT_EQ(::kill(orphan, 0), 0) << "the killed fleet's server did not outlive it";

  Fleet next = StartFleet("next", tag_);
  ASSERT_TRUE(WaitForFile(next.out, "export CYCLONEDDS_URI=", kScriptBound)) << ScriptOutput(next);
  EXPECT_EQ(IpNamesWith(killed.prefix), std::vector<std::string>{})
      << "the next fleet.sh did not remove the killed one's namespaces and links";
  // The orphaned server was killed (it is a zombie at most until init reaps it).
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  bool gone = false;
  while (!gone && std::chrono::steady_clock::now() < deadline) {
    const std::string status = ReadWhole("/proc/" + std::to_string(orphan) + "/status");
    gone = status.empty() || status.find("State:\tZ") != std::string::npos;
    if (!gone) std::this_thread::sleep_for(50ms);
  }
  EXPECT_TRUE(gone) << "the killed fleet's server " << orphan << " still runs";
  EXPECT_FALSE(IpNamesWith(next.prefix).empty());
  next.script->Signal(SIGTERM);
  ASSERT_TRUE(next.script->WaitExit(kScriptBound).has_value()) << ScriptOutput(next);
  EXPECT_EQ(IpNamesWith(next.prefix), std::vector<std::string>{});
}

}  // namespace
}  // namespace naoxcs::testing
