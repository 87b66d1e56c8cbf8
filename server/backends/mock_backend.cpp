#include "server/backends/mock_backend.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/log.hpp"

namespace naoxcs::server {
namespace {

constexpr int kMarkerHalfSize = 4;
constexpr std::uint8_t kBackground = 40;

}  // namespace

MockBackend::MockBackend(const BackendOptions& options)
    : camera_(options.camera), sim_(options.sim) {
  camera_.Validate();
  sim_.Validate();
}

std::uint32_t MockBackend::capabilities() const {
  return msg::kCapSimulatedClock | msg::kCapSpeech | msg::kCapAppliesEnvironmentChanges;
}

msg::ClockMode MockBackend::clock_mode() const {
  return sim_.realtime_factor > 0.0 ? msg::ClockMode::kSimulatedPaced
                                    : msg::ClockMode::kSimulatedFast;
}

void MockBackend::Start() {
  if (started_) throw std::logic_error("mock backend started twice");
  started_ = true;
}

void MockBackend::Stop() {
  started_ = false;
}

void MockBackend::MoveHeadTo(const msg::HeadPose& target, double speed_rad_per_s) {
  const double distance = std::max(std::abs(target.yaw_rad - pose_.yaw_rad),
                                   std::abs(target.pitch_rad - pose_.pitch_rad));
  const double seconds = speed_rad_per_s > 0.0 ? distance / speed_rad_per_s : 0.0;
  now_ns_ += static_cast<std::int64_t>(std::llround(seconds * 1e9));
  if (sim_.realtime_factor > 0.0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds / sim_.realtime_factor));
  }
  pose_ = target;
}

std::pair<int, int> MockBackend::MarkerCenter(const msg::HeadPose& pose, const HeadLimits& limits,
                                              int width, int height) {
  const double u = (limits.yaw_max_rad - pose.yaw_rad) / (limits.yaw_max_rad - limits.yaw_min_rad);
  const double v =
      (pose.pitch_rad - limits.pitch_min_rad) / (limits.pitch_max_rad - limits.pitch_min_rad);
  const int column = std::clamp(static_cast<int>(std::lround(u * (width - 1))), 0, width - 1);
  const int row = std::clamp(static_cast<int>(std::lround(v * (height - 1))), 0, height - 1);
  return {column, row};
}

std::optional<msg::CameraFrame> MockBackend::CaptureFrame(std::int64_t not_before_ns,
                                                          std::chrono::milliseconds /*timeout*/) {
  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / camera_.frame_rate_hz));
  now_ns_ = std::max(now_ns_, not_before_ns) + period_ns;

  msg::CameraFrame frame;
  frame.seq = ++frame_seq_;
  frame.stamp_ns = now_ns_;
  frame.width = static_cast<std::uint32_t>(camera_.width);
  frame.height = static_cast<std::uint32_t>(camera_.height);
  frame.encoding = msg::PixelEncoding::kBgr8;
  frame.step_bytes = frame.width * 3;
  frame.pose = pose_;
  frame.pixels.assign(std::size_t{frame.step_bytes} * frame.height, kBackground);
  const auto [cx, cy] = MarkerCenter(pose_, limits_, camera_.width, camera_.height);
  for (int y = std::max(0, cy - kMarkerHalfSize);
       y <= std::min(camera_.height - 1, cy + kMarkerHalfSize); ++y) {
    for (int x = std::max(0, cx - kMarkerHalfSize);
         x <= std::min(camera_.width - 1, cx + kMarkerHalfSize); ++x) {
      std::uint8_t* pixel = &frame.pixels[std::size_t(y) * frame.step_bytes + std::size_t(x) * 3];
      pixel[0] = 0;
      pixel[1] = 255;
      pixel[2] = 0;
    }
  }
  return frame;
}

void MockBackend::Say(std::string_view text) {
  NAOXCS_LOG(kInfo, "mock robot says: " << text);
  spoken_.emplace_back(text);
}

ChangeResult MockBackend::ApplyEnvironmentChange(const msg::EnvironmentChange& change) {
  std::ostringstream detail;
  switch (change.kind) {
    case msg::EnvironmentChangeKind::kMoveTarget:
    case msg::EnvironmentChangeKind::kRotateBody:
      if (!std::isfinite(change.yaw_rad) || !std::isfinite(change.pitch_rad)) {
        return {msg::ChangeOutcome::kRejected, "yaw_rad and pitch_rad must be finite"};
      }
      detail << "mock recorded " << msg::ToString(change.kind) << " yaw " << change.yaw_rad
             << " rad, pitch " << change.pitch_rad << " rad (it has no world to change)";
      break;
    case msg::EnvironmentChangeKind::kScenario:
      if (change.scenario.empty()) return {msg::ChangeOutcome::kRejected, "scenario name is empty"};
      detail << "mock recorded scenario '" << change.scenario << "' (it has no world to change)";
      break;
    case msg::EnvironmentChangeKind::kRandomize:
      detail << "mock recorded randomize with seed " << change.seed
             << " (it has no world to change)";
      break;
    default:
      return {msg::ChangeOutcome::kRejected, "unknown change kind"};
  }
  changes_.push_back(change);
  return {msg::ChangeOutcome::kApplied, detail.str()};
}

}  // namespace naoxcs::server
