#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace naoxcs::xcs {

/// The one random generator an XCS instance owns.
///
/// It wraps std::mt19937_64 and derives every draw from raw 64-bit outputs with fixed formulas, so
/// the same seed gives the same sequence on every standard library (the std distributions are
/// implementation-defined and would not).
class Random {
 public:
  /// Creates a generator seeded with `seed`.
  explicit Random(std::uint64_t seed = 1) : engine_(seed) {}

  /// Returns a uniformly distributed double in [0, 1).
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// Returns a uniformly distributed integer in [0, n); `n` must be positive.
  std::uint64_t Below(std::uint64_t n);

  /// Returns true with probability `p`.
  bool Chance(double p) { return Uniform() < p; }

  /// Returns a raw 64-bit draw.
  std::uint64_t Next() { return engine_(); }

  /// Returns the full generator state as one line of text (for saving).
  std::string State() const;

  /// Restores a state produced by State(); throws std::invalid_argument if `state` is malformed.
  void SetState(const std::string& state);

 private:
  std::mt19937_64 engine_;
};

}  // namespace naoxcs::xcs
