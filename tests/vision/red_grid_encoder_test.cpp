#include "client/vision/red_grid_encoder.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace naoxcs::vision {
namespace {

const cv::Scalar kRed(30, 30, 200);
const cv::Scalar kGrey(120, 125, 128);

cv::Mat Blank(int w = 320, int h = 240) {
  return cv::Mat(h, w, CV_8UC3, kGrey);
}

msg::CameraFrame ToFrame(const cv::Mat& bgr, msg::PixelEncoding encoding, int padding = 0) {
  msg::CameraFrame frame;
  frame.width = static_cast<std::uint32_t>(bgr.cols);
  frame.height = static_cast<std::uint32_t>(bgr.rows);
  frame.encoding = encoding;
  frame.step_bytes = frame.width * 3 + static_cast<std::uint32_t>(padding);
  frame.pixels.assign(static_cast<std::size_t>(frame.step_bytes) * frame.height, 0xAB);
  cv::Mat converted;
  if (encoding == msg::PixelEncoding::kRgb8) {
    cv::cvtColor(bgr, converted, cv::COLOR_BGR2RGB);
  } else {
    converted = bgr;
  }
  for (int y = 0; y < bgr.rows; ++y) {
    std::memcpy(frame.pixels.data() + static_cast<std::size_t>(y) * frame.step_bytes,
                converted.ptr(y), frame.width * 3);
  }
  return frame;
}

// The paper's Fig. 2(d): part of the target seen in the top-left of the view.
TEST(RedGridEncoderTest, PapersFigure2dIsTopLeftOnly) {
  cv::Mat image = Blank();
  cv::circle(image, {30, 25}, 40, kRed, cv::FILLED);
  EXPECT_EQ(RedGridEncoder().Encode(image).ToString(), "100000000");
}

// The paper's Fig. 2(c): the target across the corner where cells 1, 2, 4 and 5 meet: the goal.
TEST(RedGridEncoderTest, PapersFigure2cIsTheGoal) {
  cv::Mat image = Blank();
  cv::circle(image, {100, 72}, 35, kRed, cv::FILLED);
  const auto o = RedGridEncoder().Encode(image);
  EXPECT_EQ(o.ToString(), "110110000");
  EXPECT_TRUE(IsGoal(o));
  EXPECT_EQ(Reward(o), 1000.0);
}

TEST(RedGridEncoderTest, BitNeedsMoreThanMPixels) {
  GridConfig config;
  config.min_pixels_per_cell = 40;
  const RedGridEncoder encoder(config);
  cv::Mat image = Blank();
  // Exactly M red pixels in the bottom-right cell: not enough ("more than M").
  image(cv::Rect(250, 200, 8, 5)).setTo(kRed);
  auto o = encoder.Encode(image);
  EXPECT_EQ(o.red_pixels[8], 40);
  EXPECT_FALSE(o.bits[8]);
  image.at<cv::Vec3b>(210, 250) = cv::Vec3b(30, 30, 200);
  o = encoder.Encode(image);
  EXPECT_EQ(o.red_pixels[8], 41);
  EXPECT_TRUE(o.bits[8]);
  EXPECT_EQ(o.ToString(), "000000001");
}

TEST(RedGridEncoderTest, CellBoundariesAreAtThirdsRoundedUp) {
  GridConfig config;
  config.min_pixels_per_cell = 0;
  const RedGridEncoder encoder(config);
  cv::Mat image = Blank();
  // 320 / 3: columns 0..106 are the left cell, 107..213 the centre, 214..319 the right.
  image.at<cv::Vec3b>(0, 106) = cv::Vec3b(30, 30, 200);
  image.at<cv::Vec3b>(79, 107) = cv::Vec3b(30, 30, 200);
  image.at<cv::Vec3b>(80, 213) = cv::Vec3b(30, 30, 200);
  image.at<cv::Vec3b>(160, 214) = cv::Vec3b(30, 30, 200);
  const auto o = encoder.Encode(image);
  EXPECT_EQ(o.red_pixels, (std::array<int, 9>{1, 1, 0, 0, 1, 0, 0, 0, 1}));
}

TEST(RedGridEncoderTest, CountsEveryRedPixelOnce) {
  cv::Mat image = Blank();
  image(cv::Rect(0, 0, 320, 240)).setTo(kRed);
  const auto o = RedGridEncoder().Encode(image);
  int total = 0;
  for (int c : o.red_pixels) total += c;
  EXPECT_EQ(total, 320 * 240);
  EXPECT_EQ(o.ToString(), "111111111");
}

TEST(RedGridEncoderTest, Rgb8AndBgr8AndPaddedRowsGiveTheSameBits) {
  cv::Mat image = Blank();
  cv::circle(image, {270, 200}, 30, kRed, cv::FILLED);
  cv::circle(image, {160, 120}, 20, cv::Scalar(0, 128, 255), cv::FILLED);  // orange: not red
  const RedGridEncoder encoder;
  const auto bgr = encoder.Encode(ToFrame(image, msg::PixelEncoding::kBgr8));
  const auto rgb = encoder.Encode(ToFrame(image, msg::PixelEncoding::kRgb8));
  const auto padded = encoder.Encode(ToFrame(image, msg::PixelEncoding::kBgr8, 8));
  EXPECT_EQ(bgr.ToString(), "000000001");
  EXPECT_EQ(rgb, bgr);
  EXPECT_EQ(padded, bgr);
}

TEST(RedGridEncoderTest, RefusesMalformedFrames) {
  const RedGridEncoder encoder;
  const msg::CameraFrame good = ToFrame(Blank(), msg::PixelEncoding::kBgr8);
  EXPECT_NO_THROW(encoder.Encode(good));
  auto short_buffer = good;
  short_buffer.pixels.pop_back();
  EXPECT_THROW(encoder.Encode(short_buffer), std::invalid_argument);
  auto long_buffer = good;
  long_buffer.pixels.push_back(0);
  EXPECT_THROW(encoder.Encode(long_buffer), std::invalid_argument);
  auto small_step = good;
  small_step.step_bytes = good.width * 3 - 1;
  small_step.pixels.resize(static_cast<std::size_t>(small_step.step_bytes) * good.height);
  EXPECT_THROW(encoder.Encode(small_step), std::invalid_argument);
  auto empty = good;
  empty.width = 0;
  EXPECT_THROW(encoder.Encode(empty), std::invalid_argument);
  auto bad_encoding = good;
  bad_encoding.encoding = static_cast<msg::PixelEncoding>(7);
  EXPECT_THROW(encoder.Encode(bad_encoding), std::invalid_argument);
  try {
    encoder.Encode(short_buffer);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("step * height"), std::string::npos) << e.what();
  }
}

TEST(RedGridEncoderTest, ThresholdScalesWithResolution) {
  GridConfig config;
  EXPECT_EQ(config.MinPixelsFor(320, 240), 40);
  EXPECT_EQ(config.MinPixelsFor(640, 480), 160);
  EXPECT_EQ(config.MinPixelsFor(160, 120), 10);
  config.scale_with_resolution = false;
  EXPECT_EQ(config.MinPixelsFor(640, 480), 40);
  // The same scene at twice the resolution gives the same bits.
  cv::Mat small = Blank();
  cv::circle(small, {30, 25}, 40, kRed, cv::FILLED);
  cv::Mat large;
  cv::resize(small, large, {640, 480}, 0, 0, cv::INTER_NEAREST);
  EXPECT_EQ(RedGridEncoder().Encode(large).ToString(), RedGridEncoder().Encode(small).ToString());
}

TEST(RedGridEncoderTest, RefusesInvalidConfig) {
  GridConfig config;
  config.min_pixels_per_cell = -1;
  config.red.value_min = 300;
  try {
    RedGridEncoder encoder(config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_pixels_per_cell=-1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("value_min=300"), std::string::npos);
  }
}

TEST(RedGridEncoderTest, DebugImageShowsMaskAndGrid) {
  cv::Mat image = Blank();
  cv::circle(image, {100, 72}, 35, kRed, cv::FILLED);
  const RedGridEncoder encoder;
  const auto o = encoder.Encode(image);
  const cv::Mat debug = encoder.DebugImage(ToFrame(image, msg::PixelEncoding::kRgb8), o);
  ASSERT_EQ(debug.type(), CV_8UC3);
  ASSERT_EQ(debug.size(), image.size());
  EXPECT_EQ(debug.at<cv::Vec3b>(72, 90), cv::Vec3b(0, 0, 255));  // red pixel in the mask
  const auto grey = debug.at<cv::Vec3b>(200, 300);               // background, dimmed grey
  EXPECT_EQ(grey[0], grey[1]);
  EXPECT_LT(grey[0], 64);
  EXPECT_EQ(debug.at<cv::Vec3b>(160, 50), cv::Vec3b(200, 200, 200));  // a grid line
  EXPECT_EQ(debug.at<cv::Vec3b>(82, 200), cv::Vec3b(0, 255, 255));    // goal cell outline
}

// The opening removes a red line 2 px wide (a rim along an edge) and keeps a filled disc.
TEST(RedGridEncoderTest, OpeningRemovesThinLinesAndKeepsBlobs) {
  cv::Mat image = Blank();
  image(cv::Rect(0, 20, 106, 2)).setTo(kRed);  // top-left cell: 212 red pixels, a thin line
  cv::circle(image, {270, 200}, 15, kRed, cv::FILLED);
  EXPECT_EQ(RedGridEncoder().Encode(image).ToString(), "100000001");
  GridConfig config;
  config.open_radius_px = 2;
  const RedGridEncoder opened(config);
  const auto o = opened.Encode(image);
  EXPECT_EQ(o.ToString(), "000000001");
  EXPECT_EQ(o.red_pixels[0], 0);
  EXPECT_GT(o.red_pixels[8], 600);  // the disc keeps (nearly) its area of ~700
  EXPECT_EQ(cv::countNonZero(opened.Mask(image)), o.red_pixels[8]);
}

// With the region test, red pixels that belong to a mostly orange region no longer count; a red
// region next to nothing orange is unaffected.
TEST(RedGridEncoderTest, RegionPurityDropsRedEdgesOfOrangeObjects) {
  cv::Mat image = Blank();
  cv::circle(image, {50, 40}, 30, cv::Scalar(0, 110, 250), cv::FILLED);  // orange, hue ~13
  image(cv::Rect(20, 60, 60, 8)).setTo(cv::Scalar(0, 0, 240));           // its clipped red side
  cv::circle(image, {270, 200}, 20, kRed, cv::FILLED);
  EXPECT_EQ(RedGridEncoder().Encode(image).ToString(), "100000001");
  GridConfig config;
  config.min_region_purity = 0.5;
  const auto o = RedGridEncoder(config).Encode(image);
  EXPECT_EQ(o.ToString(), "000000001");
  EXPECT_EQ(o.red_pixels[0], 0);
  EXPECT_EQ(o.red_pixels[8], RedGridEncoder().Encode(image).red_pixels[8]);
}

// Golden bits of stored images: frames rendered by the simulator and real photographs (see
// tests/data/images/README.md for their sources). Each line: file width height bits.
TEST(RedGridEncoderTest, GoldenImages) {
  const std::string dir = std::string(NAOXCS_SOURCE_DIR) + "/tests/data/images/";
  std::ifstream manifest(dir + "golden.txt");
  ASSERT_TRUE(manifest) << "cannot open " << dir << "golden.txt";
  const RedGridEncoder encoder;
  std::string line;
  int checked = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string file, bits;
    int width = 0, height = 0;
    ASSERT_TRUE(in >> file >> width >> height >> bits) << "bad manifest line: " << line;
    cv::Mat image = cv::imread(dir + file, cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << "cannot read " << dir << file;
    if (image.cols != width || image.rows != height) {
      cv::resize(image, image, {width, height}, 0, 0, cv::INTER_AREA);
    }
    const auto o = encoder.Encode(image);
    std::ostringstream counts;
    for (int c : o.red_pixels) counts << c << ' ';
    EXPECT_EQ(o.ToString(), bits) << file << " at " << width << "x" << height
                                  << ", red pixels per cell: " << counts.str();
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace naoxcs::vision
