#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "client/link/robot_link.hpp"

namespace naoxcs::console {

/// What the console knows about the camera stream.
struct FrameFigures {
  std::uint64_t frames_seen = 0;   ///< distinct frames seen since start
  std::uint64_t last_seq = 0;      ///< 0 before the first frame
  double frames_per_second = 0.0;  ///< over the last two seconds
  std::optional<double> age_ms;    ///< since the newest frame arrived; nullopt before the first
};

/// Follows the robot's newest camera frame on its own thread, so any number of viewers can share
/// it without touching the link, and measures the frame rate the operator sees.
class FrameMonitor {
 public:
  /// Polls `link.LatestFrame()` every `poll`. `link` must outlive this object.
  explicit FrameMonitor(client::RobotLink& link,
                        std::chrono::milliseconds poll = std::chrono::milliseconds(20));
  ~FrameMonitor();
  FrameMonitor(const FrameMonitor&) = delete;
  FrameMonitor& operator=(const FrameMonitor&) = delete;

  /// The newest frame (nullptr before the first).
  std::shared_ptr<const msg::CameraFrame> latest() const;

  /// Waits at most `timeout` for a frame with a seq other than `seq`; returns it, or nullptr on
  /// timeout or when the monitor stops.
  std::shared_ptr<const msg::CameraFrame> WaitForNewer(std::uint64_t seq,
                                                       std::chrono::milliseconds timeout);

  FrameFigures figures() const;

  /// Ends the polling thread and wakes every waiter; called by the destructor.
  void Stop();

 private:
  void Poll();

  client::RobotLink& link_;
  const std::chrono::milliseconds poll_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool stop_ = false;
  std::shared_ptr<const msg::CameraFrame> latest_;
  std::optional<std::chrono::steady_clock::time_point> latest_at_;
  std::deque<std::chrono::steady_clock::time_point> arrivals_;
  std::uint64_t frames_seen_ = 0;
  std::thread thread_;
};

}  // namespace naoxcs::console
