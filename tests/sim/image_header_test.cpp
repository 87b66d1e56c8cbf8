// CheckImageHeader() reads sizes from PNG and JPEG headers and refuses incomplete files before any
// pixel is decoded; LoadWorldImage() puts it in front of the decoder.
#include "sim/image_header.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "sim/world_image.hpp"
#include "tests/sim/temp_directory.hpp"

namespace naoxcs::sim {
namespace {

std::string Encode(const cv::Mat& image, const char* extension) {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(extension, image, bytes));
  return {bytes.begin(), bytes.end()};
}

void PutBe32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    b[at + static_cast<std::size_t>(i)] = static_cast<char>(v >> (24 - 8 * i));
}

// A real PNG whose IHDR claims `width` x `height`, its CRC made right: what a crafted file that
// would decode to gigabytes looks like to the header check.
std::string PngClaiming(std::uint32_t width, std::uint32_t height) {
  std::string png = Encode(cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 0, 255)), ".png");
  PutBe32(png, 16, width);
  PutBe32(png, 20, height);
  PutBe32(png, 29, PngCrc32(std::string_view(png).substr(12, 17)));
  return png;
}

std::string ErrorOf(std::string_view bytes, const ImageLimits& limits = {}) {
  try {
    CheckImageHeader(bytes, limits);
  } catch (const ImageError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageHeaderTest, ReadsTheSizeOfPngAndJpeg) {
  const cv::Mat image(30, 50, CV_8UC3, cv::Scalar(10, 200, 30));
  const ImageHeader png = CheckImageHeader(Encode(image, ".png"));
  EXPECT_EQ(png.format, ImageFormat::kPng);
  EXPECT_EQ(png.width, 50u);
  EXPECT_EQ(png.height, 30u);
  const ImageHeader jpeg = CheckImageHeader(Encode(image, ".jpg"));
  EXPECT_EQ(jpeg.format, ImageFormat::kJpeg);
  EXPECT_EQ(jpeg.width, 50u);
  EXPECT_EQ(jpeg.height, 30u);
  std::vector<unsigned char> progressive;
  ASSERT_TRUE(cv::imencode(".jpg", image, progressive, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
  EXPECT_EQ(
      CheckImageHeader({reinterpret_cast<const char*>(progressive.data()), progressive.size()})
          .width,
      50u);
}

TEST(ImageHeaderTest, RefusesHugeImagesFromTheHeaderAlone) {
  EXPECT_EQ(CheckImageHeader(PngClaiming(4000, 3000)).width, 4000u);
  const std::string huge = ErrorOf(PngClaiming(20000, 20000));
  EXPECT_NE(huge.find("20000x20000 pixels is larger than the limit"), std::string::npos) << huge;
  EXPECT_NE(ErrorOf(PngClaiming(16385, 1)), "");
  EXPECT_NE(ErrorOf(PngClaiming(0, 10)).find("size 0x10"), std::string::npos);
  ImageLimits small;
  small.max_pixels = 15;
  EXPECT_NE(ErrorOf(Encode(cv::Mat(4, 4, CV_8UC3), ".jpg"), small), "");
  small = {};
  small.max_file_bytes = 10;
  EXPECT_NE(ErrorOf(Encode(cv::Mat(4, 4, CV_8UC3), ".png"), small).find("more than the limit"),
            std::string::npos);
}

TEST(ImageHeaderTest, RefusesTruncatedAndDamagedFiles) {
  cv::Mat noise(64, 64, CV_8UC3);
  cv::randu(noise, 0, 255);
  const std::string jpeg = Encode(noise, ".jpg");
  const std::string png = Encode(noise, ".png");
  for (std::size_t keep : {jpeg.size() / 2, jpeg.size() - 1, std::size_t{2}, std::size_t{200}}) {
    EXPECT_NE(ErrorOf(jpeg.substr(0, keep)).find("truncated JPEG"), std::string::npos) << keep;
  }
  for (std::size_t keep : {png.size() / 2, png.size() - 1, std::size_t{8}, std::size_t{40}}) {
    EXPECT_NE(ErrorOf(png.substr(0, keep)).find("truncated PNG"), std::string::npos) << keep;
  }
  std::string flipped = png;
  flipped[png.size() / 2] = static_cast<char>(flipped[png.size() / 2] ^ 1);
  EXPECT_NE(ErrorOf(flipped).find("CRC"), std::string::npos);
  EXPECT_NE(ErrorOf("GIF89a..."), "");
  EXPECT_NE(ErrorOf(""), "");
}

class WorldImageTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& bytes) {
    const auto path = temp_.path() / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }
  testing::TempDirectory temp_{"world-image"};
};

TEST_F(WorldImageTest, LoadsACompleteImageAndRefusesTheRest) {
  const cv::Mat photo =
      LoadWorldImage(std::string(NAOXCS_SOURCE_DIR) + "/tests/data/images/coffee.png");
  EXPECT_EQ(photo.type(), CV_8UC3);
  EXPECT_GT(photo.cols, 0);
  cv::Mat noise(64, 64, CV_8UC3);
  cv::randu(noise, 0, 255);
  const std::string jpeg = Encode(noise, ".jpg");
  EXPECT_EQ(LoadWorldImage(Write("whole.jpg", jpeg)).cols, 64);
  const std::string half = Write("half.jpg", jpeg.substr(0, jpeg.size() / 2));
  try {
    LoadWorldImage(half);
    FAIL() << "a half JPEG was decoded";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(half + ": truncated JPEG"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadWorldImage(Write("huge.png", PngClaiming(20000, 20000))), ImageError);
  EXPECT_THROW(LoadWorldImage("/dev/zero"), std::runtime_error);
}

}  // namespace
}  // namespace naoxcs::sim
