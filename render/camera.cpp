#include "render/camera.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/bsdf.h"
#include "render/limits.h"

namespace liondance::render {

namespace {

std::string text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

std::string camera_transform_problem(const Mat4& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(m.m[r][c])) return "its transform is not finite";
  for (int r = 0; r < 3; ++r)
    if (!(std::abs(m.m[r][3]) <= kMaxCoordinate))
      return "its position (" + text(m.m[0][3]) + ", " + text(m.m[1][3]) + ", " + text(m.m[2][3]) +
             ") is beyond the +-" + text(kMaxCoordinate) + " the ray tracer reaches";
  // The camera's axes in world space, in double so that tiny and huge scales do not overflow.
  double axis[3][3], length[3];
  static const char* const kAxis[3] = {"X", "Y", "Z"};
  for (int c = 0; c < 3; ++c) {
    length[c] = std::sqrt(double(m.m[0][c]) * m.m[0][c] + double(m.m[1][c]) * m.m[1][c] +
                          double(m.m[2][c]) * m.m[2][c]);
    if (!(length[c] > 0))
      return std::string("its transform has no extent along the camera's ") + kAxis[c] +
             " axis (a scale of 0?)";
    // Rays are normalised after the transform, in float (with denormals flushed).
    constexpr double kMinScale = 1e-12, kMaxScale = 1e12;
    if (!(length[c] >= kMinScale && length[c] <= kMaxScale))
      return std::string("its transform scales the camera's ") + kAxis[c] + " axis by " +
             text(length[c]) + " (outside " + text(kMinScale) + ".." + text(kMaxScale) + ")";
    for (int r = 0; r < 3; ++r)
      axis[c][r] = m.m[r][c] / length[c];
  }
  // The volume of the unit axes' parallelepiped: 1 for a rotation, 0 when they are coplanar.
  const double volume = axis[0][0] * (axis[1][1] * axis[2][2] - axis[1][2] * axis[2][1]) -
                        axis[0][1] * (axis[1][0] * axis[2][2] - axis[1][2] * axis[2][0]) +
                        axis[0][2] * (axis[1][0] * axis[2][1] - axis[1][1] * axis[2][0]);
  constexpr double kMinVolume = 1e-3;
  if (!(std::abs(volume) >= kMinVolume))
    return "its transform's axes are (nearly) coplanar, so it has no view direction";
  return "";
}

CameraModel::CameraModel(const Camera& camera, int width, int height)
    : to_world_(camera.camera_to_world), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("camera: image size must be > 0");
  if (const std::string problem = camera_transform_problem(to_world_); !problem.empty())
    throw std::invalid_argument("camera: " + problem);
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
  if (!(fov_ > 0 && fov_ < kPi && std::isfinite(focal_mm)))
    throw std::invalid_argument("camera: the focal length and sensor give no field of view");
  tan_half_ = std::tan(0.5f * fov_);
  aspect_ = float(width) / float(height);
  // Thin lens: aperture diameter = focal length / N (millimetres to metres).
  lens_radius_ = camera.f_stop > 0 ? 0.5f * (focal_mm * 1e-3f) / camera.f_stop : 0.0f;
  focus_distance_ = camera.focus_distance;
  if (!std::isfinite(lens_radius_))
    throw std::invalid_argument("camera: f_stop gives no finite aperture");
  if (lens_radius_ > 0 && !(focus_distance_ > 0 && std::isfinite(focus_distance_)))
    throw std::invalid_argument("camera: focus_distance must be > 0 and finite with a thin lens");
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
