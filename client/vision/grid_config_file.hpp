#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "client/vision/grid_config.hpp"

namespace naoxcs::vision {

/// The vision config file (config/vision*.json), a JSON object:
///
///     {"format": "naoxcs-vision", "version": 1,
///      "red": {"hue_min": 165, "hue_max": 6, "saturation_min": 110, "value_min": 50},
///      "min_pixels_per_cell": 40, "scale_with_resolution": true, "open_radius_px": 0,
///      "min_region_purity": 0, "region_hue_margin": 15}
///
/// Every field but "format" and "version" may be left out and keeps its GridConfig default; an
/// unknown field, a wrong type, another format or version, or a value out of range is refused
/// with std::invalid_argument naming it (and the file).
nlohmann::json GridConfigToJson(const GridConfig& config);
GridConfig GridConfigFromJson(const nlohmann::json& json);

/// Reads and validates a vision config file; throws std::runtime_error when it cannot be read,
/// std::invalid_argument when it is not a valid config.
GridConfig LoadGridConfig(const std::filesystem::path& path);

/// Writes `config` (validated first) to `path` atomically: a temporary file next to it, flushed,
/// then renamed over it, so a reader sees the old file or the new one, never half of one.
void SaveGridConfig(const std::filesystem::path& path, const GridConfig& config);

}  // namespace naoxcs::vision
