#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "client/link/forwarding_robot_link.hpp"

namespace naoxcs::console {

/// Figures the console shows about the link.
struct LinkFigures {
  std::uint64_t commands = 0;
  std::uint64_t link_errors = 0;
  double last_latency_ms = 0.0;  ///< command sent -> answering frame received, last command
  double mean_latency_ms = 0.0;  ///< over every answered command
  std::string last_error;        ///< the newest LinkError message, empty if none
  std::optional<std::chrono::steady_clock::time_point> last_error_at;
  std::optional<std::chrono::steady_clock::time_point> last_answer_at;
};

/// Wraps the robot link the controller uses so the console can watch and stop it: it measures the
/// command round trip, keeps the newest frame and head state, and holds the emergency stop.
///
/// While the emergency stop is engaged, every Execute() except a halt throws client::LinkError, so
/// neither the controller nor a manual move can move the head until the operator releases it.
/// Calls into the wrapped link are serialized, so it is only ever used from one thread at a time
/// (as DdsRobotLink requires). The observers (LatestFrame, LatestStatus, ServerAlive) answer from
/// the last values seen instead of waiting while a command is in flight. Halt() engages the stop at
/// once and sends the halt as soon as the move in flight is answered.
class SupervisedLink final : public client::ForwardingRobotLink {
 public:
  /// `inner` must outlive this object.
  explicit SupervisedLink(client::RobotLink& inner);

  client::StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override;
  std::optional<msg::CameraFrame> LatestFrame() override;
  void Say(const std::string& text) override;
  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds timeout) override;
  std::optional<msg::ServerStatus> LatestStatus() override;
  bool ServerAlive() override;

  /// Engages the emergency stop and sends a halt command, waiting at most `timeout` for the robot
  /// to answer. Returns the head state the robot reported, or nullopt when it did not answer in
  /// time (the stop stays engaged either way).
  std::optional<msg::HeadState> Halt(std::chrono::milliseconds timeout);

  /// Lets the head move again.
  void Release();
  bool halted() const { return halted_.load(); }

  /// The newest head state seen in any answer (nullopt before the first command).
  std::optional<msg::HeadState> LatestHeadState() const;

  LinkFigures figures() const;

 private:
  client::StepResult ExecuteInner(const msg::HeadCommand& command,
                                  std::chrono::milliseconds timeout);
  void RefreshObservations();
  void Record(const client::StepResult& result, std::chrono::steady_clock::duration elapsed);
  void RecordError(const std::string& what);

  std::mutex inner_mutex_;
  std::atomic<bool> halted_{false};
  std::optional<msg::ServerStatus> status_;
  bool alive_ = false;
  std::chrono::steady_clock::time_point observed_at_{};
  static constexpr std::chrono::milliseconds kObserveInterval{100};
  mutable std::mutex mutex_;
  std::optional<msg::HeadState> head_state_;
  std::optional<msg::CameraFrame> frame_;
  LinkFigures figures_;
  double latency_sum_ms_ = 0.0;
  std::uint64_t answered_ = 0;
};

}  // namespace naoxcs::console
