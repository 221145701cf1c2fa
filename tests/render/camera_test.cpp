#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
