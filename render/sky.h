#pragma once
// A physical clear sky: Preetham, Shirley & Smits 1999, "A Practical Analytic Model for
// Daylight". Luminance Y and chromaticity x, y each follow Perez et al.'s all-weather
// distribution F(theta, gamma) = (1 + A e^(B / cos theta)) (1 + C e^(D gamma) + E cos^2 gamma),
// with coefficients linear in the turbidity T, scaled so that the zenith takes the paper's
// fitted zenith values: Y(theta, gamma) = Y_z F(theta, gamma) / F(0, theta_s).
// theta is a direction's angle from the zenith, gamma its angle to the sun, theta_s the sun's
// zenith angle. docs/render.md, "Physical sky", has the coefficients.

#include "render/math.h"

namespace liondance::render {

struct Xyz {
  float x = 0, y = 0, z = 0;  // CIE XYZ; Y in kcd/m^2
};

class PreethamSky {
 public:
  // `sun` points towards the sun (Y up, need not be normalised). The sun's zenith angle is
  // clamped to 89 degrees: the fit has no twilight. Turbidity must be in [1.7, 10] (checked by
  // the caller).
  PreethamSky(Vec3 sun, float turbidity);

  // XYZ of the sky looking along the unit direction d (d.y >= 0; d.y is clamped to 1e-3 above
  // the horizon).
  Xyz radiance(Vec3 d) const;
  // The paper's zenith luminance Y_z (kcd/m^2) and chromaticity.
  float zenith_luminance() const { return zenith_[0]; }
  Vec2 zenith_chromaticity() const { return {zenith_[1], zenith_[2]}; }
  Vec3 sun_direction() const { return sun_; }

 private:
  struct Perez {
    float a, b, c, d, e;
    float operator()(float cos_theta, float gamma, float cos_gamma) const;
  };
  Vec3 sun_;
  float theta_s_;
  Perez perez_[3];       // Y, x, y
  float zenith_[3];      // Y_z, x_z, y_z
  float normaliser_[3];  // zenith value / F(0, theta_s)
};

}  // namespace liondance::render
