#include "sim/pinhole_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace naoxcs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(PinholeCameraTest, FieldOfViewMatchesNaoTopCamera) {
  const PinholeCamera cam;
  // The image edges are at half the field of view.
  EXPECT_NEAR(2.0 * std::atan(160.0 / cam.fx()), 60.97 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(2.0 * std::atan(120.0 / cam.fy()), 47.64 * kPi / 180.0, 1e-12);
}

TEST(PinholeCameraTest, StraightAheadIsTheImageCentre) {
  const PinholeCamera cam;
  const auto p = cam.Project(PinholeCamera::Direction(0.0, 0.0), {0.0, 0.0}, 0.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 160.0, 1e-9);
  EXPECT_NEAR(p->y(), 120.0, 1e-9);
  // Looking at a target's direction puts it in the centre, wherever it is.
  const auto q = cam.Project(PinholeCamera::Direction(0.7, -0.3), {0.7, -0.3}, 0.0);
  EXPECT_NEAR(q->x(), 160.0, 1e-9);
  EXPECT_NEAR(q->y(), 120.0, 1e-9);
  EXPECT_FALSE(cam.Project(PinholeCamera::Direction(kPi, 0.0), {0.0, 0.0}, 0.0).has_value());
}

// After N steps the target moves by N x 0.1 rad in the image: the angle between the optical axis
// and the target's ray is N x 0.1.
TEST(PinholeCameraTest, StepsTurnTheViewByTheirAngle) {
  const PinholeCamera cam;
  const Eigen::Vector3d ahead = PinholeCamera::Direction(0.0, 0.0);
  for (int n = 1; n <= 4; ++n) {
    // n steps left: the target straight ahead appears to the right of centre.
    const auto left = cam.Project(ahead, {0.1 * n, 0.0}, 0.0);
    ASSERT_TRUE(left.has_value());
    EXPECT_NEAR(std::atan((left->x() - cam.cx()) / cam.fx()), 0.1 * n, 1e-9);
    EXPECT_NEAR(left->y(), cam.cy(), 1e-9);
    // n steps up (pitch -): the target appears below centre.
    const auto up = cam.Project(ahead, {0.0, -0.1 * n}, 0.0);
    EXPECT_NEAR(std::atan((up->y() - cam.cy()) / cam.fy()), 0.1 * n, 1e-9);
    EXPECT_NEAR(up->x(), cam.cx(), 1e-9);
  }
}

TEST(PinholeCameraTest, BodyRotationTurnsTheWorldTheOtherWay) {
  const PinholeCamera cam;
  // Turning the body left by 0.3 is, for the view, like turning the head left by 0.3.
  const Eigen::Vector3d target = PinholeCamera::Direction(0.1, 0.05);
  const auto body = cam.Project(target, {0.0, 0.0}, 0.3);
  const auto head = cam.Project(target, {0.3, 0.0}, 0.0);
  EXPECT_NEAR(body->x(), head->x(), 1e-9);
  EXPECT_NEAR(body->y(), head->y(), 1e-9);
}

TEST(PinholeCameraTest, RayAndProjectionAreInverse) {
  CameraConfig config;
  config.width = 640;
  config.height = 480;
  const PinholeCamera cam(config);
  const msg::HeadPose pose{-0.4, 0.2};
  const Eigen::Vector2d pixel(123.5, 400.25);
  const Eigen::Vector3d world = PinholeCamera::CameraToWorld(pose, 0.0) * cam.RayInCamera(pixel);
  const auto back = cam.Project(world * 2.5, pose, 0.0);
  EXPECT_NEAR(back->x(), pixel.x(), 1e-9);
  EXPECT_NEAR(back->y(), pixel.y(), 1e-9);
}

TEST(PinholeCameraTest, RefusesBadConfig) {
  CameraConfig config;
  config.width = 0;
  config.horizontal_fov_rad = 4.0;
  try {
    PinholeCamera cam(config);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("width=0"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("horizontal_fov_rad=4"), std::string::npos);
  }
}

}  // namespace
}  // namespace naoxcs::sim
