#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "common/messages.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::server {

/// Settings of the command core.
struct ExecutorOptions {
  /// Extra wall time allowed beyond a move's nominal duration before it counts as stuck.
  std::chrono::milliseconds motion_margin{2000};
  /// Wall time to wait for the camera frame that answers a command.
  std::chrono::milliseconds frame_timeout{2000};
  /// Reported in ServerStatus (the backend applies pacing itself).
  double realtime_factor = 0.0;

  /// Throws std::invalid_argument naming every bad field: motion_margin >= 0, frame_timeout > 0,
  /// realtime_factor finite and >= 0.
  void Validate() const;
};

/// The answer to one command: the head state that reports on it and the frame captured after it
/// (tagged with its seq). `frame` is empty only when the backend produced no image in time.
struct CommandOutcome {
  msg::HeadState state;
  std::optional<msg::CameraFrame> frame;
};

/// The server's command core, free of DDS: validates each command (rejecting and counting bad
/// ones), clamps to the backend's limits, executes on the backend, waits (bounded) for the motion
/// to finish and captures the frame that answers the command. It also applies environment changes
/// and speech and keeps the counters a ServerStatus reports. HeadServer puts it on DDS; the
/// in-process RobotLink calls it directly, so both share one validation path.
///
/// Not thread-safe: one control thread drives it, as RobotBackend requires.
class CommandExecutor {
 public:
  /// `backend` must outlive the executor and be started (StartBackend()) before the first
  /// Execute().
  explicit CommandExecutor(RobotBackend& backend, ExecutorOptions options = {});
  /// Stops the backend if this executor started it.
  ~CommandExecutor();
  CommandExecutor(const CommandExecutor&) = delete;
  CommandExecutor& operator=(const CommandExecutor&) = delete;

  /// Starts the backend. The executor is the one owner of a backend's lifecycle: it stops the
  /// backend again in StopBackend() or on destruction, whoever puts it on a transport.
  void StartBackend();
  /// Stops the backend if StartBackend() started it and it is not stopped yet.
  void StopBackend();

  /// Validates and executes `command`. Rejected commands are answered too: status kRejected, the
  /// reason, and a frame of the unchanged pose tagged with the command's seq. A move the backend
  /// throws on is answered the same way (reason "backend failed: ..."). Throws only when the
  /// backend fails to report its state or clock.
  CommandOutcome Execute(const msg::HeadCommand& command);

  /// The state and a fresh frame before any command (answers_command_seq 0), for late joiners.
  CommandOutcome Snapshot();

  /// Applies `change` on the backend and records its outcome for Status().
  msg::ChangeOutcome ApplyEnvironmentChange(const msg::EnvironmentChange& change);

  void Say(const msg::Speech& speech);

  /// Makes a running Execute() return soon: the motion wait halts the head and reports
  /// "interrupted", the backend's own waits end (RobotBackend::Interrupt()). Safe from any thread;
  /// for a server that is asked to stop.
  void Interrupt();

  /// Counts a message that could not be decoded (reported as malformed_messages).
  void CountMalformed(std::uint64_t count = 1) { status_.malformed_messages += count; }
  /// Counts a frame that was published (reported as frames_published).
  void CountPublishedFrame() { ++status_.frames_published; }

  /// The current counters, backend description and last environment change.
  msg::ServerStatus Status();

 private:
  CommandOutcome Answer(std::uint64_t seq, msg::CommandStatus status, std::string reason);
  /// Waits for the head to finish the move; returns why it ended away from its target (the
  /// backend's note, or that it was halted), empty when it arrived.
  std::string WaitForMotion(const msg::HeadPose& from, const msg::HeadPose& to, double speed);

  RobotBackend& backend_;
  ExecutorOptions options_;
  HeadLimits limits_;
  msg::ServerStatus status_;
  std::uint64_t last_seq_ = 0;
  bool backend_started_ = false;
  std::atomic<bool> interrupted_{false};
};

}  // namespace naoxcs::server
