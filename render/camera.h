#pragma once
// Perspective camera rays: pinhole or thin lens, with a time inside the shutter interval.

#include <string>

#include "render/math.h"
#include "render/scene.h"

namespace liondance::render {

// Why `camera_to_world` cannot place a camera, or "" when it can: every entry finite, the
// position within kMaxCoordinate (render/limits.h), and three axes of non-zero length that are
// far from coplanar (a scale of 0 or a zero matrix are not cameras). Scale and mirroring are
// allowed: rays are normalised after the transform.
std::string camera_transform_problem(const Mat4& camera_to_world);

struct CameraRay {
  Vec3 origin;
  Vec3 direction;  // unit
  float time = 0;
};

class CameraModel {
 public:
  // Throws std::invalid_argument for a transform camera_transform_problem refuses and for a bad
  // lens, field of view or shutter.
  CameraModel(const Camera& camera, int width, int height);

  // A ray through film position (x, y) in pixels (0,0 = top-left corner of the image), with lens
  // sample `lens` and time sample `u_time` in [0,1).
  CameraRay generate(float x, float y, Vec2 lens, float u_time) const;

  float vertical_fov_radians() const { return fov_; }
  float lens_radius() const { return lens_radius_; }
  // The angle one pixel subtends at the image centre (for ray-cone texture footprints).
  float pixel_spread() const { return pixel_spread_; }
  Vec3 position() const { return position_; }
  Vec3 forward() const { return forward_; }  // unit view axis in world space

 private:
  Mat4 to_world_;
  Vec3 position_, forward_;
  float fov_, tan_half_, aspect_;
  int width_, height_;
  float lens_radius_, focus_distance_;
  float shutter_open_, shutter_close_;
  float pixel_spread_;
};

}  // namespace liondance::render
