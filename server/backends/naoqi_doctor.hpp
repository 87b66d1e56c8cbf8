#pragma once

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace naoxcs::server {

struct BackendOptions;

/// What `naoxcs-server --backend naoqi-ros2 --check` looks at.
struct NaoqiDoctorOptions {
  std::uint32_t domain = 0;
  std::string ros_namespace;    ///< as --naoqi-namespace
  bool reliable_images = true;  ///< as the backend will subscribe (false: --best-effort-images)
  /// The Cyclone configuration to check for a discovery tag (CYCLONEDDS_URI's form); the
  /// participant itself uses the process's CYCLONEDDS_URI.
  std::string cyclonedds_uri;
  /// How long to listen for the driver's endpoints, and then for one image and joint state.
  std::chrono::milliseconds discovery_time{3000};
  std::chrono::milliseconds sample_timeout{3000};
};

/// One line of the checklist: what was checked, what was seen, and the fix when it failed.
struct DoctorCheck {
  std::string name;
  bool ok = false;
  std::string detail;
  std::string fix;  ///< empty when ok
};

/// The checklist; ok() when every check passed.
struct DoctorReport {
  std::vector<DoctorCheck> checks;
  /// Every "rt/" topic discovered: "publication|subscription <topic> <type> <reliability>".
  std::vector<std::string> discovered;
  bool ok() const;
  /// The checklist as printed: one "[ ok ]" or "[FAIL]" line per check, each failure followed by
  /// its fix, then the discovered ROS topics.
  void Print(std::ostream& out) const;
};

/// Joins the domain and compares what naoqi_driver offers with what the naoqi-ros2 backend needs:
/// no discovery tag in the configuration; a publisher of camera/front/image_raw (under the
/// namespace) and of /joint_states, a subscriber of /joint_angles and of /speech, each with
/// naoqi_driver2's DDS type name and compatible reliability (DDS built-in publication and
/// subscription topics); one image in rgb8 or bgr8 with a consistent size; HeadYaw and HeadPitch
/// in joint_states. Each failure names its likely cause and fix (driver not started, wrong RMW,
/// domain, localhost-only discovery, namespace, tag, firewall or multicast).
DoctorReport RunNaoqiDoctor(const NaoqiDoctorOptions& options);

/// `naoxcs-server --check`: runs the doctor for `backend_name` (only "naoqi-ros2" has one;
/// others throw std::invalid_argument) with the server's options and CYCLONEDDS_URI, prints the
/// checklist to `out`, and returns the exit code: 0 when every check passed, 1 otherwise.
int RunBackendCheck(const std::string& backend_name, const BackendOptions& options,
                    std::ostream& out);

}  // namespace naoxcs::server
