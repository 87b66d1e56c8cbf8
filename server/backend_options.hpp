#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace naoxcs::server {

/// The camera image every backend delivers.
struct CameraOptions {
  int width = 320;
  int height = 240;
  double frame_rate_hz = 10.0;  ///< camera rate of streaming backends (and the sim's frame period)

  /// Throws std::invalid_argument naming every bad field: width and height in 16..4096,
  /// frame_rate_hz > 0.
  void Validate() const;
};

/// The simulated worlds of the sim and mock backends.
struct SimOptions {
  std::uint64_t seed = 1;        ///< seeds every random choice of a simulated world
  std::string scenario;          ///< sim: scenario name or file (empty: the default scenario)
  std::string world_image;       ///< sim: a photograph wrapped around the robot
  double realtime_factor = 0.0;  ///< 0 = as fast as the client asks; 1 = like the robot

  /// Throws std::invalid_argument when realtime_factor is not a finite number >= 0.
  void Validate() const;
};

/// The naoqi-ros2 backend: where naoqi_driver is and how the backend follows the head.
struct NaoqiBackendOptions {
  std::uint32_t domain = 0;   ///< the DDS domain of the robot (ROS_DOMAIN_ID)
  std::string ros_namespace;  ///< namespace of naoqi_driver's topics ("" = none)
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

/// Everything a backend may be configured with from naoxcs-server's command line: the camera,
/// which every backend has, and one part per kind of backend, which only that kind reads.
struct BackendOptions {
  CameraOptions camera;
  SimOptions sim;
  NaoqiBackendOptions naoqi;
};

}  // namespace naoxcs::server
