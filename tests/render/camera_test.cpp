#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace lr = liondance::render;

namespace {

TEST(Camera, CentreRayLooksDownTheViewAxis) {
  lr::Camera c;
  c.camera_to_world = lr::Mat4::look_at({1, 2, 3}, {1, 2, -7}, {0, 1, 0});
  const lr::CameraModel m(c, 64, 32);
  const lr::CameraRay r = m.generate(32, 16, {0.5f, 0.5f}, 0.5f);
  EXPECT_NEAR(r.direction.z, -1, 1e-6);
  EXPECT_NEAR(r.origin.x, 1, 1e-6);
  EXPECT_NEAR(r.origin.y, 2, 1e-6);
  // The top edge of the image is half the vertical field of view up.
  const lr::CameraRay top = m.generate(32, 0, {0.5f, 0.5f}, 0);
  EXPECT_NEAR(std::atan2(top.direction.y, -top.direction.z), 20 * lr::kPi / 180, 1e-5);
}

TEST(Camera, FocalLengthAndSensorGiveTheFieldOfView) {
  lr::Camera c;
  c.focal_length_mm = 50;
  c.sensor_height_mm = 24;
  const lr::CameraModel m(c, 10, 10);
  EXPECT_NEAR(m.vertical_fov_radians(), 2 * std::atan(12.0 / 50.0), 1e-6);
  c.f_stop = 2;
  EXPECT_NEAR(lr::CameraModel(c, 10, 10).lens_radius(), 0.05 / 2 / 2, 1e-7);
}

TEST(Camera, ThinLensRaysMeetAtTheFocusPlane) {
  lr::Camera c;
  c.focal_length_mm = 50;
  c.f_stop = 1.4f;
  c.focus_distance = 3;
  const lr::CameraModel m(c, 20, 20);
  for (const lr::Vec2 lens : {lr::Vec2{0.1f, 0.2f}, lr::Vec2{0.9f, 0.5f}, lr::Vec2{0.4f, 0.95f}}) {
    const lr::CameraRay r = m.generate(5, 7, lens, 0);
    const float t = -3 / r.direction.z;  // reach z = -3
    const lr::Vec3 p = r.origin + r.direction * t;
    const lr::CameraRay pin = m.generate(5, 7, {0.5f, 0.5f}, 0);
    const lr::Vec3 q = pin.origin + pin.direction * (-3 / pin.direction.z);
    EXPECT_NEAR(p.x, q.x, 1e-5);
    EXPECT_NEAR(p.y, q.y, 1e-5);
  }
}

TEST(Camera, RayTimesSpanTheShutter) {
  lr::Camera c;
  c.shutter_open = 0.25f;
  c.shutter_close = 0.75f;
  const lr::CameraModel m(c, 4, 4);
  EXPECT_FLOAT_EQ(m.generate(1, 1, {}, 0).time, 0.25f);
  EXPECT_FLOAT_EQ(m.generate(1, 1, {}, 0.5f).time, 0.5f);
  c.shutter_close = 0.1f;
  EXPECT_THROW(lr::CameraModel(c, 4, 4), std::invalid_argument);
}

void expect_axis(const lr::Mat4& m, int column, lr::Vec3 want, const char* what) {
  EXPECT_NEAR(m.m[0][column], want.x, 1e-6) << what;
  EXPECT_NEAR(m.m[1][column], want.y, 1e-6) << what;
  EXPECT_NEAR(m.m[2][column], want.z, 1e-6) << what;
}

TEST(Camera, LookingAlongTheUpAxisTurnsTheImageUpToMinusZ) {
  // Straight down (the shot's fixed camera at [2, 0, 10] looking at [2, 0, 0], y up here):
  // the image's right is +X and its up -Z (the shot's +y), as a map is drawn.
  const lr::Mat4 down = lr::Mat4::look_at({2, 10, 0}, {2, 0, 0}, {0, 1, 0});
  expect_axis(down, 0, {1, 0, 0}, "right");
  expect_axis(down, 1, {0, 0, -1}, "up");
  expect_axis(down, 2, {0, 1, 0}, "back");
  EXPECT_EQ(lr::camera_transform_problem(down), "");
  // Straight up: up is still -Z, so right turns to -X (the view from below)
  const lr::Mat4 up = lr::Mat4::look_at({0, 0, 0}, {0, 5, 0}, {0, 1, 0});
  expect_axis(up, 0, {-1, 0, 0}, "right");
  expect_axis(up, 1, {0, 0, -1}, "up");
  // With Z as the up axis, looking along it falls back to +Y
  const lr::Mat4 along_z = lr::Mat4::look_at({0, 0, 3}, {0, 0, 0}, {0, 0, 1});
  expect_axis(along_z, 1, {0, 1, 0}, "up");
  // A view just off the axis keeps its own orientation: leaning towards -Z, the image's up
  // is +Z, the fallback's opposite
  const lr::Mat4 tilted = lr::Mat4::look_at({0, 10, -0.01f}, {0, 0, 0}, {0, 1, 0});
  EXPECT_GT(tilted.m[2][1], 0.99f);
}

TEST(Camera, TransformsThatPlaceNoCameraAreRefused) {
  lr::Mat4 flat = lr::Mat4::scale({1, 0, 1});
  EXPECT_NE(lr::camera_transform_problem(flat).find("Y axis"), std::string::npos);
  lr::Mat4 zero;
  for (auto& row : zero.m)
    for (float& v : row)
      v = 0;
  EXPECT_NE(lr::camera_transform_problem(zero), "");
  const lr::Mat4 far = lr::Mat4::translate({1e38f, 0, 0});
  EXPECT_NE(lr::camera_transform_problem(far).find("beyond"), std::string::npos);
  lr::Mat4 nan = lr::Mat4::identity();
  nan.m[1][2] = NAN;
  EXPECT_NE(lr::camera_transform_problem(nan).find("not finite"), std::string::npos);
  lr::Mat4 sheared = lr::Mat4::identity();
  sheared.m[0][1] = 1;  // Y axis along X: no view direction off the plane
  sheared.m[1][1] = 1e-5f;
  EXPECT_NE(lr::camera_transform_problem(sheared).find("coplanar"), std::string::npos);
  // eye == target cannot look anywhere
  const lr::Mat4 nowhere = lr::Mat4::look_at({1, 1, 1}, {1, 1, 1}, {0, 1, 0});
  EXPECT_NE(lr::camera_transform_problem(nowhere), "");

  for (const lr::Mat4& m : {flat, zero, far, nan, sheared, nowhere}) {
    lr::Camera c;
    c.camera_to_world = m;
    EXPECT_THROW(lr::CameraModel(c, 4, 4), std::invalid_argument);
  }
  // Scale and mirroring are fine: rays are normalised
  lr::Camera scaled;
  scaled.camera_to_world = lr::Mat4::scale({2, 2, -2});
  const lr::CameraRay r = lr::CameraModel(scaled, 4, 4).generate(2, 2, {0.5f, 0.5f}, 0);
  EXPECT_NEAR(r.direction.z, 1, 1e-6);
}

}  // namespace
