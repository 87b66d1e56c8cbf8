#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/messages.hpp"
#include "common/nao_head.hpp"

namespace naoxcs::server {

/// At head yaw `yaw_rad` the pitch must lie in [pitch_min_rad, pitch_max_rad].
struct PitchRangeAtYaw {
  double yaw_rad = 0.0;
  double pitch_min_rad = 0.0;
  double pitch_max_rad = 0.0;
};

/// The joint range and motion limits of a robot head. Commands outside the hard limits
/// (non-finite values, speeds outside [min_speed_rad_per_s, max_speed_rad_per_s], steps outside
/// (0, max_step_rad])
/// are rejected; targets outside the joint range are clamped to it.
struct HeadLimits {
  double yaw_min_rad = nao::kHeadYawMinRad;
  double yaw_max_rad = nao::kHeadYawMaxRad;
  double pitch_min_rad = nao::kHeadPitchMinRad;
  double pitch_max_rad = nao::kHeadPitchMaxRad;
  /// Slower moves are rejected: at 0.01 rad/s the longest step (max_step_rad) takes 100 s.
  double min_speed_rad_per_s = 0.01;
  double max_speed_rad_per_s = 8.0;
  double max_step_rad = 1.0;
  /// Where the pitch range depends on yaw (NAO's head keeps clear of its shell): rows sorted by
  /// yaw, interpolated linearly in between and held beyond the ends, narrowing the pitch range
  /// above. Empty: the pitch range is the same at every yaw.
  std::vector<PitchRangeAtYaw> pitch_range_by_yaw;
};

/// What the head joints report.
struct HeadReading {
  msg::HeadPose pose;
  bool moving = false;
};

/// Result of asking a backend to change the environment.
struct ChangeResult {
  msg::ChangeOutcome outcome = msg::ChangeOutcome::kRejected;
  std::string detail;  ///< what was applied, what the operator must do, or why it was refused
};

/// A robot head with a camera, as the server drives it.
///
/// The interface fits both a synchronous simulator and a streaming real robot:
/// - MoveHeadTo() starts a move and may return before it ends (a real robot) or after (a
///   simulator, which advances its own clock by the travel time). ReadHead().moving tells which.
/// - CaptureFrame() returns the next image captured at or after robot time `not_before_ns`, waiting
/// at
///   most `timeout` of wall time: a simulator renders one (advancing its clock by a frame period),
///   a streaming robot hands over the first frame of its stream that is new enough.
/// - NowNs() is the robot's clock (simulated or real) in nanoseconds.
/// All calls come from the server's one control thread; a backend with threads of its own keeps
/// them behind this interface. Errors are thrown as exceptions; a missing frame is std::nullopt.
class RobotBackend {
 public:
  virtual ~RobotBackend() = default;

  virtual std::string_view name() const = 0;
  /// A bitwise OR of msg::Capability values.
  virtual std::uint32_t capabilities() const = 0;
  virtual HeadLimits limits() const = 0;
  virtual msg::ClockMode clock_mode() const = 0;

  /// Lifecycle: Start() before any other call but the getters above; Stop() halts the head and
  /// releases devices. Both are called exactly once by HeadServer.
  virtual void Start() = 0;
  virtual void Stop() = 0;

  /// Starts moving the head to `target` (already within limits()) at `speed_rad_per_s`.
  virtual void MoveHeadTo(const msg::HeadPose& target, double speed_rad_per_s) = 0;
  /// Stops the head where it is, at once.
  virtual void HaltHead() = 0;
  virtual HeadReading ReadHead() = 0;
  /// Once ReadHead() no longer reports the last move as moving: why it ended away from its
  /// target (e.g. the head stopped short), empty when it arrived. Reported in head_state.
  virtual std::string LastMoveNote() { return {}; }

  virtual std::optional<msg::CameraFrame> CaptureFrame(std::int64_t not_before_ns,
                                                       std::chrono::milliseconds timeout) = 0;
  virtual std::int64_t NowNs() = 0;

  /// Says `text` aloud (or logs it where the robot has no voice).
  virtual void Say(std::string_view text) = 0;
  virtual ChangeResult ApplyEnvironmentChange(const msg::EnvironmentChange& change) = 0;

  /// For a backend that drives a robot through a separate driver process: "present", or
  /// "missing: " and what is missing. Empty for backends without one.
  virtual std::string DriverStatus() { return {}; }

  /// Makes every wait of the control thread inside this backend (pacing, a frame capture) return
  /// soon, now and from then on. The only call allowed from another thread: the server makes it
  /// when it is asked to stop. The default suits a backend whose waits are all short.
  virtual void Interrupt() {}
};

}  // namespace naoxcs::server
