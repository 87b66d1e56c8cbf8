#pragma once

#include <signal.h>
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace naoxcs {

/// How a ChildProcess is started.
struct ChildProcessOptions {
  /// Where the child's stdout goes (created or truncated); empty keeps the parent's.
  std::string stdout_path;
  /// Where its stderr goes; empty keeps the parent's, equal to `stdout_path` shares that file.
  std::string stderr_path;
  /// Look `argv[0]` up on PATH when it holds no '/'.
  bool search_path = false;
  /// Sent by the destructor to a child that is still running, which it then reaps.
  int stop_signal = SIGKILL;
  /// The child leads a process group of its own, and Signal() and the destructor signal the whole
  /// group: a shell's children stop with it. The terminal's Ctrl-C then does not reach it.
  bool own_process_group = false;
  /// Where the child's stdin comes from (opened read-only); empty keeps the parent's.
  std::string stdin_path = {};
};

/// A program started with posix_spawn, with a clean signal mask and default SIGINT/SIGTERM
/// handlers whatever the parent blocks (naoxcs::ShutdownSignal blocks both). The destructor
/// stops it if it still runs and reaps it, so no caller leaves a process behind.
class ChildProcess {
 public:
  /// Starts `argv[0]` with `argv`. Throws std::system_error naming the program if it cannot.
  ChildProcess(std::vector<std::string> argv, ChildProcessOptions options);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Sends `signal_number` unless the process has been reaped. Safe from another thread.
  void Signal(int signal_number);

  /// Waits at most `timeout` for the process to end; its exit code (128 + signal when killed),
  /// or std::nullopt if it is still running.
  std::optional<int> WaitExit(std::chrono::milliseconds timeout);

  /// Waits for the process to end, however long; its exit code as WaitExit gives it.
  int Wait();

  /// Waits at most `timeout` for `text` to appear in the file stderr goes to.
  bool WaitForStderr(const std::string& text, std::chrono::milliseconds timeout) const;

  /// The files stdout and stderr go to, read whole (empty if they went to the parent's).
  std::string ReadStdout() const;
  std::string ReadStderr() const;
  pid_t pid() const { return pid_; }

 private:
  void Reaped(int status);

  ChildProcessOptions options_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::atomic<bool> reaped_{false};
};

}  // namespace naoxcs
