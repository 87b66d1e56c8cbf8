#include "server/backends/naoqi_head_limits.hpp"

namespace naoxcs::server {

HeadLimits NaoHeadLimits(double max_speed_rad_per_s) {
  HeadLimits limits;
  limits.yaw_min_rad = -2.0857;
  limits.yaw_max_rad = 2.0857;
  limits.pitch_min_rad = -0.6720;
  limits.pitch_max_rad = 0.5149;
  limits.max_speed_rad_per_s = max_speed_rad_per_s;
  // HeadYaw, HeadPitch min, HeadPitch max in radians, as Aldebaran documents them.
  limits.pitch_range_by_yaw = {
      {-2.086017, -0.449073, 0.330041}, {-1.526988, -0.330041, 0.200015},
      {-1.089958, -0.430049, 0.300022}, {-0.903033, -0.479965, 0.330041},
      {-0.756077, -0.548033, 0.370010}, {-0.486074, -0.671951, 0.422021},
      {0.000000, -0.671951, 0.515047},  {0.486074, -0.671951, 0.422021},
      {0.756077, -0.548033, 0.370010},  {0.903033, -0.479965, 0.330041},
      {1.089958, -0.430049, 0.300022},  {1.526988, -0.330041, 0.200015},
      {2.086017, -0.449073, 0.330041},
  };
  return limits;
}

}  // namespace naoxcs::server
