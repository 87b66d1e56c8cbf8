#include "client/commands/operator_link.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "client/experiment/execute_run.hpp"
#include "common/child_process.hpp"
#include "common/log.hpp"

namespace naoxcs::client {
namespace {

constexpr std::chrono::milliseconds kPoll{100};

// One operator, however many robots (--robots): one request at a time on the terminal.
std::mutex& OperatorMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

OperatorLink::OperatorLink(RobotLink& inner, OperatorOptions options, std::function<bool()> stop)
    : ForwardingRobotLink(inner), options_(std::move(options)), stop_(std::move(stop)) {}

OperatorLink::OperatorLink(std::unique_ptr<RobotLink> inner, OperatorOptions options,
                           std::function<bool()> stop)
    : OperatorLink(*inner, std::move(options), std::move(stop)) {
  owned_ = std::move(inner);  // the object stays where the reference above points
}

msg::ServerStatus OperatorLink::RequestEnvironmentChange(msg::EnvironmentChange change,
                                                         std::chrono::milliseconds timeout) {
  msg::ServerStatus status = inner().RequestEnvironmentChange(change, timeout);
  if (status.last_change_outcome != msg::ChangeOutcome::kOperatorMustAct) return status;
  if (options_.command.empty() && !options_.prompt) return status;
  const std::string detail = status.last_change_detail.empty()
                                 ? std::string(msg::ToString(change.kind))
                                 : status.last_change_detail;
  {
    std::lock_guard lock(OperatorMutex());
    if (options_.command.empty()) {
      Prompt(detail);
    } else {
      RunCommand(change, detail);
    }
  }
  ++confirmed_;
  status.last_change_outcome = msg::ChangeOutcome::kApplied;
  status.last_change_detail = "done by the operator: " + detail;
  return status;
}

void OperatorLink::RunCommand(const msg::EnvironmentChange& change, const std::string& detail) {
  // env(1) gives the command its variables without touching this process's environment, which
  // other threads (--robots) read.
  std::vector<std::string> argv = {"/usr/bin/env",
                                   "NAOXCS_CHANGE_KIND=" + std::string(msg::ToString(change.kind)),
                                   "NAOXCS_CHANGE_SCENARIO=" + change.scenario,
                                   "NAOXCS_CHANGE_YAW=" + Number(change.yaw_rad),
                                   "NAOXCS_CHANGE_PITCH=" + Number(change.pitch_rad),
                                   "NAOXCS_CHANGE_DETAIL=" + detail,
                                   "NAOXCS_ROBOT=" + options_.robot,
                                   "/bin/sh",
                                   "-c",
                                   options_.command};
  NAOXCS_LOG(kInfo, "operator: " << detail << " (running --operator-command)");
  // The command's output goes where this program's goes. It runs in a process group of its own,
  // so that a stop or a timeout ends whatever it started, with no terminal input (it would stop
  // there, in the background): this program sees Ctrl-C and ends it.
  ChildProcessOptions spawn;
  spawn.stop_signal = SIGTERM;
  spawn.own_process_group = true;
  spawn.stdin_path = "/dev/null";
  std::optional<ChildProcess> child;
  try {
    child.emplace(std::move(argv), spawn);
  } catch (const std::system_error& e) {
    throw std::runtime_error("cannot start --operator-command '" + options_.command +
                             "': " + e.what());
  }
  const auto deadline = std::chrono::steady_clock::now() + options_.timeout;
  for (;;) {
    if (const std::optional<int> code = child->WaitExit(kPoll)) {
      if (*code == 0) return;
      throw std::runtime_error("--operator-command '" + options_.command + "' exited with code " +
                               std::to_string(*code) + " when asked to " + detail);
    }
    if (stop_ && stop_()) throw experiment::RunStopped("stopped while the operator was acting");
    if (std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error("--operator-command '" + options_.command +
                               "' still running after " + std::to_string(options_.timeout.count()) +
                               " s (--operator-timeout) when asked to " + detail);
    }
  }
}

void OperatorLink::Prompt(const std::string& detail) {
  std::cerr << "\noperator" << (options_.robot.empty() ? "" : " at " + options_.robot) << ": "
            << detail << "; press Enter when done" << std::endl;
  const auto deadline = std::chrono::steady_clock::now() + options_.timeout;
  for (;;) {
    if (stop_ && stop_()) throw experiment::RunStopped("stopped while the operator was acting");
    if (std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error("no Enter within " + std::to_string(options_.timeout.count()) +
                               " s (--operator-timeout) after asking the operator to " + detail);
    }
    pollfd in{.fd = STDIN_FILENO, .events = POLLIN, .revents = 0};
    const int ready = ::poll(&in, 1, static_cast<int>(kPoll.count()));
    if (ready <= 0) continue;  // timeout, or a signal (Ctrl-C is seen by stop_ above)
    char c = 0;
    const ssize_t n = ::read(STDIN_FILENO, &c, 1);
    if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) {
      throw std::runtime_error("stdin closed while waiting for the operator to " + detail +
                               " (give --operator-command)");
    }
    if (n == 1 && c == '\n') return;
  }
}

}  // namespace naoxcs::client
