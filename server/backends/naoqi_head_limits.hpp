#pragma once

#include "server/robot_backend.hpp"

namespace naoxcs::server {

/// NAO's head: HeadYaw in [-2.0857, 2.0857] rad, HeadPitch in [-0.6720, 0.5149] rad, and the
/// pitch range narrowed with yaw so the head keeps clear of the shell (Aldebaran's "anti collision
/// limitation" table for the NAO head joints, 13 rows from yaw -2.086017 to 2.086017 rad; at
/// |yaw| = 2.086 pitch lies in [-0.449073, 0.330041]). `max_speed_rad_per_s` is HeadPitch's
/// maximum velocity, the slower head joint.
HeadLimits NaoHeadLimits(double max_speed_rad_per_s);

}  // namespace naoxcs::server
