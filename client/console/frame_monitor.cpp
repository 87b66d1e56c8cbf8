#include "client/console/frame_monitor.hpp"

#include <exception>

#include "common/log.hpp"

namespace naoxcs::console {

namespace {
constexpr auto kRateWindow = std::chrono::seconds(2);
}

FrameMonitor::FrameMonitor(client::RobotLink& link, std::chrono::milliseconds poll)
    : link_(link), poll_(poll), thread_([this] { Poll(); }) {}

FrameMonitor::~FrameMonitor() {
  Stop();
}

void FrameMonitor::Stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::shared_ptr<const msg::CameraFrame> FrameMonitor::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

std::shared_ptr<const msg::CameraFrame> FrameMonitor::WaitForNewer(
    std::uint64_t seq, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  const bool got = changed_.wait_for(
      lock, timeout, [&] { return stop_ || (latest_ != nullptr && latest_->seq != seq); });
  if (!got || stop_) return nullptr;
  return latest_;
}

FrameFigures FrameMonitor::figures() const {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  FrameFigures f;
  f.frames_seen = frames_seen_;
  f.last_seq = latest_ ? latest_->seq : 0;
  std::size_t recent = 0;
  for (const auto& t : arrivals_) {
    if (now - t <= kRateWindow) ++recent;
  }
  f.frames_per_second =
      static_cast<double>(recent) / std::chrono::duration<double>(kRateWindow).count();
  if (latest_at_) f.age_ms = std::chrono::duration<double, std::milli>(now - *latest_at_).count();
  return f;
}

void FrameMonitor::Poll() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    lock.unlock();
    std::optional<msg::CameraFrame> frame;
    try {
      frame = link_.LatestFrame();
    } catch (const std::exception& e) {
      NAOXCS_LOG(kDebug, "console: reading the latest frame failed: " << e.what());
    }
    lock.lock();
    if (frame && (latest_ == nullptr || frame->seq != latest_->seq)) {
      const auto now = std::chrono::steady_clock::now();
      latest_ = std::make_shared<const msg::CameraFrame>(std::move(*frame));
      latest_at_ = now;
      ++frames_seen_;
      arrivals_.push_back(now);
      while (!arrivals_.empty() && now - arrivals_.front() > kRateWindow) arrivals_.pop_front();
      changed_.notify_all();
    }
    changed_.wait_for(lock, poll_, [&] { return stop_; });
  }
}

}  // namespace naoxcs::console
