#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "client/vision/grid_config.hpp"

namespace naoxcs::vision {

/// The vision flags a naoxcs-client subcommand takes: a config file and per-field overrides.
///
/// `--vision-config FILE` loads a vision config file (grid_config_file.hpp); each of
/// `--hue-min`, `--hue-max`, `--saturation-min`, `--value-min`, `--min-pixels` and
/// `--open-radius`, `--region-purity` then overrides that one field. Without any of them the
/// GridConfig defaults hold.
struct VisionOptions {
  std::string config_file;
  std::optional<int> hue_min;
  std::optional<int> hue_max;
  std::optional<int> saturation_min;
  std::optional<int> value_min;
  std::optional<int> min_pixels;
  std::optional<int> open_radius;
  std::optional<double> region_purity;

  /// Adds the flags to `app`, writing into this object (which must outlive the parse).
  void AddTo(CLI::App& app);

  /// The config the flags describe, validated; throws std::invalid_argument (naming every bad
  /// field) or std::runtime_error (file not readable).
  GridConfig Resolve() const;

  /// The flags as given, for handing to a child process ("--vision-config", FILE, "--hue-min",
  /// "170", ...); empty when none was given.
  std::vector<std::string> Arguments() const;
};

}  // namespace naoxcs::vision
