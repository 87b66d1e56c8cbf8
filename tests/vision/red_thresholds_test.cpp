#include "client/vision/red_thresholds.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace naoxcs::vision {
namespace {

TEST(RedThresholdsTest, DefaultsAreValid) {
  EXPECT_NO_THROW(RedThresholds{}.Validate());
}

TEST(RedThresholdsTest, ValidateNamesEveryBadField) {
  RedThresholds t;
  t.hue_low_max = 200;
  t.saturation_min = 0;
  t.value_min = -1;
  t.hue_high_min = 0;
  try {
    t.Validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("hue_low_max=200"), std::string::npos) << what;
    EXPECT_NE(what.find("hue_high_min=0"), std::string::npos) << what;
    EXPECT_NE(what.find("saturation_min=0"), std::string::npos) << what;
    EXPECT_NE(what.find("value_min=-1"), std::string::npos) << what;
  }
}

TEST(RedThresholdsTest, AcceptsRedAtBothHueEnds) {
  const RedThresholds t;
  EXPECT_TRUE(t.Matches(30, 30, 200));  // hue 0
  EXPECT_TRUE(t.Matches(20, 35, 200));  // hue ~2.5, towards orange
  EXPECT_TRUE(t.Matches(50, 20, 200));  // hue ~175, towards magenta
  EXPECT_TRUE(t.Matches(14, 14, 90));   // dark, shaded red
}

TEST(RedThresholdsTest, RefusesTheHardCases) {
  const RedThresholds t;
  EXPECT_FALSE(t.Matches(0, 128, 255));    // orange, hue 15
  EXPECT_FALSE(t.Matches(19, 69, 139));    // saddle brown, hue 12.5
  EXPECT_FALSE(t.Matches(200, 40, 200));   // magenta, hue 150
  EXPECT_FALSE(t.Matches(180, 150, 255));  // pink: not saturated enough
  EXPECT_FALSE(t.Matches(128, 128, 128));  // grey
  EXPECT_FALSE(t.Matches(5, 5, 40));       // too dark to tell
  EXPECT_FALSE(t.Matches(0, 0, 0));
}

// Matches() must agree with OpenCV's own 8-bit HSV conversion followed by inRange on both hue
// bands; OpenCV rounds through fixed-point tables, so a handful of pixels exactly on a boundary
// may differ.
TEST(RedThresholdsTest, AgreesWithOpenCvHsv) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  cv::Mat bgr(256, 256, CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      // Half of the pixels near red, where the boundaries are.
      const int r = byte(rng);
      const bool near_red = (x + y) % 2 == 0;
      const int g = near_red ? byte(rng) * r / 510 : byte(rng);
      const int b = near_red ? byte(rng) * r / 510 : byte(rng);
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(
          static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(r));
    }
  }
  const RedThresholds t;
  cv::Mat hsv, low, high;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(0, t.saturation_min, t.value_min),
              cv::Scalar(t.hue_low_max, 255, 255), low);
  cv::inRange(hsv, cv::Scalar(t.hue_high_min, t.saturation_min, t.value_min),
              cv::Scalar(179, 255, 255), high);
  int disagreements = 0;
  int red = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const auto p = bgr.at<cv::Vec3b>(y, x);
      const bool ours = t.Matches(p[0], p[1], p[2]);
      const bool opencv = low.at<std::uint8_t>(y, x) != 0 || high.at<std::uint8_t>(y, x) != 0;
      red += ours;
      disagreements += ours != opencv;
    }
  }
  EXPECT_GT(red, 5000) << "the sample should hold many red pixels";
  EXPECT_LE(disagreements, 65) << "more than 0.1% of pixels disagree with OpenCV";
}

}  // namespace
}  // namespace naoxcs::vision
