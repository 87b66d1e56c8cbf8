#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace naoxcs::testing {

/// A program started for a test (posix_spawn), with stdout and stderr going to files. The
/// destructor kills it (SIGKILL) if it is still running and reaps it, so a failing test never
/// leaves processes behind.
class ChildProcess {
 public:
  /// Starts `argv[0]` with `argv`; output goes to `<output_prefix>.out` and `.err`.
  ChildProcess(std::vector<std::string> argv, const std::string& output_prefix);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void Signal(int signal_number);

  /// Waits at most `timeout` for the process to end; its exit code (128 + signal when killed),
  /// or std::nullopt if it is still running.
  std::optional<int> WaitExit(std::chrono::milliseconds timeout);

  /// Waits at most `timeout` for `text` to appear in the process's stderr.
  bool WaitForStderr(const std::string& text, std::chrono::milliseconds timeout) const;

  std::string ReadStdout() const;
  std::string ReadStderr() const;
  pid_t pid() const { return pid_; }

 private:
  std::string out_path_;
  std::string err_path_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace naoxcs::testing
