#include "render/sky.h"

#include <algorithm>
#include <cmath>

namespace liondance::render {

float PreethamSky::Perez::operator()(float cos_theta, float gamma, float cos_gamma) const {
  return (1 + a * std::exp(b / cos_theta)) *
         (1 + c * std::exp(d * gamma) + e * cos_gamma * cos_gamma);
}

PreethamSky::PreethamSky(Vec3 sun, float turbidity) {
  const float t = turbidity;
  sun_ = normalize(sun);
  // The fit stops at the horizon: keep the sun a degree above it
  const float max_theta = 89.0f * kPi / 180;
  theta_s_ = std::min(std::acos(std::clamp(sun_.y, -1.0f, 1.0f)), max_theta);
  if (std::acos(std::clamp(sun_.y, -1.0f, 1.0f)) > max_theta) {
    const float horizontal = std::sqrt(sun_.x * sun_.x + sun_.z * sun_.z);
    const float s = std::sin(max_theta) / (horizontal > 0 ? horizontal : 1);
    sun_ = horizontal > 0 ? Vec3{sun_.x * s, std::cos(max_theta), sun_.z * s}
                          : Vec3{std::sin(max_theta), std::cos(max_theta), 0};
  }

  // Perez coefficients for Y, x and y (Preetham et al., appendix A.2)
  perez_[0] = {0.1787f * t - 1.4630f, -0.3554f * t + 0.4275f, -0.0227f * t + 5.3251f,
               0.1206f * t - 2.5771f, -0.0670f * t + 0.3703f};
  perez_[1] = {-0.0193f * t - 0.2592f, -0.0665f * t + 0.0008f, -0.0004f * t + 0.2125f,
               -0.0641f * t - 0.8989f, -0.0033f * t + 0.0452f};
  perez_[2] = {-0.0167f * t - 0.2608f, -0.0950f * t + 0.0092f, -0.0079f * t + 0.2102f,
               -0.0441f * t - 1.6537f, -0.0109f * t + 0.0529f};

  // Zenith luminance (kcd/m^2) and chromaticity (appendix A.2)
  const float th = theta_s_, th2 = th * th, th3 = th2 * th, t2 = t * t;
  const float chi = (4.0f / 9.0f - t / 120.0f) * (kPi - 2 * th);
  zenith_[0] = (4.0453f * t - 4.9710f) * std::tan(chi) - 0.2155f * t + 2.4192f;
  zenith_[1] = t2 * (0.00166f * th3 - 0.00375f * th2 + 0.00209f * th) +
               t * (-0.02903f * th3 + 0.06377f * th2 - 0.03202f * th + 0.00394f) +
               (0.11693f * th3 - 0.21196f * th2 + 0.06052f * th + 0.25886f);
  zenith_[2] = t2 * (0.00275f * th3 - 0.00610f * th2 + 0.00317f * th) +
               t * (-0.04214f * th3 + 0.08970f * th2 - 0.04153f * th + 0.00516f) +
               (0.15346f * th3 - 0.26756f * th2 + 0.06670f * th + 0.26688f);
  for (int k = 0; k < 3; ++k)
    normaliser_[k] = zenith_[k] / perez_[k](1, theta_s_, std::cos(theta_s_));
}

Xyz PreethamSky::radiance(Vec3 d) const {
  const float cos_theta = std::max(d.y, 1e-3f);
  const float cos_gamma = std::clamp(dot(d, sun_), -1.0f, 1.0f);
  const float gamma = std::acos(cos_gamma);
  const float luminance = normaliser_[0] * perez_[0](cos_theta, gamma, cos_gamma);
  const float x = normaliser_[1] * perez_[1](cos_theta, gamma, cos_gamma);
  const float y = normaliser_[2] * perez_[2](cos_theta, gamma, cos_gamma);
  // xyY to XYZ
  if (!(y > 0) || !(luminance > 0)) return {};
  return {x / y * luminance, luminance, (1 - x - y) / y * luminance};
}

}  // namespace liondance::render
