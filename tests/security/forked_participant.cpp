#include "tests/security/forked_participant.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <exception>
#include <stdexcept>

namespace naoxcs::testing {
namespace {

void WriteAll(int fd, const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

ForkedParticipant::ForkedParticipant(std::function<std::string(int stop_fd)> body) {
  int control[2];
  int result[2];
  if (::pipe(control) != 0 || ::pipe(result) != 0) throw std::runtime_error("pipe failed");
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    ::close(control[1]);
    ::close(result[0]);
    char go = 0;
    if (::read(control[0], &go, 1) != 1 || go != 'g') ::_exit(2);
    std::string text;
    int code = 0;
    try {
      text = body(control[0]);
    } catch (const std::exception& e) {
      text = std::string("error: ") + e.what();
      code = 1;
    }
    WriteAll(result[1], text);
    ::_exit(code);
  }
  ::close(control[0]);
  ::close(result[1]);
  control_fd_ = control[1];
  result_fd_ = result[0];
}

ForkedParticipant::~ForkedParticipant() {
  if (control_fd_ >= 0) ::close(control_fd_);
  if (result_fd_ >= 0) ::close(result_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void ForkedParticipant::Go() {
  WriteAll(control_fd_, "g");
}

std::string ForkedParticipant::Finish(std::chrono::milliseconds timeout) {
  WriteAll(control_fd_, "s");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string text;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw std::runtime_error("forked participant did not answer in time");
    pollfd fd{result_fd_, POLLIN, 0};
    if (::poll(&fd, 1, static_cast<int>(left.count())) <= 0) continue;
    char buffer[256];
    const ssize_t n = ::read(result_fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("forked participant failed: " + text);
  }
  return text;
}

}  // namespace naoxcs::testing
