#pragma once

namespace naoxcs::nao {

/// NAO's head joint range in radians (HeadYaw, HeadPitch), the one place these numbers live.
/// Positive yaw turns left, positive pitch tilts down (looking up is negative pitch).
inline constexpr double kHeadYawMinRad = -2.0857;
inline constexpr double kHeadYawMaxRad = 2.0857;
inline constexpr double kHeadPitchMinRad = -0.6720;
inline constexpr double kHeadPitchMaxRad = 0.5149;

}  // namespace naoxcs::nao
