#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "client/link/forwarding_robot_link.hpp"

namespace naoxcs::client {

/// How the person at a real robot is asked to make an environment change the backend cannot make
/// itself (it answers kOperatorMustAct with what to do).
struct OperatorOptions {
  /// Run through /bin/sh -c with the request in NAOXCS_CHANGE_KIND, NAOXCS_CHANGE_SCENARIO,
  /// NAOXCS_CHANGE_YAW, NAOXCS_CHANGE_PITCH, NAOXCS_CHANGE_DETAIL (the server's words) and
  /// NAOXCS_ROBOT; exit code 0 means done.
  std::string command;
  /// Without a command: print what to do on stderr and wait for Enter on stdin.
  bool prompt = false;
  /// How long one change may take the operator before the run fails.
  std::chrono::seconds timeout{600};
  /// The robot's name, for NAOXCS_ROBOT and the prompt (empty: the only one).
  std::string robot;
};

/// The operator's step: a change request answered kOperatorMustAct is passed to the operator
/// (OperatorOptions) and, once they are done, answered as if the robot had applied it. Without a
/// command or a prompt the answer is passed on unchanged. A failed command, a timeout or end of
/// input throws std::runtime_error naming what failed; `stop` (polled every 100 ms) interrupts the
/// wait with experiment::RunStopped.
class OperatorLink final : public ForwardingRobotLink {
 public:
  OperatorLink(RobotLink& inner, OperatorOptions options, std::function<bool()> stop);
  /// The same around a link it owns (e.g. an in-process backend of one run).
  OperatorLink(std::unique_ptr<RobotLink> inner, OperatorOptions options,
               std::function<bool()> stop);

  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds timeout) override;

  /// Changes the operator has confirmed through this link.
  int confirmed() const { return confirmed_; }

 private:
  void RunCommand(const msg::EnvironmentChange& change, const std::string& detail);
  void Prompt(const std::string& detail);

  OperatorOptions options_;
  std::function<bool()> stop_;
  std::unique_ptr<RobotLink> owned_;
  int confirmed_ = 0;
};

}  // namespace naoxcs::client
