#include "client/vision/vision_options.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <string>
#include <vector>

namespace naoxcs::vision {
namespace {

// Parses `args` (without a program name) into a fresh VisionOptions.
VisionOptions Parsed(std::vector<std::string> args) {
  VisionOptions options;
  CLI::App app{"test", "test"};
  options.AddTo(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  app.parse(args);
  return options;
}

// What a child process is handed gives it the same vision config.
TEST(VisionOptionsTest, ArgumentsRebuildTheSameConfig) {
  const VisionOptions given = Parsed({"--hue-min", "170", "--hue-max", "8", "--min-pixels", "55",
                                      "--region-purity", "0.35", "--open-radius", "2"});
  const std::vector<std::string> args = given.Arguments();
  EXPECT_EQ(args.size(), 10u);
  const VisionOptions child = Parsed(args);
  const GridConfig a = given.Resolve(), b = child.Resolve();
  EXPECT_EQ(b.red.hue_min, 170);
  EXPECT_EQ(b.red.hue_max, a.red.hue_max);
  EXPECT_EQ(b.min_pixels_per_cell, 55);
  EXPECT_EQ(b.open_radius_px, a.open_radius_px);
  EXPECT_DOUBLE_EQ(b.min_region_purity, 0.35);
  EXPECT_TRUE(Parsed({}).Arguments().empty());
}

}  // namespace
}  // namespace naoxcs::vision
