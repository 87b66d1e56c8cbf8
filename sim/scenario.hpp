#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/messages.hpp"

namespace naoxcs::sim {

/// A colour as blue, green, red bytes (OpenCV's order).
struct Bgr {
  std::uint8_t b = 0;
  std::uint8_t g = 0;
  std::uint8_t r = 0;
  friend bool operator==(const Bgr&, const Bgr&) = default;
};

enum class Shape : std::uint8_t { kSphere, kBox, kCard };

/// Whether the target shows at the start pose (0, 0). With kHidden no pixel of it is in view
/// there: the first moves are made on the all-zero state, before the target is seen. kUnknown:
/// no one has checked (a target moved by an environment change, which keeps neither claim).
enum class StartView : std::uint8_t { kVisible, kHidden, kUnknown };

/// One object in the world, placed by its direction and distance from the robot (the head's
/// rotation centre): yaw positive to the robot's left, pitch positive below the horizon, both in
/// the world frame (the robot's initial orientation). A box and a card face the robot; a card is
/// a thin box. An object `on_stand` stands on a thin pole on a round foot from the table top up
/// to its centre, and one that `casts_shadow` has a soft shadow on the table top straight below
/// it, both when the table is under it and the object above it.
struct SceneObject {
  Shape shape = Shape::kSphere;
  Bgr colour{30, 30, 200};
  double radius_m = 0.05;  ///< sphere
  double width_m = 0.1;    ///< box and card: across the line of sight
  double height_m = 0.1;   ///< box and card
  double depth_m = 0.1;    ///< box: along the line of sight (a card is 2 mm thick)
  double distance_m = 0.6;
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  bool on_stand = true;
  bool casts_shadow = true;
  friend bool operator==(const SceneObject&, const SceneObject&) = default;
};

/// The room around the table, drawn procedurally from `seed` (the texture is part of the
/// scenario, the run seed does not change it).
struct Room {
  /// Where the table top ends behind the robot (x, metres).
  static constexpr double kTableBackM = -0.25;
  std::uint64_t seed = 1;
  Bgr table_colour{80, 110, 140};  ///< wood, hue ~15 (OpenCV units): not red
  Bgr wall_colour{170, 178, 184};
  Bgr floor_colour{70, 72, 76};
  double camera_height_m = 0.45;  ///< camera above the table top
  double table_front_m = 1.9;     ///< how far the table extends in front of the robot
  double table_half_width_m = 0.8;
  double wall_distance_m = 2.5;  ///< the front wall ahead; the side and back walls scale with it
  friend bool operator==(const Room&, const Room&) = default;
};

/// Scene brightness over time: gain * (1 + drift_amplitude * sin(2 pi t / drift_period_s)),
/// times (1 + flicker * N(0, 1)) drawn per frame.
struct Lighting {
  double gain = 1.0;
  double drift_amplitude = 0.0;
  double drift_period_s = 60.0;
  double flicker = 0.0;
  friend bool operator==(const Lighting&, const Lighting&) = default;
};

/// Everything that defines a simulated world; see docs/scenarios.md for the file format.
struct Scenario {
  std::string name = "default";
  std::string description;
  /// The shortest head-move sequence from (0, 0) that puts the target in the centre cell; the
  /// tests check that no shorter one exists.
  std::vector<msg::Direction> solution;
  /// Whether the target is in view at (0, 0); like `solution`, a claim about the file's target
  /// position that the tests check (tests/sim/scenarios_test.cpp).
  StartView start = StartView::kVisible;
  SceneObject target;
  std::vector<SceneObject> distractors;
  Room room;
  Lighting lighting;
  double noise_sigma = 2.0;  ///< sensor noise, standard deviation in grey levels per channel

  /// Throws std::invalid_argument naming every bad field.
  void Validate() const;
  friend bool operator==(const Scenario&, const Scenario&) = default;
};

std::string_view ToString(Shape shape);
/// "visible", "hidden" or "unknown", the words of the scenario file's `start` key.
std::string_view ToString(StartView start);

}  // namespace naoxcs::sim
