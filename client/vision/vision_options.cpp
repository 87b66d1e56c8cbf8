#include "client/vision/vision_options.hpp"

#include <sstream>

#include "client/vision/grid_config_file.hpp"

namespace naoxcs::vision {

void VisionOptions::AddTo(CLI::App& app) {
  app.add_option("--vision-config", config_file,
                 "vision config file (JSON, see docs/vision.md), e.g. from `calibrate`")
      ->check(CLI::ExistingFile);
  app.add_option("--hue-min", hue_min, "first hue of the red band (OpenCV 0..179)")
      ->check(CLI::Range(0, 179));
  app.add_option("--hue-max", hue_max, "last hue of the red band; < --hue-min wraps through 0")
      ->check(CLI::Range(0, 179));
  app.add_option("--saturation-min", saturation_min, "saturation floor of a red pixel (1..255)")
      ->check(CLI::Range(1, 255));
  app.add_option("--value-min", value_min, "value (brightness) floor of a red pixel (0..255)")
      ->check(CLI::Range(0, 255));
  app.add_option("--min-pixels", min_pixels,
                 "the threshold M: red pixels a cell needs (at 320x240; scaled with size)")
      ->check(CLI::Range(0, 8533));
  app.add_option("--open-radius", open_radius,
                 "clean the red mask with an opening of this radius (px at 320x240; 0: off)")
      ->check(CLI::Range(0, GridConfig::kMaxOpenRadius));
  app.add_option("--region-purity", region_purity,
                 "a red region counts only when this fraction of it is red (0..1; 0: off)")
      ->check(CLI::Range(0.0, 1.0));
}

GridConfig VisionOptions::Resolve() const {
  GridConfig config = config_file.empty() ? GridConfig{} : LoadGridConfig(config_file);
  if (hue_min) config.red.hue_min = *hue_min;
  if (hue_max) config.red.hue_max = *hue_max;
  if (saturation_min) config.red.saturation_min = *saturation_min;
  if (value_min) config.red.value_min = *value_min;
  if (min_pixels) config.min_pixels_per_cell = *min_pixels;
  if (open_radius) config.open_radius_px = *open_radius;
  if (region_purity) config.min_region_purity = *region_purity;
  config.Validate();
  return config;
}

std::vector<std::string> VisionOptions::Arguments() const {
  std::vector<std::string> args;
  if (!config_file.empty()) args.insert(args.end(), {"--vision-config", config_file});
  const auto add = [&args](const char* flag, const auto& value) {
    if (!value) return;
    std::ostringstream text;
    text.precision(17);
    text << *value;
    args.insert(args.end(), {flag, text.str()});
  };
  add("--hue-min", hue_min);
  add("--hue-max", hue_max);
  add("--saturation-min", saturation_min);
  add("--value-min", value_min);
  add("--min-pixels", min_pixels);
  add("--open-radius", open_radius);
  add("--region-purity", region_purity);
  return args;
}

}  // namespace naoxcs::vision
