#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/ros2_topics.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/wait_set.hpp"
#include "server/backend_options.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::server {

/// Settings of the naoqi-ros2 backend beyond BackendOptions.
struct NaoqiBackendOptions {
  /// How long Start() waits for naoqi_driver's camera before warning that it is not there.
  std::chrono::milliseconds connect_timeout{3000};
  /// A frame answers a move only if it reached us at least this long after the move ended, so it
  /// cannot have been exposed before (one frame period at 10 fps plus transport).
  std::chrono::milliseconds settle{120};
  /// The head counts as arrived when both joints are this close to the target.
  double arrival_tolerance_rad = 0.02;
  /// Without joint states for this long the backend estimates the pose from the commanded
  /// motion (open loop) instead of waiting for feedback that does not come.
  std::chrono::milliseconds feedback_timeout{1000};

  /// Throws std::invalid_argument naming every bad field: connect_timeout, settle >= 0,
  /// arrival_tolerance_rad in (0, 1], feedback_timeout > 0.
  void Validate() const;
};

/// A real NAO through naoqi_driver's ROS 2 interface, on the same Cyclone DDS wire as naoxcs:
/// frames from rt/camera/front/image_raw (rgb8 or bgr8, 10 fps), joint positions from
/// rt/joint_states, head moves to rt/joint_angles (JointAnglesWithSpeed, absolute, speed as a
/// fraction of the joints' maximum velocity), text to rt/speech. No ROS installation is needed.
///
/// The robot streams: MoveHeadTo() returns at once and ReadHead().moving stays true until the
/// measured joints reach the target; CaptureFrame() hands over the first frame that arrived at
/// least `settle` after the requested time. The clock is the workstation's wall clock (NowNs()),
/// frames keep the robot's header stamp. Environment changes cannot be made by the backend: it
/// answers kOperatorMustAct with what a person has to do.
class NaoqiBackend final : public RobotBackend {
 public:
  /// NAO's head joints: the range of the joints and their maximum velocity (Aldebaran's joint
  /// specification; HeadPitch is the slower of the two).
  static constexpr double kMaxJointSpeedRadPerS = 7.19407;

  explicit NaoqiBackend(const BackendOptions& options, NaoqiBackendOptions naoqi = {});
  ~NaoqiBackend() override;

  std::string_view name() const override { return "naoqi-ros2"; }
  std::uint32_t capabilities() const override;
  HeadLimits limits() const override;
  msg::ClockMode clock_mode() const override { return msg::ClockMode::kRobot; }

  void Start() override;
  void Stop() override;

  void MoveHeadTo(const msg::HeadPose& target, double speed_rad_per_s) override;
  void HaltHead() override;
  HeadReading ReadHead() override;

  std::optional<msg::CameraFrame> CaptureFrame(std::int64_t not_before_ns,
                                               std::chrono::milliseconds timeout) override;
  std::int64_t NowNs() override;

  void Say(std::string_view text) override;
  ChangeResult ApplyEnvironmentChange(const msg::EnvironmentChange& change) override;

  /// The DDS name of naoqi_driver's topic `base` (e.g. "joint_states") under the configured
  /// namespace: "rt/<namespace>/<base>".
  std::string TopicName(std::string_view base) const;

  /// Images dropped because they could not be decoded or have an encoding naoxcs cannot use.
  std::uint64_t rejected_images() const { return rejected_images_; }

 private:
  struct Dds;
  struct Motion {
    msg::HeadPose from;
    msg::HeadPose target;
    double speed_rad_per_s = 0.0;
    std::int64_t start_ns = 0;
  };

  void Drain();
  void SendAngles(const msg::HeadPose& pose, double speed_fraction);
  msg::HeadPose EstimatedPose(std::int64_t now_ns) const;

  BackendOptions options_;
  NaoqiBackendOptions naoqi_;
  std::unique_ptr<Dds> dds_;
  // Newest image, when it was first seen (NowNs), and the newest measured joints.
  std::optional<msg::CameraFrame> latest_frame_;
  std::int64_t latest_frame_seen_ns_ = 0;
  std::optional<msg::HeadPose> measured_;
  std::int64_t measured_at_ns_ = 0;
  std::optional<Motion> motion_;
  msg::HeadPose commanded_;
  std::uint64_t frame_seq_ = 0;
  std::uint64_t rejected_images_ = 0;
};

}  // namespace naoxcs::server
