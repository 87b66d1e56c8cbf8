#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "server/backend_options.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::server {

/// A real NAO through naoqi_driver's (naoqi_driver2's) ROS 2 interface, on the same Cyclone DDS
/// wire as naoxcs: frames from the relative camera/front/image_raw (rgb8, 10 fps, QVGA by default),
/// joint positions from /joint_states, head moves to /joint_angles (JointAnglesWithSpeed,
/// absolute, speed as a fraction of the joints' maximum velocity), text to /speech. No ROS
/// installation is needed, but the DDS configuration must not set a discovery tag.
///
/// The robot streams: MoveHeadTo() returns at once and ReadHead().moving stays true until the
/// measured joints reach the target or stop; CaptureFrame() hands over the settle_frames-th frame
/// that arrived after the requested time. The clock is the workstation's wall clock (NowNs()),
/// frames keep the robot's header stamp. Environment changes cannot be made by the backend: it
/// answers kOperatorMustAct with what a person has to do.
class NaoqiBackend final : public RobotBackend {
 public:
  /// HeadPitch's maximum velocity (Aldebaran's joint specification), the slower head joint.
  static constexpr double kMaxJointSpeedRadPerS = 7.19407;

  /// Reads options.naoqi (the image size is the driver's); throws std::invalid_argument when either
  /// is bad.
  explicit NaoqiBackend(const BackendOptions& options);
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
  std::string DriverStatus() override;
  std::string LastMoveNote() override { return note_; }

  /// The DDS name of naoqi_driver's topic `ros_name` resolved as ROS 2 resolves it: an absolute
  /// name ("/joint_states") is "rt/joint_states" whatever the namespace, a relative one
  /// ("camera/front/image_raw") is "rt/<namespace>/camera/front/image_raw".
  std::string TopicName(std::string_view ros_name) const;

  /// What of naoqi_driver is not there: one line per missing topic, empty when all are matched.
  std::string MissingDriverTopics() const;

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
  struct Arrived {
    std::int64_t seen_ns = 0;
    msg::CameraFrame frame;
  };

  void Drain();
  void TakeImages(std::int64_t now);
  void SendAngles(const msg::HeadPose& pose, double speed_fraction);
  msg::HeadPose EstimatedPose(std::int64_t now_ns) const;
  bool FeedbackFresh(std::int64_t now_ns) const;
  bool Stationary(std::int64_t now_ns) const;

  NaoqiBackendOptions naoqi_;
  std::unique_ptr<Dds> dds_;
  // The newest frames (at most settle_frames) and when each was first seen (NowNs).
  std::deque<Arrived> frames_;
  std::optional<msg::HeadPose> measured_;
  std::int64_t measured_at_ns_ = 0;
  // Where the measured head last moved by more than stationary_rad, and when.
  msg::HeadPose still_pose_;
  std::int64_t still_since_ns_ = 0;
  std::optional<Motion> motion_;
  std::string note_;
  msg::HeadPose commanded_;
  std::uint64_t frame_seq_ = 0;
  std::uint64_t rejected_images_ = 0;
};

}  // namespace naoxcs::server
