#pragma once

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace naoxcs::console::testing {

/// `text` without the terminal's control sequences (ESC [ ... final byte, ESC + one byte) and
/// carriage returns, so a test can look for what a person would read.
inline std::string PlainText(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\x1b' && i + 1 < text.size()) {
      if (text[i + 1] == '[') {
        i += 2;
        while (i < text.size() && !(text[i] >= 0x40 && text[i] <= 0x7e)) ++i;
      } else {
        ++i;
      }
      continue;
    }
    if (c == '\r' || c == '\a') continue;
    out += c;
  }
  return out;
}

/// A child process on a pseudo-terminal (forkpty) or, with `pty` false, with a pipe for stdin
/// and one for stdout and stderr; everything it writes is collected. Killed and reaped by the
/// destructor if still running.
class TerminalProcess {
 public:
  TerminalProcess(const std::vector<std::string>& argv,
                  const std::vector<std::pair<std::string, std::string>>& env, bool pty) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (pty) {
      winsize size{};
      size.ws_row = 40;
      size.ws_col = 120;
      pid_ = forkpty(&out_fd_, nullptr, nullptr, &size);
      if (pid_ < 0) throw std::runtime_error("forkpty failed");
      in_fd_ = out_fd_;
    } else {
      int in[2];
      int out[2];
      if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe failed");
      pid_ = ::fork();
      if (pid_ < 0) throw std::runtime_error("fork failed");
      if (pid_ == 0) {
        ::dup2(in[0], STDIN_FILENO);
        ::dup2(out[1], STDOUT_FILENO);
        ::dup2(out[1], STDERR_FILENO);
        ::close(in[0]);
        ::close(in[1]);
        ::close(out[0]);
        ::close(out[1]);
      } else {
        ::close(in[0]);
        ::close(out[1]);
        in_fd_ = in[1];
        out_fd_ = out[0];
      }
    }
    if (pid_ == 0) {
      for (const auto& [name, value] : env) ::setenv(name.c_str(), value.c_str(), 1);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ~TerminalProcess() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    if (in_fd_ >= 0 && in_fd_ != out_fd_) ::close(in_fd_);
    if (out_fd_ >= 0) ::close(out_fd_);
  }
  TerminalProcess(const TerminalProcess&) = delete;
  TerminalProcess& operator=(const TerminalProcess&) = delete;

  /// Sends `keys` as if typed.
  void Type(const std::string& keys) {
    std::size_t done = 0;
    while (done < keys.size()) {
      const ssize_t n = ::write(in_fd_, keys.data() + done, keys.size() - done);
      if (n <= 0) throw std::runtime_error("cannot write to the child");
      done += static_cast<std::size_t>(n);
    }
  }

  /// Ends the child's stdin (the pipe form).
  void CloseInput() {
    if (in_fd_ != out_fd_ && in_fd_ >= 0) ::close(in_fd_);
    in_fd_ = -1;
  }

  /// Reads until PlainText(output) holds `needle` at or after `from`, for at most `timeout`;
  /// returns where it starts (std::string::npos when it did not come).
  std::size_t WaitFor(const std::string& needle, std::size_t from,
                      std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const std::string plain = PlainText(output_);
      if (from <= plain.size()) {
        const std::size_t at = plain.find(needle, from);
        if (at != std::string::npos) return at;
      }
      if (!ReadSome(deadline)) return std::string::npos;
    }
  }

  /// Reads to the end of the output and reaps the child, for at most `timeout`; its exit code,
  /// or std::nullopt when it did not end in time (or died of a signal).
  std::optional<int> WaitExit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (ReadSome(deadline)) {
    }
    while (!status_) {
      int status = 0;
      const pid_t done = ::waitpid(pid_, &status, WNOHANG);
      if (done == pid_) {
        status_ = status;
        break;
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      ::poll(nullptr, 0, 10);
    }
    if (!WIFEXITED(*status_)) return std::nullopt;
    return WEXITSTATUS(*status_);
  }

  /// True while the terminal does its own line editing (canonical mode or echo): keys typed then
  /// are echoed and held by the kernel instead of going to the child's line editor. Only on a
  /// pty (its master reports the terminal's settings).
  bool TerminalEditsLines() const {
    termios mode{};
    if (::tcgetattr(out_fd_, &mode) != 0) throw std::runtime_error("tcgetattr failed");
    return (mode.c_lflag & (ICANON | ECHO)) != 0;
  }

  const std::string& output() const { return output_; }
  std::string plain() const { return PlainText(output_); }

 private:
  // Waits for output until `deadline`; false at the deadline or at end of output.
  bool ReadSome(std::chrono::steady_clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) return false;
    pollfd p{out_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left));
    if (ready <= 0) return ready < 0 && errno == EINTR;
    char buffer[4096];
    const ssize_t n = ::read(out_fd_, buffer, sizeof buffer);
    if (n <= 0) return false;  // end of output (a pty says EIO once the child is gone)
    output_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int in_fd_ = -1;
  int out_fd_ = -1;
  std::string output_;
  std::optional<int> status_;
};

}  // namespace naoxcs::console::testing
