#include "sim/background.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace naoxcs::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

Bgr Scale(const Bgr& c, double f) {
  auto ch = [f](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * f), 0l, 255l));
  };
  return {ch(c.b), ch(c.g), ch(c.r)};
}

double Smooth(double t) {
  return t * t * (3.0 - 2.0 * t);
}

// The table top's thickness: its front and side faces show below the top's edges.
constexpr double kTableThicknessM = 0.035;
// The robot's wooden table reaches this far out; a second table, pale grey laminate, is pushed
// against it and reaches on to table_front_m. Both tops are at the same height and have pale grey
// edge banding. The grey of the laminate and the banding has blue as its largest channel, and
// too little saturation for any sensor noise to make it red.
constexpr double kWoodFrontM = 1.0;
constexpr Bgr kLaminate{186, 184, 180};
constexpr Bgr kBanding{150, 148, 145};
// The room is a box around the robot: the front wall room.wall_distance_m ahead, the side walls as
// far to either side (the floor shows between them and the tables' sides), the back wall 0.6
// times that behind; the floor 0.75 m below the table top and the ceiling 1.9 m above the camera
// (3.1 m above the floor at the default height).
constexpr double kBackWallFraction = 0.6;
constexpr double kFloorBelowTableM = 0.75;
constexpr double kCeilingZM = 1.9;
// A ceiling light: a cool white with no channel far above the others.
constexpr Bgr kLightPanel{236, 238, 240};
// The whiteboard on the front wall, 1.8 m wide and 1 m high, its lower edge 0.85 m above the
// floor (at the default heights); as neutral as the light panels.
constexpr double kBoardHalfWidthM = 0.9;
constexpr double kBoardBottomZM = -0.35;
constexpr double kBoardTopZM = 0.65;
constexpr Bgr kWhiteboard{226, 228, 228};

enum class Wall : std::uint8_t { kFront, kLeft, kBack, kRight };

}  // namespace

RoomBackground::RoomBackground(const Room& room) : room_(room) {}

std::optional<Bgr> RoomBackground::TableEdge(const Eigen::Vector3d& d) const {
  // The front face (the plane x = table_front) and the side faces (|y| = table_half_width), as
  // far down as the tops are thick; lit from above, the front a little brighter than the sides.
  const double top = -room_.camera_height_m;
  const double bottom = top - kTableThicknessM;
  auto on_face = [&](double t, double along, double lo, double hi) {
    const double z = d.z() * t;
    return t > 0.0 && z <= top && z >= bottom && along > lo && along < hi;
  };
  if (d.x() > 1e-9) {
    const double t = room_.table_front_m / d.x();
    if (on_face(t, d.y() * t, -room_.table_half_width_m, room_.table_half_width_m)) {
      return Scale(kBanding, 0.9);
    }
  }
  if (std::abs(d.y()) > 1e-9) {
    const double t = room_.table_half_width_m / std::abs(d.y());
    if (on_face(t, d.x() * t, Room::kTableBackM, room_.table_front_m)) return Scale(kBanding, 0.8);
  }
  return std::nullopt;
}

double RoomBackground::Noise(double x, double y, std::uint64_t salt) const {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const std::uint64_t base = Mix(room_.seed ^ Mix(salt));
  auto lattice = [base](std::int64_t i, std::int64_t j) {
    const std::uint64_t h = Mix(base ^ Mix(static_cast<std::uint64_t>(i) * 0x632be59bd9b4e019ull ^
                                           static_cast<std::uint64_t>(j)));
    return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
  };
  const double tx = Smooth(x - fx);
  const double ty = Smooth(y - fy);
  const double a = lattice(ix, iy) + tx * (lattice(ix + 1, iy) - lattice(ix, iy));
  const double b = lattice(ix, iy + 1) + tx * (lattice(ix + 1, iy + 1) - lattice(ix, iy + 1));
  return a + ty * (b - a);
}

Bgr RoomBackground::Sample(const Eigen::Vector3d& d) const {
  const double floor_z = -(room_.camera_height_m + kFloorBelowTableM);
  if (d.z() < -1e-6) {
    // The table top is the plane z = -camera_height; beyond its edges the floor, 0.75 m lower.
    const double t = room_.camera_height_m / -d.z();
    const double x = d.x() * t;
    const double y = d.y() * t;
    if (x > Room::kTableBackM && x < room_.table_front_m &&
        std::abs(y) < room_.table_half_width_m) {
      if (x >= kWoodFrontM) {
        // The second table, pushed against the robot's: pale grey laminate with a faint mottle.
        const double f = 0.95 + 0.08 * (Noise(x * 6.0, y * 6.0, 8) - 0.5);
        return Scale(kLaminate, f);
      }
      const double grain = std::sin(2.0 * kPi * (y * 9.0 + 1.5 * Noise(x * 1.5, y * 4.0, 1)));
      const double f = 0.88 + 0.07 * grain + 0.10 * (Noise(x * 12.0, y * 3.0, 2) - 0.5);
      return Scale(room_.table_colour, f);
    }
    if (const auto edge = TableEdge(d)) return *edge;
  }
  // The room is a box: where the ray leaves its floor plan, a wall; below the floor line there it
  // met the floor first, above the ceiling line the ceiling.
  const double front = room_.wall_distance_m;
  const double side = front;
  const double back = kBackWallFraction * front;
  double t = std::numeric_limits<double>::infinity();
  Wall wall = Wall::kFront;
  if (d.x() > 1e-12) {
    t = front / d.x();
  } else if (d.x() < -1e-12) {
    t = back / -d.x();
    wall = Wall::kBack;
  }
  if (std::abs(d.y()) > 1e-12) {
    const double ts = side / std::abs(d.y());
    if (ts < t) {
      t = ts;
      wall = d.y() > 0.0 ? Wall::kLeft : Wall::kRight;
    }
  }
  const double z = std::isinf(t) ? std::copysign(t, d.z()) : d.z() * t;
  if (z <= floor_z) {
    const double tf = floor_z / d.z();
    const double f = 0.9 + 0.2 * (Noise(d.x() * tf * 4.0, d.y() * tf * 4.0, 3) - 0.5);
    return Scale(room_.floor_colour, f);
  }
  if (z >= kCeilingZM) {
    // Ceiling tiles, 0.6 m square, with a light panel in some of them.
    const double tc = kCeilingZM / d.z();
    const double x = d.x() * tc;
    const double y = d.y() * tc;
    const double ix = std::floor(x / 0.6);
    const double iy = std::floor(y / 0.6);
    if ((x / 0.6 - ix < 0.02) || (y / 0.6 - iy < 0.02)) return Scale(room_.wall_colour, 0.9);
    if (std::fmod(ix + 1000.0, 3.0) == 1.0 && std::fmod(iy + 1000.0, 4.0) == 1.0) {
      return kLightPanel;
    }
    const double f = 0.97 + 0.06 * (Noise(x * 2.0, y * 2.0, 4) - 0.5);
    return Scale(room_.wall_colour, f * 1.05);
  }
  // A wall: `along` runs from its right-hand corner (as seen facing it) over its `length`; `s`
  // runs round the room to the left, so the blotches go on round a corner.
  const double x = d.x() * t;
  const double y = d.y() * t;
  double along = 0.0;
  double length = 2.0 * side;
  double s = 0.0;
  double shade = 1.0;
  switch (wall) {
    case Wall::kFront:
      along = y + side;
      s = y;
      break;
    case Wall::kLeft:
      along = front - x;
      length = front + back;
      s = side + along;
      shade = 0.9;
      break;
    case Wall::kRight:
      along = x + back;
      length = front + back;
      s = -side - (front - x);
      shade = 0.96;
      break;
    case Wall::kBack:
      along = side - y;
      s = y > 0.0 ? side + front + back + along : -(side + front + back) - (2.0 * side - along);
      shade = 0.86;
      break;
  }
  double f = 0.92 + 0.16 * (Noise(s * 1.2, z * 1.2, 5) - 0.5) +
             0.05 * (Noise(s * 10.0, z * 10.0, 6) - 0.5);
  f *= shade;
  // Darker into the corners, where two walls meet.
  const double corner = std::min(along, length - along);
  if (corner < 0.3) f *= 0.84 + 0.16 * Smooth(corner / 0.3);
  // Panel joints every 0.6 m of wall from its corner.
  const double panel = along / 0.6 - std::floor(along / 0.6);
  if (panel < 0.015) f *= 0.8;
  // A skirting board near the floor line, a cornice under the ceiling.
  if (z < floor_z + 0.15) f *= 0.85;
  if (z > kCeilingZM - 0.06) f *= 1.04;
  // A whiteboard in an aluminium frame on the front wall; a few pale blue and green posters,
  // seeded, each whole on one wall, on the others.
  if (wall == Wall::kFront) {
    if (std::abs(y) < kBoardHalfWidthM && z > kBoardBottomZM && z < kBoardTopZM) {
      const double rim =
          std::min({kBoardHalfWidthM - std::abs(y), z - kBoardBottomZM, kBoardTopZM - z});
      if (rim < 0.03) return Scale(kBanding, 1.05);
      return Scale(kWhiteboard, 0.97 + 0.04 * (Noise(s * 3.0, z * 3.0, 9) - 0.5));
    }
    return Scale(room_.wall_colour, f);
  }
  const double cell = std::floor(along / 1.3);
  if ((cell + 1.0) * 1.3 <= length) {
    const std::uint64_t h =
        Mix(room_.seed ^
            Mix(static_cast<std::uint64_t>(cell + 1000.0 + 100.0 * static_cast<int>(wall))));
    const double local = along - cell * 1.3;
    if ((h & 3u) == 0 && local > 0.3 && local < 0.9 && z > 0.1 && z < 0.9) {
      const Bgr poster = (h & 4u) ? Bgr{160, 140, 100} : Bgr{110, 150, 110};
      return Scale(poster, shade * (0.9 + 0.2 * (Noise(s * 6.0, z * 6.0, 7) - 0.5)));
    }
  }
  return Scale(room_.wall_colour, f);
}

PanoramaBackground::PanoramaBackground(const cv::Mat& bgr, double horizontal_span_rad) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("a world image must be a non-empty 8-bit, 3-channel image");
  }
  if (!std::isfinite(horizontal_span_rad) || horizontal_span_rad <= 0.0 ||
      horizontal_span_rad > 2.0 * kPi) {
    throw std::invalid_argument("world image horizontal span must be in (0, 2 pi] rad");
  }
  image_ = bgr.clone();
  const double aspect = static_cast<double>(bgr.cols) / bgr.rows;
  full_ = std::abs(aspect - 2.0) < 0.1;
  span_h_ = full_ ? 2.0 * kPi : horizontal_span_rad;
  span_v_ = full_ ? kPi : span_h_ / aspect;
}

Bgr PanoramaBackground::Sample(const Eigen::Vector3d& d) const {
  const double azimuth = std::atan2(d.y(), d.x());
  const double elevation = std::asin(std::clamp(d.z(), -1.0, 1.0));
  const int w = image_.cols;
  const int h = image_.rows;
  // Azimuth grows to the left, so it runs against the image's x.
  double u = (0.5 - azimuth / span_h_) * w - 0.5;
  double v = (0.5 - elevation / span_v_) * h - 0.5;
  auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
  auto mirror = [](int i, int n) {
    const int period = 2 * n;
    i = ((i % period) + period) % period;
    return i < n ? i : period - 1 - i;
  };
  const int u0 = static_cast<int>(std::floor(u));
  const int v0 = static_cast<int>(std::floor(v));
  const double fu = u - u0;
  const double fv = v - v0;
  double acc[3] = {0, 0, 0};
  for (int dv = 0; dv < 2; ++dv) {
    const int row = mirror(v0 + dv, h);
    for (int du = 0; du < 2; ++du) {
      const int col = full_ ? wrap(u0 + du, w) : mirror(u0 + du, w);
      const double weight = (du ? fu : 1.0 - fu) * (dv ? fv : 1.0 - fv);
      const auto& p = image_.at<cv::Vec3b>(row, col);
      for (int c = 0; c < 3; ++c) acc[c] += weight * p[c];
    }
  }
  auto ch = [](double v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0l, 255l));
  };
  return {ch(acc[0]), ch(acc[1]), ch(acc[2])};
}

}  // namespace naoxcs::sim
