#include "client/link/in_process_robot_link.hpp"

#include <stdexcept>

namespace naoxcs::client {
namespace {

std::unique_ptr<server::RobotBackend> Checked(std::unique_ptr<server::RobotBackend> backend) {
  if (!backend) throw std::invalid_argument("InProcessRobotLink needs a backend");
  return backend;
}

}  // namespace

InProcessRobotLink::InProcessRobotLink(std::unique_ptr<server::RobotBackend> backend,
                                       server::ExecutorOptions options)
    : backend_(Checked(std::move(backend))), executor_(*backend_, options) {
  executor_.StartBackend();
  latest_frame_ = executor_.Snapshot().frame;
}

InProcessRobotLink::~InProcessRobotLink() = default;

StepResult InProcessRobotLink::Execute(msg::HeadCommand command,
                                       std::chrono::milliseconds /*timeout*/) {
  command.seq = next_command_seq_++;
  server::CommandOutcome outcome = executor_.Execute(command);
  if (!outcome.frame) {
    throw LinkError("backend '" + std::string(backend_->name()) +
                    "' produced no camera frame for command " + std::to_string(command.seq));
  }
  executor_.CountPublishedFrame();
  latest_frame_ = *outcome.frame;
  return StepResult{std::move(*outcome.frame), std::move(outcome.state)};
}

void InProcessRobotLink::Say(const std::string& text) {
  executor_.Say(msg::Speech{next_speech_seq_++, text});
}

msg::ServerStatus InProcessRobotLink::RequestEnvironmentChange(
    msg::EnvironmentChange change, std::chrono::milliseconds /*timeout*/) {
  change.seq = next_change_seq_++;
  executor_.ApplyEnvironmentChange(change);
  return executor_.Status();
}

}  // namespace naoxcs::client
