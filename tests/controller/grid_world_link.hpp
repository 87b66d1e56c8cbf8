#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "client/link/robot_link.hpp"

namespace naoxcs::controller::testing {

/// A scripted robot for the controller tests: a head that moves in exact steps and a camera whose
/// 3x3 grid sees a point target: in the centre cell when it is straight ahead, in a side cell when
/// it is 1 to `view_steps` steps off that way, not at all when it is farther. Frames
/// are small bgr8 images with the target cell painted fully red, so the real vision encoder runs.
///
/// Targets are in steps from the body's forward direction: +yaw is to the robot's left, +pitch is
/// down (the NAO convention). The robot clock advances 2 s per 0.1 rad at 0.05 rad/s plus a
/// 100 ms frame period, like the simulator's.
class GridWorldLink final : public client::RobotLink {
 public:
  static constexpr int kCellPixels = 10;
  static constexpr int kFramePixels = 3 * kCellPixels;

  GridWorldLink(int target_yaw_steps, int target_pitch_steps, int view_steps = 1,
                double step_rad = 0.1)
      : target_yaw_(target_yaw_steps * step_rad),
        target_pitch_(target_pitch_steps * step_rad),
        step_rad_(step_rad),
        view_steps_(view_steps) {}

  client::StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds) override {
    command.seq = ++seq_;
    commands.push_back(command);
    client::StepResult result;
    result.state.last_command_seq = command.seq;
    if (reject_all) {
      result.state.status = msg::CommandStatus::kRejected;
      result.state.reason = "scripted rejection";
    } else {
      msg::HeadPose target = pose_;
      switch (command.kind) {
        case msg::HeadCommandKind::kStep:
          target = msg::StepPose(pose_, command.direction, command.step_rad);
          break;
        case msg::HeadCommandKind::kReset:
          target = {};
          break;
        case msg::HeadCommandKind::kSetAngles:
          target = command.target;
          break;
        case msg::HeadCommandKind::kHalt:
          break;
      }
      const double travel = std::max(std::abs(target.yaw_rad - pose_.yaw_rad),
                                     std::abs(target.pitch_rad - pose_.pitch_rad));
      now_ns_ += static_cast<std::int64_t>(std::llround(travel / command.speed_rad_per_s * 1e9));
      pose_ = target;
    }
    now_ns_ += 100'000'000;
    result.state.pose = pose_;
    result.state.stamp_ns = now_ns_;
    result.frame = Render();
    result.frame.answers_command_seq = command.seq;
    latest_ = result.frame;
    return result;
  }

  std::optional<msg::CameraFrame> LatestFrame() override { return latest_; }
  void Say(const std::string& text) override { said.push_back(text); }

  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds) override {
    changes.push_back(change);
    msg::ServerStatus status;
    status.backend = "grid-world";
    status.last_change_seq = ++change_seq_;
    status.last_change_outcome = msg::ChangeOutcome::kApplied;
    if (change.kind == msg::EnvironmentChangeKind::kRotateBody) {
      target_yaw_ -= change.yaw_rad;
    } else if (change.kind == msg::EnvironmentChangeKind::kMoveTarget) {
      target_yaw_ = change.yaw_rad;
      target_pitch_ = change.pitch_rad;
    } else if (change.kind != msg::EnvironmentChangeKind::kScenario ||
               !ApplyScenario(change.scenario)) {
      status.last_change_outcome = msg::ChangeOutcome::kRejected;
      status.last_change_detail = "unsupported change";
    }
    status.robot_time_ns = now_ns_;
    return status;
  }

  std::optional<msg::ServerStatus> LatestStatus() override { return std::nullopt; }

  msg::HeadPose pose() const { return pose_; }

  std::vector<msg::HeadCommand> commands;
  std::vector<std::string> said;
  std::vector<msg::EnvironmentChange> changes;
  bool reject_all = false;

 private:
  bool ApplyScenario(const std::string& name) {
    if (name == "two-left") return SetTarget(2, 0);
    if (name == "one-left") return SetTarget(1, 0);
    if (name == "two-up-two-left") return SetTarget(2, -2);
    if (name == "three-right") return SetTarget(-3, 0);
    return false;
  }
  bool SetTarget(int yaw_steps, int pitch_steps) {
    target_yaw_ = yaw_steps * step_rad_;
    target_pitch_ = pitch_steps * step_rad_;
    return true;
  }

  msg::CameraFrame Render() const {
    msg::CameraFrame frame;
    frame.seq = ++frame_seq_;
    frame.stamp_ns = now_ns_;
    frame.width = kFramePixels;
    frame.height = kFramePixels;
    frame.step_bytes = kFramePixels * 3;
    frame.pose = pose_;
    frame.pixels.assign(static_cast<std::size_t>(kFramePixels * kFramePixels * 3), 40);
    // The target left of the head shows in the left column, below it in the bottom row.
    const long dx = std::lround((target_yaw_ - pose_.yaw_rad) / step_rad_);
    const long dy = std::lround((target_pitch_ - pose_.pitch_rad) / step_rad_);
    if (std::abs(dx) <= view_steps_ && std::abs(dy) <= view_steps_) {
      const int column = dx > 0 ? 0 : (dx < 0 ? 2 : 1);
      const int row = dy < 0 ? 0 : (dy > 0 ? 2 : 1);
      for (int y = row * kCellPixels; y < (row + 1) * kCellPixels; ++y) {
        for (int x = column * kCellPixels; x < (column + 1) * kCellPixels; ++x) {
          auto* p = &frame.pixels[static_cast<std::size_t>((y * kFramePixels + x) * 3)];
          p[0] = 20;
          p[1] = 20;
          p[2] = 230;
        }
      }
    }
    return frame;
  }

  double target_yaw_;
  double target_pitch_;
  double step_rad_;
  int view_steps_;
  msg::HeadPose pose_;
  std::int64_t now_ns_ = 0;
  std::uint64_t seq_ = 0;
  mutable std::uint64_t frame_seq_ = 0;
  std::uint64_t change_seq_ = 0;
  std::optional<msg::CameraFrame> latest_;
};

}  // namespace naoxcs::controller::testing
