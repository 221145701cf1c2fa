#include "render/environment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/bsdf.h"
#include "render/limits.h"

namespace liondance::render {

Vec2 direction_to_latlong(Vec3 d) {
  float u = 0.5f + std::atan2(d.x, -d.z) / (2 * kPi);
  const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
  if (u >= 1) u -= 1;
  if (u < 0) u += 1;
  return {u, v};
}

Vec3 latlong_to_direction(Vec2 uv) {
  const float phi = (uv.x - 0.5f) * 2 * kPi;
  const float theta = uv.y * kPi;
  const float s = std::sin(theta);
  return {s * std::sin(phi), std::cos(theta), -s * std::cos(phi)};
}

namespace {

// Throws unless every radiance the environment can give is finite and within kMaxRadiance.
void check_representable(const Environment& env) {
  using Type = Environment::Type;
  const auto check = [&](double value, const char* what) {
    if (!(std::abs(value * double(env.intensity)) <= kMaxRadiance)) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "environment: %s %g times intensity %g is not a radiance the renderer "
                    "represents (finite, at most %g)",
                    what, value, double(env.intensity), double(kMaxRadiance));
      throw std::invalid_argument(text);
    }
  };
  if (!(env.intensity >= 0 && std::isfinite(env.intensity)))
    throw std::invalid_argument("environment: its intensity must be finite and >= 0");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(env.rotation.m[r][c]))
        throw std::invalid_argument("environment: its rotation is not finite");
  if (env.type == Type::kUniform) check(env.colour.max_abs_component(), "a colour of");
  if (env.type == Type::kSky)
    for (const RGB& c : {env.sky_zenith, env.sky_horizon, env.sky_ground, env.sky_glow})
      check(c.max_abs_component(), "a sky colour of");
  if (env.type == Type::kPhysicalSky) {
    if (!(env.sky_turbidity >= 1.7f && env.sky_turbidity <= 10))
      throw std::invalid_argument("environment: sky_turbidity " +
                                  std::to_string(env.sky_turbidity) +
                                  " is outside the physical sky's [1.7, 10]");
    for (const auto& row : env.sky_xyz_to_rgb)
      for (float v : row)
        if (!std::isfinite(v))
          throw std::invalid_argument("environment: sky_xyz_to_rgb is not finite");
    check(env.sky_ground.max_abs_component(), "a sky colour of");
  }
  if (env.type == Type::kImage)
    for (float v : env.image_rgb)
      if (!(std::abs(double(v) * double(env.intensity)) <= kMaxRadiance)) check(v, "a texel of");
}

}  // namespace

EnvironmentLight::EnvironmentLight(const Environment& environment, const Sun& sun)
    : env_(environment) {
  using Type = Environment::Type;
  if (env_.type == Type::kNone) return;
  if (env_.type == Type::kImage) {
    if (env_.image_width <= 0 || env_.image_height <= 0 ||
        env_.image_rgb.size() != size_t(env_.image_width) * size_t(env_.image_height) * 3)
      throw std::invalid_argument("environment image: buffer size does not match width*height*3");
  }
  check_representable(env_);
  to_local_ = env_.rotation.inverse();
  if (sun.enabled && length(sun.direction) > 0) {
    sun_direction_ = normalize(to_local_.vector(sun.direction));
    sun_glow_ = !env_.sky_glow.is_black();
  }
  if (env_.type == Type::kPhysicalSky) {
    const Vec3 towards = to_local_.vector(sun.direction);
    if (!(length(towards) > 0) || !isfinite(towards))
      throw std::invalid_argument("environment: the physical sky needs the sun's direction");
    physical_sky_.emplace(towards, env_.sky_turbidity);
  }
  active_ = true;
  if (env_.type == Type::kUniform) {
    uniform_ = true;
    mean_ = (env_.colour * env_.intensity).average();
    active_ = mean_ > 0;
    return;
  }

  // Tabulate radiance * sin(theta) at texel centres; the image's own grid, or 256 x 128 for
  // the sky. Samples from this density are exact texels of the image.
  // A Preetham sky peaks within a few degrees of the sun; 256 x 128 texels of 1.4 degrees
  // catch it as well as the gradient sky's glow.
  table_width_ = env_.type == Type::kImage ? env_.image_width : 256;
  table_height_ = env_.type == Type::kImage ? env_.image_height : 128;
  std::vector<float> weights(size_t(table_width_) * size_t(table_height_));
  double sum = 0, solid = 0;
  for (int y = 0; y < table_height_; ++y) {
    const float v = (float(y) + 0.5f) / float(table_height_);
    const float sin_theta = std::sin(v * kPi);
    for (int x = 0; x < table_width_; ++x) {
      const float u = (float(x) + 0.5f) / float(table_width_);
      const float l = std::max(0.0f, local_radiance(latlong_to_direction({u, v})).average());
      weights[size_t(y) * size_t(table_width_) + size_t(x)] = l * sin_theta;
      sum += double(l) * sin_theta;
      solid += sin_theta;
    }
  }
  mean_ = float(sum / solid);
  active_ = mean_ > 0;
  distribution_ = Distribution2D(weights, table_width_, table_height_);
}

RGB EnvironmentLight::local_radiance(Vec3 d) const {
  using Type = Environment::Type;
  switch (env_.type) {
    case Type::kNone:
      return RGB(0.0f);
    case Type::kUniform:
      return env_.colour * env_.intensity;
    case Type::kSky: {
      RGB c;
      if (d.y >= 0) {
        const float t = std::pow(d.y, 1 / std::max(env_.sky_exponent, 1e-3f));
        c = lerp(env_.sky_horizon, env_.sky_zenith, t);
      } else {
        c = env_.sky_ground;
      }
      if (sun_glow_) {
        const float cos_angle = dot(d, sun_direction_);
        c += env_.sky_glow * std::exp(-(1 - cos_angle) / std::max(env_.sky_glow_width, 1e-5f));
      }
      return c * env_.intensity;
    }
    case Type::kPhysicalSky: {
      if (d.y < 0) return env_.sky_ground * env_.intensity;
      const Xyz xyz = physical_sky_->radiance(d);
      const auto& m = env_.sky_xyz_to_rgb;
      const auto row = [&](int r) {
        return std::max(0.0f, m[r][0] * xyz.x + m[r][1] * xyz.y + m[r][2] * xyz.z);
      };
      return RGB(row(0), row(1), row(2)) * env_.intensity;
    }
    case Type::kImage: {
      // Nearest texel: the same piecewise-constant function the sampling table holds. A NaN
      // direction has no texel; negative channels are black (the table weighs at least 0).
      const Vec2 uv = direction_to_latlong(d);
      if (!(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1)) return RGB(NAN);
      const int x = std::min(int(uv.x * float(env_.image_width)), env_.image_width - 1);
      const int y = std::min(int(uv.y * float(env_.image_height)), env_.image_height - 1);
      const float* p = &env_.image_rgb[(size_t(y) * size_t(env_.image_width) + size_t(x)) * 3];
      return RGB(std::max(p[0], 0.0f), std::max(p[1], 0.0f), std::max(p[2], 0.0f)) * env_.intensity;
    }
  }
  return RGB(0.0f);
}

RGB EnvironmentLight::radiance(Vec3 world_direction) const {
  if (env_.type == Environment::Type::kNone) return RGB(0.0f);
  return local_radiance(to_local_.vector(world_direction));
}

Vec3 EnvironmentLight::sample(Vec2 u, float* pdf) const {
  if (uniform_) {
    // Uniform over the sphere.
    const float z = 1 - 2 * u.x;
    const float r = std::sqrt(std::max(0.0f, 1 - z * z));
    const float phi = 2 * kPi * u.y;
    *pdf = 1 / (4 * kPi);
    return {r * std::cos(phi), r * std::sin(phi), z};
  }
  float pdf_uv = 0;
  const Vec2 uv = distribution_.sample(u, &pdf_uv);
  const float sin_theta = std::sin(uv.y * kPi);
  const Vec3 local = latlong_to_direction(uv);
  *pdf = sin_theta > 0 ? pdf_uv / (2 * kPi * kPi * sin_theta) : 0;
  return normalize(env_.rotation.vector(local));
}

float EnvironmentLight::pdf(Vec3 world_direction) const {
  if (!active_) return 0;
  if (uniform_) return 1 / (4 * kPi);
  const Vec3 local = to_local_.vector(world_direction);
  const Vec2 uv = direction_to_latlong(local);
  const float sin_theta = std::sin(uv.y * kPi);
  if (!(sin_theta > 0)) return 0;
  return distribution_.pdf(uv) / (2 * kPi * kPi * sin_theta);
}

}  // namespace liondance::render
