#include "client/commands/calibrate_command.hpp"

#include <cstdio>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/vision/calibration.hpp"
#include "client/vision/grid_config_file.hpp"
#include "client/vision/red_grid_encoder.hpp"
#include "client/vision/vision_options.hpp"
#include "common/cli_checks.hpp"

namespace naoxcs::client {
namespace {

struct CalibrateOptions {
  std::string image;
  std::vector<int> rect;
  std::string out;
  vision::VisionOptions vision;
};

int RunCalibrate(const CalibrateOptions& options, CommandContext& context) {
  const cv::Mat bgr = cv::imread(options.image, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error("cannot read image " + options.image);
  const cv::Rect target(options.rect[0], options.rect[1], options.rect[2], options.rect[3]);
  const vision::CalibrationResult result = vision::Calibrate(bgr, target, options.vision.Resolve());
  const vision::RedGridEncoder encoder(result.config);
  const vision::GridObservation bits = encoder.Encode(bgr);
  if (!options.out.empty()) vision::SaveGridConfig(options.out, result.config);
  if (context.common.json) {
    nlohmann::json figures{{"config", vision::GridConfigToJson(result.config)},
                           {"peak_hue", result.peak_hue},
                           {"candidate_pixels", result.candidate_pixels},
                           {"target_fraction", result.target_fraction},
                           {"outside_fraction", result.outside_fraction},
                           {"bits", bits.ToString()},
                           {"red_pixels", bits.red_pixels}};
    if (!options.out.empty()) figures["written"] = options.out;
    cli::PrintJson(figures);
    return 0;
  }
  const vision::RedThresholds& red = result.config.red;
  std::printf("hue %d..%d%s (peak %d), saturation >= %d, value >= %d\n", red.hue_min, red.hue_max,
              red.Wraps() ? " (wraps through 0)" : "", result.peak_hue, red.saturation_min,
              red.value_min);
  std::printf("red: %.1f%% of the rectangle, %.1f%% of the rest of the image\n",
              100.0 * result.target_fraction, 100.0 * result.outside_fraction);
  std::printf("bits of this image: %s (M = %d)\n", bits.ToString().c_str(), bits.min_pixels);
  if (!options.out.empty()) std::printf("wrote %s\n", options.out.c_str());
  return 0;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* calibrate = app.add_subcommand(
      "calibrate", "derive the red thresholds from an image and a rectangle on the target");
  calibrate->add_option("--image", options->image, "the camera image (e.g. from observe)")
      ->required()
      ->check(cli::RegularFile());
  calibrate->add_option("--rect", options->rect, "the target's rectangle in pixels: x,y,w,h")
      ->required()
      ->delimiter(',')
      ->expected(4);
  calibrate->add_option("--out", options->out, "write the vision config here (JSON)")
      ->check(cli::NonEmpty());
  options->vision.AddTo(*calibrate);
  calibrate->callback([options, &context] {
    context.run = [options, &context] { return RunCalibrate(*options, context); };
  });
}

}  // namespace naoxcs::client
