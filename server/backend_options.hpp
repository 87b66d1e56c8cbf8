#pragma once

#include <cstdint>
#include <string>

namespace naoxcs::server {

/// Everything a backend may be configured with from naoxcs-server's command line. Each backend
/// reads the fields it understands and ignores the rest.
struct BackendOptions {
  std::uint64_t seed = 1;        ///< seeds every random choice of a simulated world
  std::string scenario;          ///< sim: scenario name or file (empty: the default scenario)
  std::string world_image;       ///< sim: a photograph wrapped around the robot
  double realtime_factor = 0.0;  ///< sim: 0 = as fast as the client asks; 1 = like the robot
  int width = 320;               ///< camera image size
  int height = 240;
  double frame_rate_hz = 10.0;  ///< camera rate of streaming backends (and the sim's frame period)
  std::uint32_t domain = 0;     ///< naoqi-ros2: the DDS domain of the robot (ROS_DOMAIN_ID)
  std::string ros_namespace;    ///< naoqi-ros2: namespace of naoqi_driver's topics ("" = none)
  bool require_driver = false;  ///< naoqi-ros2: Start() fails unless naoqi_driver is found
  bool best_effort_images = false;  ///< naoqi-ros2: subscribe to the camera best effort
};

}  // namespace naoxcs::server
