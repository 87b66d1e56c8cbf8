#include "client/vision/calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "client/vision/red_grid_encoder.hpp"

namespace naoxcs::vision {

namespace {

constexpr int kHues = 180;
constexpr int kMinCandidates = 20;

int Wrap(int hue) {
  return ((hue % kHues) + kHues) % kHues;
}

bool InBand(int hue, int lo, int hi) {
  return lo <= hi ? (hue >= lo && hue <= hi) : (hue >= lo || hue <= hi);
}

int Percentile(std::vector<int>& values, double p) {
  const auto k = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

void CalibrationOptions::Validate() const {
  std::ostringstream errors;
  if (candidate_saturation_min < 1 || candidate_saturation_min > 255) {
    errors << " candidate_saturation_min=" << candidate_saturation_min << " (must be in 1..255);";
  }
  if (candidate_value_min < 0 || candidate_value_min > 255) {
    errors << " candidate_value_min=" << candidate_value_min << " (must be in 0..255);";
  }
  if (!(peak_fraction > 0.0 && peak_fraction <= 1.0)) {
    errors << " peak_fraction=" << peak_fraction << " (must be in (0, 1]);";
  }
  if (hue_margin < 0 || hue_margin > 30) {
    errors << " hue_margin=" << hue_margin << " (must be in 0..30);";
  }
  if (!(floor_percentile >= 0.0 && floor_percentile < 1.0)) {
    errors << " floor_percentile=" << floor_percentile << " (must be in [0, 1));";
  }
  if (!(floor_scale > 0.0 && floor_scale <= 1.0)) {
    errors << " floor_scale=" << floor_scale << " (must be in (0, 1]);";
  }
  const std::string text = errors.str();
  if (!text.empty()) {
    throw std::invalid_argument("invalid CalibrationOptions:" + text.substr(0, text.size() - 1));
  }
}

CalibrationResult Calibrate(const cv::Mat& bgr, const cv::Rect& target, const GridConfig& base,
                            const CalibrationOptions& options) {
  options.Validate();
  base.Validate();
  if (bgr.type() != CV_8UC3 || bgr.empty()) {
    throw std::invalid_argument("calibration needs a CV_8UC3 (BGR) image");
  }
  if (target.width < 3 || target.height < 3 ||
      (target & cv::Rect(0, 0, bgr.cols, bgr.rows)) != target) {
    std::ostringstream what;
    what << "calibration rectangle " << target.x << "," << target.y << "," << target.width << ","
         << target.height << " must be at least 3x3 and inside the " << bgr.cols << "x" << bgr.rows
         << " image";
    throw std::invalid_argument(what.str());
  }
  cv::Mat hsv;
  cv::cvtColor(bgr(target), hsv, cv::COLOR_BGR2HSV);
  std::array<int, kHues> histogram{};
  int candidates = 0;
  for (int y = 0; y < hsv.rows; ++y) {
    for (int x = 0; x < hsv.cols; ++x) {
      const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
      if (p[1] < options.candidate_saturation_min || p[2] < options.candidate_value_min) continue;
      ++histogram[p[0] % kHues];
      ++candidates;
    }
  }
  if (candidates < kMinCandidates) {
    throw std::invalid_argument("the calibration rectangle holds " + std::to_string(candidates) +
                                " saturated pixels, fewer than " + std::to_string(kMinCandidates) +
                                ": draw it on the coloured target");
  }
  // Smooth over 3 bins (cyclically) so one noisy bin neither makes the peak nor stops the growth.
  std::array<double, kHues> smooth{};
  for (int h = 0; h < kHues; ++h) {
    smooth[static_cast<std::size_t>(h)] =
        (histogram[static_cast<std::size_t>(Wrap(h - 1))] + histogram[static_cast<std::size_t>(h)] +
         histogram[static_cast<std::size_t>(Wrap(h + 1))]) /
        3.0;
  }
  const int peak =
      static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  const double floor = options.peak_fraction * smooth[static_cast<std::size_t>(peak)];
  int lo = peak;
  int hi = peak;
  while (hi - lo < kHues - 1 && smooth[static_cast<std::size_t>(Wrap(lo - 1))] >= floor) --lo;
  while (hi - lo < kHues - 1 && smooth[static_cast<std::size_t>(Wrap(hi + 1))] >= floor) ++hi;
  lo -= options.hue_margin;
  hi += options.hue_margin;
  const bool everything = hi - lo >= kHues - 1;

  CalibrationResult result;
  result.peak_hue = peak;
  result.candidate_pixels = candidates;
  result.config = base;
  RedThresholds& red = result.config.red;
  red.hue_min = everything ? 0 : Wrap(lo);
  red.hue_max = everything ? kHues - 1 : Wrap(hi);
  std::vector<int> saturations;
  std::vector<int> values;
  for (int y = 0; y < hsv.rows; ++y) {
    for (int x = 0; x < hsv.cols; ++x) {
      const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
      if (p[1] < options.candidate_saturation_min || p[2] < options.candidate_value_min) continue;
      if (!InBand(p[0], red.hue_min, red.hue_max)) continue;
      saturations.push_back(p[1]);
      values.push_back(p[2]);
    }
  }
  const auto scaled = [&](std::vector<int>& v, int lowest) {
    const double at = Percentile(v, options.floor_percentile) * options.floor_scale;
    return std::clamp(static_cast<int>(std::lround(at)), lowest, 255);
  };
  red.saturation_min = scaled(saturations, options.candidate_saturation_min);
  red.value_min = scaled(values, options.candidate_value_min);
  result.config.Validate();

  const cv::Mat mask = RedGridEncoder(result.config).Mask(bgr);
  const int inside = cv::countNonZero(mask(target));
  const int all = cv::countNonZero(mask);
  const double outside_area = static_cast<double>(bgr.total()) - target.area();
  result.target_fraction = static_cast<double>(inside) / target.area();
  result.outside_fraction = outside_area > 0 ? (all - inside) / outside_area : 0.0;
  return result;
}

}  // namespace naoxcs::vision
