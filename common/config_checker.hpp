#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace naoxcs {

/// Collects every bad field of a config struct, each with its name, value and allowed range, so a
/// `Validate()` reports them all at once instead of the first:
///
///     ConfigChecker check;
///     check.Range("gamma", gamma, 0, 1);
///     check.AtLeast("frame_rate_hz", frame_rate_hz, 0, /*open=*/true);
///     check.ThrowIfAny("invalid camera options");
class ConfigChecker {
 public:
  /// `value` must be finite and in [low, high] (or (low, high] when `low_open`).
  void Range(std::string_view name, double value, double low, double high, bool low_open = false);
  /// `value` must be finite and >= low (or > low when `low_open`).
  void AtLeast(std::string_view name, double value, double low, bool low_open = false);
  /// `value` must be finite.
  void Finite(std::string_view name, double value);
  /// Records `problem` (e.g. "N = 0 must be >= 1") unless `ok`.
  void Require(bool ok, std::string problem);

  const std::vector<std::string>& problems() const { return problems_; }

  /// Throws std::invalid_argument "<what>: <problem>; <problem>..." if any field was bad.
  void ThrowIfAny(std::string_view what) const;

  /// `value` as the messages print it: enough digits to read it back exactly.
  static std::string Format(double value);

 private:
  std::vector<std::string> problems_;
};

}  // namespace naoxcs
