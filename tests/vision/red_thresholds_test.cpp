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
  t.hue_max = 200;
  t.saturation_min = 0;
  t.value_min = -1;
  t.hue_min = -1;
  try {
    t.Validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("hue_max=200"), std::string::npos) << what;
    EXPECT_NE(what.find("hue_min=-1"), std::string::npos) << what;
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

// A band wholly above hue 0 (an orange-red target) and one wholly below 180 (a crimson one):
// neither touches the other end of the range.
TEST(RedThresholdsTest, BandsAtEitherEndOfTheHueRange) {
  RedThresholds apple;
  apple.hue_min = 8;
  apple.hue_max = 15;
  EXPECT_FALSE(apple.Wraps());
  EXPECT_TRUE(apple.Matches(30, 90, 220));   // hue ~ 11
  EXPECT_FALSE(apple.Matches(30, 30, 200));  // hue 0: below the band
  EXPECT_FALSE(apple.Matches(50, 20, 200));  // hue ~175
  EXPECT_FALSE(apple.Matches(0, 200, 255));  // hue ~24, yellow-orange
  RedThresholds crimson;
  crimson.hue_min = 170;
  crimson.hue_max = 179;
  EXPECT_FALSE(crimson.Wraps());
  EXPECT_TRUE(crimson.Matches(60, 20, 200));   // hue ~173
  EXPECT_FALSE(crimson.Matches(20, 40, 200));  // hue ~3: on the other side of 0
  RedThresholds wrapped;                       // 175..3, across 0
  wrapped.hue_min = 175;
  wrapped.hue_max = 3;
  EXPECT_TRUE(wrapped.Wraps());
  EXPECT_TRUE(wrapped.Matches(30, 30, 200));
  EXPECT_TRUE(wrapped.Matches(40, 20, 200));
  EXPECT_FALSE(wrapped.Matches(80, 20, 200));  // hue ~167
}

// Matches() must agree with OpenCV's own 8-bit HSV conversion followed by inRange on the band
// (two inRange when it wraps), for bands at both ends of the hue range and one far from red, so
// every branch of the hue formula is exercised. OpenCV rounds through fixed-point tables, so a
// handful of pixels exactly on a boundary may differ.
TEST(RedThresholdsTest, AgreesWithOpenCvHsv) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  cv::Mat bgr(256, 256, CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      // Half of the pixels near red, where the default band's boundaries are.
      const int r = byte(rng);
      const bool near_red = (x + y) % 2 == 0;
      const int g = near_red ? byte(rng) * r / 510 : byte(rng);
      const int b = near_red ? byte(rng) * r / 510 : byte(rng);
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(
          static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(r));
    }
  }
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  const RedThresholds defaults;
  const RedThresholds orange_red{8, 15, 90, 40};
  const RedThresholds crimson{170, 179, 60, 30};
  const RedThresholds green{50, 70, 60, 30};
  for (const RedThresholds& t : {defaults, orange_red, crimson, green}) {
    cv::Mat in_band, high;
    cv::inRange(hsv, cv::Scalar(t.Wraps() ? 0 : t.hue_min, t.saturation_min, t.value_min),
                cv::Scalar(t.hue_max, 255, 255), in_band);
    if (t.Wraps()) {
      cv::inRange(hsv, cv::Scalar(t.hue_min, t.saturation_min, t.value_min),
                  cv::Scalar(179, 255, 255), high);
      in_band |= high;
    }
    int disagreements = 0;
    int matched = 0;
    for (int y = 0; y < bgr.rows; ++y) {
      for (int x = 0; x < bgr.cols; ++x) {
        const auto p = bgr.at<cv::Vec3b>(y, x);
        const bool ours = t.Matches(p[0], p[1], p[2]);
        matched += ours;
        disagreements += ours != (in_band.at<std::uint8_t>(y, x) != 0);
      }
    }
    const std::string band = std::to_string(t.hue_min) + ".." + std::to_string(t.hue_max);
    EXPECT_GT(matched, 500) << "band " << band << ": the sample should hold many matches";
    EXPECT_LE(disagreements, 65) << "band " << band << ": more than 0.1% disagree with OpenCV";
  }
}

}  // namespace
}  // namespace naoxcs::vision
