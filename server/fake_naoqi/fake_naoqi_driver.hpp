#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/ros2_messages.hpp"
#include "common/messages.hpp"

namespace naoxcs::server {

/// How the stand-in for naoqi_driver behaves. The defaults imitate naoqi_driver2 2.1 on a NAO
/// (src/naoqi_driver.cpp, src/converters/camera.cpp, src/subscribers/teleop.cpp,
/// share/boot_config.json); the other fields inject the faults a user meets.
struct FakeNaoqiOptions {
  std::uint32_t domain = 0;
  /// The driver node's namespace: it prefixes the relative camera topic only.
  std::string ros_namespace;
  double frame_rate_hz = 10.0;        ///< boot_config.json: front_camera fps 10
  double joint_state_rate_hz = 50.0;  ///< boot_config.json: joint_states frequency 50
  std::uint32_t width = 320;          ///< QVGA, boot_config.json's resolution 1
  std::uint32_t height = 240;
  std::string encoding = "rgb8";  ///< the front camera's fixed colour space
  /// The image publisher's reliability: image_transport's default profile is reliable.
  bool reliable_images = true;
  /// Fault: publish std_msgs/String instead of sensor_msgs/Image on the camera topic (a type
  /// name naoxcs does not expect).
  bool wrong_image_type = false;
  /// Fault: no /joint_angles subscriber (a driver built without the teleop subscriber).
  bool subscribe_joint_angles = true;
  /// A target pitch within `stall_band_rad` of NAO's yaw-dependent pitch limit is not reached:
  /// the joint stops `stall_short_rad` before it, as NAO's servos do against the shell.
  double stall_band_rad = 0.05;
  double stall_short_rad = 0.03;
};

/// A stand-in for naoqi_driver on the robot, speaking only naoqi_driver2's ROS 2 topics and types:
/// publishes sensor_msgs/Image on camera/front/image_raw (relative to the namespace) only while
/// someone subscribes, each image showing the head where it was one frame period before it was
/// fetched and stamped at fetch time; publishes sensor_msgs/JointState on /joint_states always;
/// moves the two head joints towards the last /joint_angles command (absolute; `relative` adds to
/// the present angles) at the commanded fraction of NAO's maximum joint speed, clamped to NAO's
/// head limits; records /speech.
class FakeNaoqiDriver {
 public:
  /// Fills `rgb` (width * height * 3 bytes) with the view at `pose`. The default paints red and
  /// writes the pose as two floats into bytes 3..10, for tests to read back.
  using Renderer = std::function<void(const msg::HeadPose& pose, std::uint32_t width,
                                      std::uint32_t height, std::vector<std::uint8_t>& rgb)>;

  explicit FakeNaoqiDriver(FakeNaoqiOptions options, Renderer renderer = {});
  ~FakeNaoqiDriver();
  FakeNaoqiDriver(const FakeNaoqiDriver&) = delete;
  FakeNaoqiDriver& operator=(const FakeNaoqiDriver&) = delete;

  /// The pose an image written by the default renderer shows.
  static msg::HeadPose ExposedPose(const std::vector<std::uint8_t>& rgb);

  std::atomic<bool> publish_joint_states{true};

  ros2::JointAnglesWithSpeed last_command();
  std::size_t commands();
  std::vector<std::string> spoken();
  msg::HeadPose pose();
  std::uint64_t images_published() const { return images_published_; }
  /// The reliability of the readers matched to the image publisher: true when every one is
  /// reliable (false when none is matched).
  bool image_readers_reliable();

 private:
  struct Dds;
  void Loop();
  void Step(double dt_s);
  void PublishJointState(std::int64_t stamp_ns);
  void PublishImage(std::int64_t stamp_ns);

  FakeNaoqiOptions options_;
  Renderer renderer_;
  std::unique_ptr<Dds> dds_;
  std::mutex mutex_;
  msg::HeadPose joints_;
  msg::HeadPose target_;
  msg::HeadPose exposed_;  // the pose the camera buffer holds: the previous frame's
  double speed_rad_per_s_ = 0.0;
  ros2::JointAnglesWithSpeed last_command_;
  std::size_t commands_ = 0;
  std::vector<std::string> spoken_;
  std::atomic<std::uint64_t> images_published_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace naoxcs::server
