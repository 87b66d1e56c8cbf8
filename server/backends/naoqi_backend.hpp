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

/// Settings of the naoqi-ros2 backend beyond BackendOptions.
struct NaoqiBackendOptions {
  /// How long Start() waits for naoqi_driver's topics (a publisher of joint states and of the
  /// camera, a subscriber of joint angles) before it reports the driver missing.
  std::chrono::milliseconds connect_timeout{3000};
  /// Start() throws when the driver is still missing after connect_timeout.
  bool require_driver = false;
  /// CaptureFrame(t) hands over the n-th frame that reached us after t. naoqi_driver stamps an
  /// image when it fetches it from the camera, so the first frame after the head stopped may
  /// have been exposed up to one frame period before; the second cannot.
  std::uint32_t settle_frames = 2;
  /// The head has arrived when both joints are this close to the target ...
  double arrival_tolerance_rad = 0.02;
  /// ... or when neither joint has moved more than `stationary_rad` for `stationary_window`
  /// (servos stop short of targets near the joint limits); ReadHead() then says so in its note.
  double stationary_rad = 0.005;
  std::chrono::milliseconds stationary_window{150};
  /// HaltHead() commands the measured pose at this fraction of the maximum joint speed: at full
  /// speed the head snaps to wherever the command says.
  double halt_speed_fraction = 0.2;
  /// Subscribe to the camera reliably (naoqi_driver's image publisher is reliable): over WiFi a
  /// best-effort reader loses a whole 230 KB frame when one fragment is lost.
  bool reliable_images = true;
  /// Without joint states for this long the backend estimates the pose from the commanded
  /// motion (open loop) instead of waiting for feedback that does not come.
  std::chrono::milliseconds feedback_timeout{1000};

  /// Throws std::invalid_argument naming every bad field: connect_timeout >= 0,
  /// settle_frames >= 1, arrival_tolerance_rad, stationary_rad, halt_speed_fraction in (0, 1],
  /// stationary_window, feedback_timeout > 0.
  void Validate() const;
};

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

  BackendOptions options_;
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
