// `naoxcs-client experiment --jobs 2`: its worker processes end when it dies, however it dies.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

// Generous for a sanitizer build on a busy 2-core machine; workers start in well under a second.
constexpr auto kBound = 20s;

// The processes whose parent is `parent` and their state letter, from /proc/<pid>/stat.
std::vector<pid_t> ChildrenOf(pid_t parent) {
  std::vector<pid_t> children;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    long ppid = 0;
    std::istringstream rest(line.substr(close + 1));
    rest >> state >> ppid;
    if (ppid == parent) children.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return children;
}

// Running: exists and is not a zombie (a zombie has ended; only its parent has not reaped it).
bool Running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

TEST(WorkerDeathTest, WorkersEndWhenTheExperimentIsKilled) {
  const std::string out = OutputPrefix("out");
  std::filesystem::remove_all(out);
  ChildProcess parent({Binary("naoxcs-client"), "experiment", "--preset", "table2", "--runs", "200",
                       "--jobs", "2", "--link", "inprocess", "--out", out, "--no-progress"},
                      OutputPrefix("parent"));
  std::vector<pid_t> workers;
  const auto deadline = std::chrono::steady_clock::now() + kBound;
  while (workers.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
    workers = ChildrenOf(parent.pid());
  }
  ASSERT_EQ(workers.size(), 2u) << "no two workers started\n" << Describe(parent);
  parent.Signal(SIGKILL);
  ASSERT_TRUE(parent.WaitExit(kBound).has_value());
  std::vector<pid_t> left;
  const auto end = std::chrono::steady_clock::now() + kBound;
  do {
    left.clear();
    for (const pid_t w : workers) {
      if (Running(w)) left.push_back(w);
    }
    if (!left.empty()) std::this_thread::sleep_for(20ms);
  } while (!left.empty() && std::chrono::steady_clock::now() < end);
  for (const pid_t w : left) ::kill(w, SIGKILL);  // leave nothing behind, even on failure
  EXPECT_TRUE(left.empty()) << left.size() << " worker(s) still running " << kBound.count()
                            << " s after their parent was killed";
}

}  // namespace
}  // namespace naoxcs::testing
