// Hand-labelled bits of real photographs from Debian packages (tests/data/images/real_photos.txt).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "client/vision/calibration.hpp"
#include "client/vision/red_grid_encoder.hpp"

namespace naoxcs::vision {
namespace {

cv::Rect ParseRect(const std::string& text) {
  cv::Rect r;
  char c1 = 0, c2 = 0, c3 = 0;
  std::istringstream in(text);
  if (!(in >> r.x >> c1 >> r.y >> c2 >> r.width >> c3 >> r.height) || c1 != ',' || c2 != ',' ||
      c3 != ',') {
    throw std::invalid_argument("bad rectangle " + text);
  }
  return r;
}

TEST(RealPhotoTest, HandLabelledBits) {
  const std::string manifest_path =
      std::string(NAOXCS_SOURCE_DIR) + "/tests/data/images/real_photos.txt";
  std::ifstream manifest(manifest_path);
  ASSERT_TRUE(manifest) << "cannot open " << manifest_path;
  std::string line;
  int checked = 0;
  int missing = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string path, crop, calibrate, bits;
    GridConfig config;
    ASSERT_TRUE(in >> path >> crop >> calibrate >> config.open_radius_px >>
                config.min_region_purity >> bits)
        << "bad manifest line: " << line;
    ASSERT_EQ(bits.size(), 9u) << line;
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr,
                   "\n*** MISSING %s: install the Debian package that ships it (scripts/lib.sh's "
                   "NAOXCS_PACKAGES lists it; the README's test command installs it) ***\n\n",
                   path.c_str());
      ++missing;
      continue;
    }
    cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << "cannot read " << path;
    if (crop != "-") image = image(ParseRect(crop)).clone();
    cv::resize(image, image, {320, 240}, 0, 0, cv::INTER_AREA);
    std::string how = "default thresholds";
    if (calibrate != "-") {
      config = Calibrate(image, ParseRect(calibrate), config).config;
      how = "calibrated on " + calibrate;
    }
    const RedGridEncoder encoder(config);
    const GridObservation o = encoder.Encode(image);
    std::ostringstream counts;
    for (int c : o.red_pixels) counts << c << ' ';
    for (std::size_t i = 0; i < 9; ++i) {
      if (bits[i] == '?') continue;
      EXPECT_EQ(o.bits[i], bits[i] == '1')
          << path << " crop " << crop << ", " << how << ", open " << config.open_radius_px
          << ", purity " << config.min_region_purity << ": cell index " << i << "; got "
          << o.ToString() << ", expected " << bits << "; red pixels per cell: " << counts.str();
    }
    ++checked;
  }
  if (checked == 0 && missing > 0) {
    GTEST_SKIP() << missing << " photographs missing (package opencv-doc not installed)";
  }
  EXPECT_EQ(missing, 0) << "some labelled photographs are missing";
  EXPECT_GE(checked, 8);
}

}  // namespace
}  // namespace naoxcs::vision
