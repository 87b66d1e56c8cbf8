#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "client/link/robot_link.hpp"

namespace naoxcs::console {

/// A robot link that opens itself in the background, so the console comes up (and its page is
/// served) before the robot does: "waiting for the robot" until a server answers.
///
/// A thread of its own calls `open` until it returns a link, waiting `retry` after each failure
/// (an exception; its message is kept as last_error()). Until then LatestStatus() and
/// LatestFrame() are empty, ServerAlive() is false and Execute(), Say() and
/// RequestEnvironmentChange() throw client::LinkError saying the robot is awaited; afterwards
/// every call goes to the opened link. Like the links it wraps, it expects its calls from one
/// thread at a time (SupervisedLink serializes them).
class DeferredLink final : public client::RobotLink {
 public:
  /// Opens a link, or throws; it should give up within a bounded time (a connect timeout).
  using Opener = std::function<std::unique_ptr<client::RobotLink>()>;
  /// Runs on the opening thread once a link is open, before any other call can reach it (e.g.
  /// to ask for the starting scenario). An exception it throws is logged, and the link is used.
  using OnOpen = std::function<void(client::RobotLink&)>;

  /// Starts opening at once. Throws std::invalid_argument for an empty `open` or a negative
  /// `retry`.
  DeferredLink(Opener open, OnOpen on_open, std::chrono::milliseconds retry);
  /// Stops retrying (waiting for an attempt under way to end) and closes the link.
  ~DeferredLink() override;
  DeferredLink(const DeferredLink&) = delete;
  DeferredLink& operator=(const DeferredLink&) = delete;

  client::StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override;
  std::optional<msg::CameraFrame> LatestFrame() override;
  void Say(const std::string& text) override;
  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds timeout) override;
  std::optional<msg::ServerStatus> LatestStatus() override;
  bool ServerAlive() override;

  /// Whether the link is open.
  bool is_open() const;
  /// Waits at most `timeout` for the link to open; returns is_open().
  bool WaitUntilOpen(std::chrono::milliseconds timeout);
  /// Failed attempts so far.
  std::uint64_t attempts_failed() const;
  /// The newest failed attempt's message, empty if none failed.
  std::string last_error() const;

 private:
  void Run();
  /// The open link, or null.
  client::RobotLink* Inner() const;
  /// The open link; throws client::LinkError while there is none.
  client::RobotLink& Required() const;

  const Opener open_;
  const OnOpen on_open_;
  const std::chrono::milliseconds retry_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool stopping_ = false;
  std::unique_ptr<client::RobotLink> inner_;  // set once, under mutex_
  std::uint64_t failed_ = 0;
  std::string last_error_;
  std::thread thread_;
};

}  // namespace naoxcs::console
