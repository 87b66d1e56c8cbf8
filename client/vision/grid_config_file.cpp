#include "client/vision/grid_config_file.hpp"

#include "common/atomic_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace naoxcs::vision {

namespace {

constexpr const char* kFormat = "naoxcs-vision";
constexpr int kVersion = 1;

void ReadInt(const nlohmann::json& object, const char* key, int& field) {
  if (!object.contains(key)) return;
  const auto& value = object.at(key);
  if (!value.is_number_integer()) {
    throw std::invalid_argument(std::string("\"") + key + "\" must be an integer, got " +
                                value.dump());
  }
  field = value.get<int>();
}

void RefuseUnknownKeys(const nlohmann::json& object, std::initializer_list<const char*> known,
                       const std::string& where) {
  for (const auto& item : object.items()) {
    bool found = false;
    for (const char* k : known) found = found || item.key() == k;
    if (!found) throw std::invalid_argument("unknown field \"" + item.key() + "\" in " + where);
  }
}

}  // namespace

nlohmann::json GridConfigToJson(const GridConfig& config) {
  return {{"format", kFormat},
          {"version", kVersion},
          {"red",
           {{"hue_min", config.red.hue_min},
            {"hue_max", config.red.hue_max},
            {"saturation_min", config.red.saturation_min},
            {"value_min", config.red.value_min}}},
          {"min_pixels_per_cell", config.min_pixels_per_cell},
          {"scale_with_resolution", config.scale_with_resolution},
          {"open_radius_px", config.open_radius_px},
          {"min_region_purity", config.min_region_purity},
          {"region_hue_margin", config.region_hue_margin}};
}

GridConfig GridConfigFromJson(const nlohmann::json& json) {
  if (!json.is_object()) throw std::invalid_argument("a vision config is a JSON object");
  if (json.value("format", std::string()) != kFormat) {
    throw std::invalid_argument(std::string("not a vision config: \"format\" must be \"") +
                                kFormat + "\"");
  }
  if (!json.contains("version") || json.at("version") != kVersion) {
    throw std::invalid_argument("unsupported vision config version " +
                                (json.contains("version") ? json.at("version").dump() : "(none)") +
                                " (this build reads version " + std::to_string(kVersion) + ")");
  }
  RefuseUnknownKeys(json,
                    {"format", "version", "red", "min_pixels_per_cell", "scale_with_resolution",
                     "open_radius_px", "min_region_purity", "region_hue_margin"},
                    "the vision config");
  GridConfig config;
  if (json.contains("red")) {
    const auto& red = json.at("red");
    if (!red.is_object()) throw std::invalid_argument("\"red\" must be an object");
    RefuseUnknownKeys(red, {"hue_min", "hue_max", "saturation_min", "value_min"}, "\"red\"");
    ReadInt(red, "hue_min", config.red.hue_min);
    ReadInt(red, "hue_max", config.red.hue_max);
    ReadInt(red, "saturation_min", config.red.saturation_min);
    ReadInt(red, "value_min", config.red.value_min);
  }
  ReadInt(json, "min_pixels_per_cell", config.min_pixels_per_cell);
  ReadInt(json, "open_radius_px", config.open_radius_px);
  ReadInt(json, "region_hue_margin", config.region_hue_margin);
  if (json.contains("min_region_purity")) {
    if (!json.at("min_region_purity").is_number()) {
      throw std::invalid_argument("\"min_region_purity\" must be a number");
    }
    config.min_region_purity = json.at("min_region_purity").get<double>();
  }
  if (json.contains("scale_with_resolution")) {
    if (!json.at("scale_with_resolution").is_boolean()) {
      throw std::invalid_argument("\"scale_with_resolution\" must be true or false");
    }
    config.scale_with_resolution = json.at("scale_with_resolution").get<bool>();
  }
  config.Validate();
  return config;
}

GridConfig LoadGridConfig(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read vision config " + path.string());
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path.string() + ": not valid JSON: " + e.what());
  }
  try {
    return GridConfigFromJson(json);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path.string() + ": " + e.what());
  }
}

void SaveGridConfig(const std::filesystem::path& path, const GridConfig& config) {
  config.Validate();
  const std::string text = GridConfigToJson(config).dump(2) + "\n";
  WriteFileAtomically(path, text);
}

}  // namespace naoxcs::vision
