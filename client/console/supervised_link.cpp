#include "client/console/supervised_link.hpp"

#include <utility>

namespace naoxcs::console {

SupervisedLink::SupervisedLink(client::RobotLink& inner) : ForwardingRobotLink(inner) {}

client::StepResult SupervisedLink::Execute(msg::HeadCommand command,
                                           std::chrono::milliseconds timeout) {
  if (command.kind == msg::HeadCommandKind::kHalt) {
    // Engaged before waiting, so no command can follow the move in flight; the halt itself goes
    // out as soon as that move is answered (the wrapped link is used from one thread at a time).
    halted_.store(true);
    std::lock_guard lock(inner_mutex_);
    return ExecuteInner(command, timeout);
  }
  if (halted_.load()) {
    throw client::LinkError("emergency stop engaged: release it before moving the head");
  }
  std::lock_guard lock(inner_mutex_);
  if (halted_.load()) {
    throw client::LinkError("emergency stop engaged: release it before moving the head");
  }
  return ExecuteInner(command, timeout);
}

client::StepResult SupervisedLink::ExecuteInner(const msg::HeadCommand& command,
                                                std::chrono::milliseconds timeout) {
  const auto start = std::chrono::steady_clock::now();
  try {
    client::StepResult result = inner().Execute(command, timeout);
    Record(result, std::chrono::steady_clock::now() - start);
    RefreshObservations();
    return result;
  } catch (const client::LinkError& e) {
    RecordError(e.what());
    throw;
  }
}

// While a fast lockstep run keeps the wrapped link busy, the observers would never get their
// turn; the command path refreshes what they report, a few times a second.
void SupervisedLink::RefreshObservations() {
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(mutex_);
    if (now - observed_at_ < kObserveInterval) return;
    observed_at_ = now;
  }
  std::optional<msg::ServerStatus> status = inner().LatestStatus();
  const bool alive = inner().ServerAlive();
  std::lock_guard lock(mutex_);
  if (status) status_ = std::move(status);
  alive_ = alive;
}

std::optional<msg::CameraFrame> SupervisedLink::LatestFrame() {
  std::unique_lock inner_lock(inner_mutex_, std::try_to_lock);
  std::optional<msg::CameraFrame> fresh;
  if (inner_lock.owns_lock()) fresh = inner().LatestFrame();
  std::lock_guard lock(mutex_);
  if (fresh && (!frame_ || fresh->seq != frame_->seq)) frame_ = std::move(fresh);
  return frame_;
}

void SupervisedLink::Say(const std::string& text) {
  std::lock_guard lock(inner_mutex_);
  inner().Say(text);
}

msg::ServerStatus SupervisedLink::RequestEnvironmentChange(msg::EnvironmentChange change,
                                                           std::chrono::milliseconds timeout) {
  std::lock_guard inner_lock(inner_mutex_);
  try {
    msg::ServerStatus status = inner().RequestEnvironmentChange(std::move(change), timeout);
    std::lock_guard lock(mutex_);
    status_ = status;
    return status;
  } catch (const client::LinkError& e) {
    RecordError(e.what());
    throw;
  }
}

std::optional<msg::ServerStatus> SupervisedLink::LatestStatus() {
  std::unique_lock inner_lock(inner_mutex_, std::try_to_lock);
  std::optional<msg::ServerStatus> fresh;
  if (inner_lock.owns_lock()) fresh = inner().LatestStatus();
  std::lock_guard lock(mutex_);
  if (fresh) status_ = std::move(fresh);
  return status_;
}

bool SupervisedLink::ServerAlive() {
  std::unique_lock inner_lock(inner_mutex_, std::try_to_lock);
  if (inner_lock.owns_lock()) {
    const bool alive = inner().ServerAlive();
    std::lock_guard lock(mutex_);
    alive_ = alive;
    return alive;
  }
  std::lock_guard lock(mutex_);
  return alive_;
}

std::optional<msg::HeadState> SupervisedLink::Halt(std::chrono::milliseconds timeout) {
  msg::HeadCommand halt;
  halt.kind = msg::HeadCommandKind::kHalt;
  try {
    return Execute(halt, timeout).state;
  } catch (const client::LinkError&) {
    return std::nullopt;
  }
}

void SupervisedLink::Release() {
  halted_.store(false);
}

std::optional<msg::HeadState> SupervisedLink::LatestHeadState() const {
  std::lock_guard lock(mutex_);
  return head_state_;
}

LinkFigures SupervisedLink::figures() const {
  std::lock_guard lock(mutex_);
  return figures_;
}

void SupervisedLink::Record(const client::StepResult& result,
                            std::chrono::steady_clock::duration elapsed) {
  const double ms = std::chrono::duration<double, std::milli>(elapsed).count();
  std::lock_guard lock(mutex_);
  ++figures_.commands;
  ++answered_;
  latency_sum_ms_ += ms;
  figures_.last_latency_ms = ms;
  figures_.mean_latency_ms = latency_sum_ms_ / static_cast<double>(answered_);
  figures_.last_answer_at = std::chrono::steady_clock::now();
  head_state_ = result.state;
  if (!frame_ || result.frame.seq != frame_->seq) frame_ = result.frame;
}

void SupervisedLink::RecordError(const std::string& what) {
  std::lock_guard lock(mutex_);
  ++figures_.commands;
  ++figures_.link_errors;
  figures_.last_error = what;
  figures_.last_error_at = std::chrono::steady_clock::now();
}

}  // namespace naoxcs::console
