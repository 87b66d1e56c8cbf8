#include "client/vision/grid_config_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "client/vision/calibration.hpp"

namespace naoxcs::vision {
namespace {

std::filesystem::path TempDir() {
  auto dir =
      std::filesystem::temp_directory_path() / ("naoxcs-vision-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string ErrorOf(const nlohmann::json& json) {
  try {
    GridConfigFromJson(json);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool SameConfig(const GridConfig& a, const GridConfig& b) {
  return GridConfigToJson(a) == GridConfigToJson(b);
}

TEST(GridConfigFileTest, SaveLoadRoundTrip) {
  GridConfig config;
  config.red = {8, 15, 120, 90};
  config.min_pixels_per_cell = 12;
  config.scale_with_resolution = false;
  config.open_radius_px = 3;
  config.min_region_purity = 0.25;
  config.region_hue_margin = 9;
  const auto path = TempDir() / "vision.json";
  SaveGridConfig(path, config);
  EXPECT_TRUE(SameConfig(LoadGridConfig(path), config));
  // Only the file itself is left: the temporary was renamed over it.
  int files = 0;
  for ([[maybe_unused]] const auto& entry :
       std::filesystem::directory_iterator(path.parent_path())) {
    ++files;
  }
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(path.parent_path());
}

TEST(GridConfigFileTest, ShippedConfigsLoad) {
  const std::string dir = std::string(NAOXCS_SOURCE_DIR) + "/config/";
  EXPECT_TRUE(SameConfig(LoadGridConfig(dir + "vision-default.json"), GridConfig{}))
      << "config/vision-default.json must hold the GridConfig defaults";
  const GridConfig photo = LoadGridConfig(dir + "vision-photo.json");
  EXPECT_EQ(photo.open_radius_px, 2);
  EXPECT_EQ(photo.min_region_purity, 0.5);
}

TEST(GridConfigFileTest, MissingFieldsKeepDefaults) {
  const GridConfig config =
      GridConfigFromJson({{"format", "naoxcs-vision"}, {"version", 1}, {"red", {{"hue_max", 9}}}});
  GridConfig expected;
  expected.red.hue_max = 9;
  EXPECT_TRUE(SameConfig(config, expected));
}

TEST(GridConfigFileTest, RefusesBadFilesClearly) {
  const nlohmann::json good = GridConfigToJson(GridConfig{});
  auto wrong_version = good;
  wrong_version["version"] = 2;
  EXPECT_NE(ErrorOf(wrong_version).find("version 2"), std::string::npos);
  auto wrong_format = good;
  wrong_format["format"] = "something";
  EXPECT_NE(ErrorOf(wrong_format).find("format"), std::string::npos);
  auto unknown = good;
  unknown["red"]["hue_low_max"] = 6;
  EXPECT_NE(ErrorOf(unknown).find("hue_low_max"), std::string::npos);
  auto wrong_type = good;
  wrong_type["min_pixels_per_cell"] = "forty";
  EXPECT_NE(ErrorOf(wrong_type).find("min_pixels_per_cell"), std::string::npos);
  auto out_of_range = good;
  out_of_range["red"]["hue_min"] = 180;
  out_of_range["min_region_purity"] = 2.0;
  const std::string both = ErrorOf(out_of_range);
  EXPECT_NE(both.find("hue_min=180"), std::string::npos) << both;
  EXPECT_NE(both.find("min_region_purity=2"), std::string::npos) << both;

  const auto path = TempDir() / "broken.json";
  std::ofstream(path) << "{\"format\": \"naoxcs-vision\", ";
  try {
    LoadGridConfig(path);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadGridConfig(path.parent_path() / "absent.json"), std::runtime_error);
  std::filesystem::remove_all(path.parent_path());
}

TEST(GridConfigFileTest, SaveRefusesAnInvalidConfigAndKeepsTheOldFile) {
  const auto path = TempDir() / "vision.json";
  SaveGridConfig(path, GridConfig{});
  GridConfig bad;
  bad.open_radius_px = -1;
  EXPECT_THROW(SaveGridConfig(path, bad), std::invalid_argument);
  EXPECT_TRUE(SameConfig(LoadGridConfig(path), GridConfig{}));
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
}  // namespace naoxcs::vision
