#include "sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "client/vision/red_grid_encoder.hpp"
#include "sim/scenario_file.hpp"
#include "sim/scene_renderer.hpp"

namespace naoxcs::sim {
namespace {

const std::string kImages = std::string(NAOXCS_SOURCE_DIR) + "/tests/data/images/";

TEST(WorldTest, MoveTargetKeepsDistanceAndForgetsTheSolutionAndTheStartClaim) {
  World world(LoadScenario("hidden-four-up"));
  ASSERT_EQ(world.scenario().start, StartView::kHidden);
  world.MoveTarget(0.0, 0.0);  // straight ahead: "hidden" would now be false
  EXPECT_EQ(world.scenario().start, StartView::kUnknown);
  world.SetScenario(LoadScenario("two-left"));
  ASSERT_EQ(world.scenario().start, StartView::kVisible);
  const auto version = world.background_version();
  world.MoveTarget(-0.3, 0.2);
  EXPECT_DOUBLE_EQ(world.scenario().target.yaw_rad, -0.3);
  EXPECT_DOUBLE_EQ(world.scenario().target.pitch_rad, 0.2);
  EXPECT_DOUBLE_EQ(world.scenario().target.distance_m, 0.6);
  EXPECT_TRUE(world.scenario().solution.empty());
  EXPECT_EQ(world.scenario().start, StartView::kUnknown);
  EXPECT_EQ(world.background_version(), version) << "moving the target keeps the cached room";
  EXPECT_THROW(world.MoveTarget(4.0, 0.0), std::invalid_argument);
  EXPECT_THROW(world.MoveTarget(0.0, std::nan("")), std::invalid_argument);
}

TEST(WorldTest, RotateBodyAccumulatesAndWraps) {
  World world(LoadScenario("two-left"));
  world.RotateBody(0.5);
  world.RotateBody(0.25);
  EXPECT_NEAR(world.body_yaw_rad(), 0.75, 1e-12);
  world.RotateBody(3.0);
  EXPECT_NEAR(world.body_yaw_rad(), 3.75 - 2.0 * 3.14159265358979323846, 1e-12);
  EXPECT_THROW(world.RotateBody(std::nan("")), std::invalid_argument);
  world.SetScenario(LoadScenario("three-right"));
  EXPECT_DOUBLE_EQ(world.body_yaw_rad(), 0.0);
}

TEST(WorldTest, ARoomSeenBeforeKeepsItsBackgroundVersionAndAPhotoGetsANewOne) {
  World world(LoadScenario("two-left"));
  const auto two_left = world.background_version();
  world.SetScenario(LoadScenario("two-left"));
  EXPECT_EQ(world.background_version(), two_left) << "the same room, a new version";
  world.SetScenario(LoadScenario("three-right"));
  const auto three_right = world.background_version();
  EXPECT_NE(three_right, two_left) << "another room shares a version";
  world.SetScenario(LoadScenario("two-left"));
  EXPECT_EQ(world.background_version(), two_left);
  world.SetPhoto(cv::Mat(100, 200, CV_8UC3, cv::Scalar(10, 20, 30)));
  const auto photo = world.background_version();
  EXPECT_NE(photo, two_left);
  EXPECT_NE(photo, three_right);
  world.SetPhoto(cv::Mat(100, 200, CV_8UC3, cv::Scalar(40, 50, 60)));
  EXPECT_NE(world.background_version(), photo) << "two photographs share a version";
  world.SetScenario(LoadScenario("three-right"));
  EXPECT_EQ(world.background_version(), three_right);
}

// A photograph that a Debian package ships (see tests/data/images/README.md) as the world: the
// head looks around it, and the target is whatever is red in it.
TEST(WorldTest, PhotographWorldIsSeenAroundTheRobot) {
  const cv::Mat photo = cv::imread(kImages + "astronaut.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(photo.empty());
  World world(LoadScenario("two-left"));
  world.SetPhoto(photo, PanoramaBackground::kDefaultSpanRad, "astronaut.png");
  EXPECT_TRUE(world.has_photo());
  EXPECT_THROW(world.MoveTarget(0.1, 0.1), std::logic_error);
  SceneRenderer renderer(CameraConfig{}, 1);
  const vision::RedGridEncoder encoder;
  // Looking up at the face (the photo spans 120 degrees, so the face is 0.5 rad up): not red.
  const auto face = encoder.Encode(renderer.RenderClean(world, {0.0, -0.5}));
  EXPECT_FALSE(vision::IsGoal(face)) << face.ToString();
  // The flag's stripes run down the photo's left edge, about 0.9 rad to the left.
  int steps = 0;
  while (steps <= 15 &&
         !vision::IsGoal(encoder.Encode(renderer.RenderClean(world, {0.1 * steps, -0.5})))) {
    ++steps;
  }
  EXPECT_LE(steps, 15) << "turning left never centred the red flag";
  EXPECT_GE(steps, 4) << "the flag should be well to the left of the face";
  // Turning the body turns the photograph.
  World turned = world;
  turned.RotateBody(1.0);
  const cv::Mat a = renderer.RenderClean(turned, {0.0, -0.2});
  const cv::Mat b = renderer.RenderClean(world, {1.0, -0.2});
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

// The room is a box: flat walls (the front one wall_distance_m ahead, the side ones as far to
// either side), the floor up to them.
TEST(WorldTest, TheRoomHasFlatWallsAndTheFloorReachesThem) {
  const Room room;  // wall_distance_m 2.5, the floor 1.2 m below the camera
  const RoomBackground background(room);
  auto towards = [&](double x, double y, double z) {
    const Bgr c = background.Sample(Eigen::Vector3d(x, y, z).normalized());
    return c.b + c.g + c.r;
  };
  const int floor = room.floor_colour.b + room.floor_colour.g + room.floor_colour.r;
  const int wall = room.wall_colour.b + room.wall_colour.g + room.wall_colour.r;
  // The floor beside the tables near the front-left corner (3.3 m away: beyond a 2.5 m cylinder).
  EXPECT_LT(towards(2.3, 2.3, -1.19), (floor + wall) / 2);
  EXPECT_LT(towards(2.3, -2.3, -1.19), (floor + wall) / 2);
  // The back wall, 1.5 m behind the robot, where a 2.5 m cylinder would have had floor.
  EXPECT_GT(towards(-2.0, 0.5, -1.19), (floor + wall) / 2);
  // The skirting board's top, 0.15 m above the floor, runs straight along the left wall (the
  // tables hide the front wall's): just above it the wall is lighter than just below, from the
  // back wall to the front one.
  for (double x = -1.4; x <= 2.4; x += 0.2) {
    EXPECT_GT(towards(x, 2.5, -1.02), towards(x, 2.5, -1.08)) << "x " << x;
  }
}

// Nowhere in the room of a shipped scenario, in any direction, is there a colour the default
// detector takes for red: only the target is red.
TEST(WorldTest, NoDirectionInAShippedRoomIsRed) {
  const vision::RedThresholds red;
  for (const auto& name : ListScenarios()) {
    const RoomBackground background(LoadScenario(name).room);
    int red_directions = 0;
    for (double elevation = -1.55; elevation <= 1.55; elevation += 0.01) {
      for (double azimuth = -3.14; azimuth <= 3.14; azimuth += 0.01) {
        const Eigen::Vector3d d(std::cos(elevation) * std::cos(azimuth),
                                std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        const Bgr c = background.Sample(d);
        if (red.Matches(c.b, c.g, c.r)) ++red_directions;
      }
    }
    EXPECT_EQ(red_directions, 0) << name;
  }
}

TEST(WorldTest, PanoramaSamplesTheImageCentreStraightAhead) {
  cv::Mat image(100, 200, CV_8UC3, cv::Scalar(10, 20, 30));  // 2:1, a full panorama
  image(cv::Rect(95, 45, 10, 10)).setTo(cv::Scalar(0, 0, 250));
  image(cv::Rect(0, 45, 5, 10)).setTo(cv::Scalar(250, 0, 0));  // behind the robot
  const PanoramaBackground pano(image);
  EXPECT_TRUE(pano.full_panorama());
  const Bgr ahead = pano.Sample(Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(ahead, (Bgr{0, 0, 250}));
  const Bgr behind = pano.Sample(Eigen::Vector3d(-1, -1e-9, 0).normalized());
  EXPECT_GT(behind.b, 100);
  EXPECT_THROW(PanoramaBackground(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(PanoramaBackground(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::sim
