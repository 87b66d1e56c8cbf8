#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/integration/child_process.hpp"

namespace naoxcs::testing {

/// Where bin/<name> of this build is.
std::string Binary(const char* name);

/// `<build>/tests/integration/<test name>-<what>-<pid>`: where a child of the running test writes
/// its stdout and stderr (and the test any file it wants kept beside them).
std::string OutputPrefix(const std::string& what);

/// A process's stdout and stderr, for failure messages.
std::string Describe(const ChildProcess& process);

/// The one fixture of the process-level tests: isolates DDS (loopback, a discovery tag of this
/// test process, or an untagged domain of its own) before anything starts, starts naoxcs-server
/// in its own process and stops it.
class ServerFixture : public ::testing::Test {
 protected:
  /// kDomain is for the naoqi-ros2 backend, which refuses a tagged DDS configuration: children
  /// must then be given `--domain domain()`.
  enum class Isolation { kTag, kDomain };

  /// Generous for a sanitizer build on a busy 2-core machine; a healthy server starts and stops
  /// in well under a second.
  static constexpr std::chrono::seconds kStopBound{20};

  explicit ServerFixture(Isolation isolation = Isolation::kTag);

  /// The DDS domain of this test process: 0 with Isolation::kTag.
  std::uint32_t domain() const { return domain_; }

  /// Starts bin/naoxcs-server with `args` (e.g. {"--backend", "mock"}); its output goes to
  /// OutputPrefix("server"). The returned process is killed and reaped when destroyed.
  static std::unique_ptr<ChildProcess> StartServer(std::vector<std::string> args);

  /// Sends SIGTERM and expects the server to exit with code 0 within kStopBound.
  static void StopServer(ChildProcess& server);

 private:
  std::uint32_t domain_ = 0;
};

}  // namespace naoxcs::testing
