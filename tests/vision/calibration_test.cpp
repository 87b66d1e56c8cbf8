#include "client/vision/calibration.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "client/vision/red_grid_encoder.hpp"

namespace naoxcs::vision {
namespace {

const char* kApple = "/usr/share/doc/opencv-doc/examples/data/apple.jpg";
const char* kSmarties = "/usr/share/doc/opencv-doc/examples/data/smarties.png";

cv::Mat Photo(const char* path) {
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (!image.empty()) cv::resize(image, image, {320, 240}, 0, 0, cv::INTER_AREA);
  return image;
}

#define NAOXCS_NEED_PHOTO(image, path)                                                       \
  if ((image).empty()) {                                                                     \
    GTEST_SKIP() << "*** MISSING " << (path) << ": install opencv-doc (scripts/lib.sh) ***"; \
  }

// The apple is orange-red (hue 10-14): the default band misses it; calibrated on its middle, the
// band sits around its hue without touching 0, and the apple fills the rectangle.
TEST(CalibrationTest, ApplePhotoGivesABandAboveZero) {
  const cv::Mat apple = Photo(kApple);
  NAOXCS_NEED_PHOTO(apple, kApple);
  EXPECT_EQ(RedGridEncoder().Encode(apple).ToString(), "000000000");
  const CalibrationResult result = Calibrate(apple, {110, 80, 100, 80});
  EXPECT_FALSE(result.config.red.Wraps());
  EXPECT_GE(result.peak_hue, 9);
  EXPECT_LE(result.peak_hue, 14);
  EXPECT_LE(result.config.red.hue_min, result.peak_hue);
  EXPECT_GE(result.config.red.hue_max, result.peak_hue);
  EXPECT_GT(result.target_fraction, 0.9);
  // The rest of the base config is kept.
  EXPECT_EQ(result.config.min_pixels_per_cell, GridConfig{}.min_pixels_per_cell);
}

// A red sweet is hue 0 and 173-179: the calibrated band wraps through 0, and the rest of the
// photograph (white paper, blue/green/brown sweets, orange sweets) is mostly left out.
TEST(CalibrationTest, RedSweetGivesABandThroughZero) {
  const cv::Mat sweets = Photo(kSmarties);
  NAOXCS_NEED_PHOTO(sweets, kSmarties);
  const CalibrationResult result = Calibrate(sweets, {10, 140, 30, 25});
  EXPECT_TRUE(result.config.red.Wraps());
  EXPECT_GT(result.target_fraction, 0.7);
  EXPECT_LT(result.outside_fraction, 0.1);
}

TEST(CalibrationTest, RefusesBadRectangles) {
  const cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  EXPECT_THROW(Calibrate(grey, {300, 200, 40, 40}), std::invalid_argument);  // outside
  EXPECT_THROW(Calibrate(grey, {10, 10, 2, 20}), std::invalid_argument);     // too narrow
  try {
    Calibrate(grey, {10, 10, 50, 50});  // grey: nothing to read a colour from
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("saturated pixels"), std::string::npos) << e.what();
  }
  CalibrationOptions bad;
  bad.peak_fraction = 0.0;
  bad.hue_margin = -1;
  try {
    Calibrate(grey, {10, 10, 50, 50}, {}, bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("peak_fraction=0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hue_margin=-1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace naoxcs::vision
