#include "common/child_process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <system_error>

namespace naoxcs {
namespace {

using namespace std::chrono_literals;

std::string Scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("naoxcs-child-" + name + "-" + std::to_string(::getpid())))
      .string();
}

TEST(ChildProcessTest, SeparatesOrSharesOutputAndReportsTheExitCode) {
  const std::string out = Scratch("out");
  ChildProcess apart({"/bin/sh", "-c", "echo to-out; echo to-err >&2; exit 3"},
                     {.stdout_path = out + ".out", .stderr_path = out + ".err"});
  ASSERT_EQ(apart.WaitExit(10s), std::optional<int>(3)) << "sh did not exit within 10 s";
  EXPECT_EQ(apart.ReadStdout(), "to-out\n");
  EXPECT_EQ(apart.ReadStderr(), "to-err\n");

  ChildProcess shared(
      {"sh", "-c", "echo one; echo two >&2"},
      {.stdout_path = out + ".log", .stderr_path = out + ".log", .search_path = true});
  EXPECT_EQ(shared.Wait(), 0);
  EXPECT_EQ(shared.ReadStdout(), "one\ntwo\n");
}

TEST(ChildProcessTest, ChildGetsDefaultSignalsAndSignalEndsIt) {
  // The test process may block SIGTERM (ShutdownSignal); the child must not inherit that.
  sigset_t term;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  sigset_t old;
  ASSERT_EQ(pthread_sigmask(SIG_BLOCK, &term, &old), 0);
  ChildProcess sleeper({"/bin/sleep", "30"}, {});
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  EXPECT_EQ(sleeper.WaitExit(0ms), std::nullopt);
  sleeper.Signal(SIGTERM);
  EXPECT_EQ(sleeper.WaitExit(10s), std::optional<int>(128 + SIGTERM))
      << "SIGTERM did not end the child within 10 s";
}

TEST(ChildProcessTest, MissingProgramThrowsNamingIt) {
  try {
    ChildProcess missing({"/nonexistent/naoxcs-program"}, {});
    FAIL() << "starting a missing program did not throw";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/naoxcs-program"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace naoxcs
