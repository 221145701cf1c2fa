#include "render/camera.h"

#include <cmath>
#include <stdexcept>

#include "render/bsdf.h"

namespace liondance::render {

CameraModel::CameraModel(const Camera& camera, int width, int height)
    : to_world_(camera.camera_to_world), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("camera: image size must be > 0");
  float focal_mm = camera.focal_length_mm;
  if (focal_mm > 0) {
    if (!(camera.sensor_height_mm > 0))
      throw std::invalid_argument("camera: sensor_height_mm must be > 0");
    fov_ = 2 * std::atan(0.5f * camera.sensor_height_mm / focal_mm);
  } else {
    fov_ = camera.vertical_fov_degrees * kPi / 180;
    if (!(fov_ > 0 && fov_ < kPi))
      throw std::invalid_argument("camera: vertical field of view must be in (0, 180) degrees");
    focal_mm = 0.5f * camera.sensor_height_mm / std::tan(0.5f * fov_);
  }
  tan_half_ = std::tan(0.5f * fov_);
  aspect_ = float(width) / float(height);
  // Thin lens: aperture diameter = focal length / N (millimetres to metres).
  lens_radius_ = camera.f_stop > 0 ? 0.5f * (focal_mm * 1e-3f) / camera.f_stop : 0.0f;
  focus_distance_ = camera.focus_distance;
  if (lens_radius_ > 0 && !(focus_distance_ > 0))
    throw std::invalid_argument("camera: focus_distance must be > 0 with a thin lens");
  shutter_open_ = camera.shutter_open;
  shutter_close_ = camera.shutter_close;
  if (!(shutter_open_ >= 0 && shutter_close_ <= 1 && shutter_open_ <= shutter_close_))
    throw std::invalid_argument("camera: need 0 <= shutter_open <= shutter_close <= 1");
  position_ = to_world_.point({0, 0, 0});
  forward_ = normalize(to_world_.vector({0, 0, -1}));
  pixel_spread_ = 2 * tan_half_ / float(height);
}

CameraRay CameraModel::generate(float x, float y, Vec2 lens, float u_time) const {
  // Film point on the z = -1 plane of camera space (+x right, +y up).
  const float sx = (2 * x / float(width_) - 1) * tan_half_ * aspect_;
  const float sy = (1 - 2 * y / float(height_)) * tan_half_;
  Vec3 origin{0, 0, 0};
  Vec3 dir = normalize(Vec3{sx, sy, -1});
  if (lens_radius_ > 0) {
    // Thin lens: every ray through the film point meets at the plane of focus.
    const Vec3 focus = dir * (focus_distance_ / -dir.z);
    const Vec2 d = sample_concentric_disc(lens);
    origin = {d.x * lens_radius_, d.y * lens_radius_, 0};
    dir = normalize(focus - origin);
  }
  CameraRay ray;
  ray.origin = to_world_.point(origin);
  ray.direction = normalize(to_world_.vector(dir));
  ray.time = shutter_open_ + (shutter_close_ - shutter_open_) * u_time;
  return ray;
}

}  // namespace liondance::render
