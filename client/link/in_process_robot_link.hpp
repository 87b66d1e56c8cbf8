#pragma once

#include <memory>
#include <optional>
#include <string>

#include "client/link/robot_link.hpp"
#include "server/command_executor.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::client {

/// RobotLink straight onto a RobotBackend in the same process, through the server's own command
/// core (server::CommandExecutor): the same validation, clamping and answers as naoxcs-server,
/// without DDS. For fast controller tests and for benchmarks against the DDS link.
class InProcessRobotLink final : public RobotLink {
 public:
  /// Takes the backend; its command core starts it now and stops it on destruction.
  explicit InProcessRobotLink(std::unique_ptr<server::RobotBackend> backend,
                              server::ExecutorOptions options = {});
  ~InProcessRobotLink() override;
  InProcessRobotLink(const InProcessRobotLink&) = delete;
  InProcessRobotLink& operator=(const InProcessRobotLink&) = delete;

  /// Executes at once; `timeout` bounds only the backend's frame capture (ExecutorOptions).
  StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override;
  std::optional<msg::CameraFrame> LatestFrame() override { return latest_frame_; }
  void Say(const std::string& text) override;
  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds timeout) override;
  std::optional<msg::ServerStatus> LatestStatus() override { return executor_.Status(); }

  server::RobotBackend& backend() { return *backend_; }

 private:
  std::unique_ptr<server::RobotBackend> backend_;
  server::CommandExecutor executor_;
  std::uint64_t next_command_seq_ = 1;
  std::uint64_t next_speech_seq_ = 1;
  std::uint64_t next_change_seq_ = 1;
  std::optional<msg::CameraFrame> latest_frame_;
};

}  // namespace naoxcs::client
