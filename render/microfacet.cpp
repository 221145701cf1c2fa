#include "render/bsdf.h"

#include <algorithm>
#include <cmath>

// The lobes' closed forms and the direction samplers (render/bsdf.h). Kept apart from bsdf.cpp
// because the build runs them first: make_bsdf_tables integrates the albedo tables with them.

namespace liondance::render {

Vec2 sample_concentric_disc(Vec2 u) {
  // Shirley & Chiu's concentric map keeps the stratification of u.
  const float x = 2 * u.x - 1, y = 2 * u.y - 1;
  if (x == 0 && y == 0) return {0, 0};
  float r, phi;
  if (std::abs(x) > std::abs(y)) {
    r = x;
    phi = (kPi / 4) * (y / x);
  } else {
    r = y;
    phi = kPi / 2 - (kPi / 4) * (x / y);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

Vec3 sample_cosine_hemisphere(Vec2 u) {
  const Vec2 d = sample_concentric_disc(u);
  return {d.x, d.y, std::sqrt(std::max(0.0f, 1 - d.x * d.x - d.y * d.y))};
}

Vec3 sample_uniform_hemisphere(Vec2 u) {
  const float z = u.x;
  const float r = std::sqrt(std::max(0.0f, 1 - z * z));
  const float phi = 2 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Vec3 sample_uniform_cone(Vec2 u, float cos_max) {
  const float z = 1 - u.x * (1 - cos_max);
  const float r = std::sqrt(std::max(0.0f, 1 - z * z));
  const float phi = 2 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

namespace ggx {

float d(Vec3 h, float alpha) {
  if (h.z <= 0) return 0;
  const float a2 = alpha * alpha;
  const float t = h.z * h.z * (a2 - 1) + 1;
  return a2 / (kPi * t * t);
}

float lambda(Vec3 w, float alpha) {
  const float z2 = w.z * w.z;
  if (z2 <= 0) return INFINITY;
  const float tan2 = std::max(0.0f, 1 - z2) / z2;
  return (-1 + std::sqrt(1 + alpha * alpha * tan2)) * 0.5f;
}

float g1(Vec3 w, float alpha) {
  return 1 / (1 + lambda(w, alpha));
}

float g2(Vec3 wo, Vec3 wi, float alpha) {
  return 1 / (1 + lambda(wo, alpha) + lambda(wi, alpha));
}

Vec3 sample_visible_normal(Vec3 wo, float alpha, Vec2 u) {
  // Heitz 2018, "Sampling the GGX Distribution of Visible Normals": stretch the view direction
  // to the hemisphere configuration, sample the projected disc, unstretch.
  const Vec3 vh = normalize(Vec3{alpha * wo.x, alpha * wo.y, wo.z});
  const float lensq = vh.x * vh.x + vh.y * vh.y;
  const Vec3 t1 = lensq > 0 ? Vec3{-vh.y, vh.x, 0} / std::sqrt(lensq) : Vec3{1, 0, 0};
  const Vec3 t2 = cross(vh, t1);
  const float r = std::sqrt(u.x);
  const float phi = 2 * kPi * u.y;
  const float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  const float s = 0.5f * (1 + vh.z);
  p2 = (1 - s) * std::sqrt(std::max(0.0f, 1 - p1 * p1)) + s * p2;
  const Vec3 nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.0f, 1 - p1 * p1 - p2 * p2));
  return normalize(Vec3{alpha * nh.x, alpha * nh.y, std::max(1e-7f, nh.z)});
}

}  // namespace ggx

namespace sheen {

float d(Vec3 h, float alpha) {
  // Charlie: D = (2 + 1/alpha) sin(theta_h)^(1/alpha) / (2 pi).
  const float inv = 1 / alpha;
  const float sin2 = std::max(0.0f, 1 - h.z * h.z);
  return (2 + inv) * std::pow(sin2, 0.5f * inv) / (2 * kPi);
}

namespace {
float lambda_helper(float x, float alpha) {
  const float t = (1 - alpha) * (1 - alpha);
  const float a = 21.5473f + (25.3245f - 21.5473f) * t;
  const float b = 3.82987f + (3.32435f - 3.82987f) * t;
  const float c = 0.19823f + (0.16801f - 0.19823f) * t;
  const float dd = -1.97760f + (-1.27393f + 1.97760f) * t;
  const float e = -4.32054f + (-4.85967f + 4.32054f) * t;
  return a / (1 + b * std::pow(x, c)) + dd * x + e;
}
float lambda(float cos_theta, float alpha) {
  if (cos_theta < 0.5f) return std::exp(lambda_helper(cos_theta, alpha));
  return std::exp(2 * lambda_helper(0.5f, alpha) - lambda_helper(1 - cos_theta, alpha));
}
}  // namespace

float v(Vec3 wo, Vec3 wi, float alpha) {
  if (wo.z <= 0 || wi.z <= 0) return 0;
  const float value = 1 / ((1 + lambda(wo.z, alpha) + lambda(wi.z, alpha)) * (4 * wo.z * wi.z));
  return std::clamp(value, 0.0f, 1.0f);
}

}  // namespace sheen

}  // namespace liondance::render
