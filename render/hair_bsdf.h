#pragma once
// The hair scattering model of Chiang, Bitterli, Tappan & Burley 2016, "A Practical and
// Controllable Hair and Fur Model for Production Path Tracing" (as pbrt-v4's HairBxDF and Cycles'
// principled hair): a dielectric cylinder with absorbing interior, split into the lobes R
// (p = 0), TT (p = 1), TRT (p = 2) and a residual for all longer paths, each a product of a
// longitudinal term Mp (d'Eon et al. 2011), an attenuation Ap and an azimuthal term Np (a
// trimmed logistic). docs/render.md, "Curves and hair", has the formulas.
//
// Local frame: x along the fibre's tangent; y and z span the plane across the fibre, z towards
// wo's projection on it, and h in [-1, 1] is where the ray crossed the fibre, measured along y
// in radii (h = sin gamma_o). The model has no normal: eval() returns the scattering function
// S(wo, wi) = f(wo, wi) |cos theta_i| that multiplies incident radiance, so the white furnace
// reads integral of eval over the sphere = 1.

#include "render/math.h"

namespace liondance::render {

// Absorption coefficient of eumelanin and pheomelanin concentrations, per fibre radius (the
// model is a cylinder of radius 1: a chord through it is 2 cos gamma_t long).
RGB hair_sigma_a_from_melanin(float eumelanin, float pheomelanin);
// The absorption that makes a fibre of azimuthal roughness beta_n look `colour` (Chiang et
// al.'s fit); colour is clamped to [1e-4, 1] (white absorbs nothing).
RGB hair_sigma_a_from_colour(RGB colour, float beta_n);
// Its inverse: the colour a fibre of absorption sigma_a shows (the albedo AOV of a hair hit).
RGB hair_colour_from_sigma_a(RGB sigma_a, float beta_n);

namespace hair {
float bessel_i0(float x);
float log_bessel_i0(float x);
// The longitudinal term for variance v; low-roughness stable for v <= 0.1.
float mp(float cos_theta_i, float cos_theta_o, float sin_theta_i, float sin_theta_o, float v);
float trimmed_logistic(float x, float s);  // on [-pi, pi], integrates to 1
float sample_trimmed_logistic(float u, float s);
float fresnel_dielectric(float cos_theta_i, float eta);
}  // namespace hair

struct HairParams {
  float h = 0;  // [-1, 1]
  float eta = 1.55f;
  RGB sigma_a{0.0f};
  float beta_m = 0.3f;  // longitudinal roughness [0, 1]
  float beta_n = 0.3f;  // azimuthal roughness [0, 1]
  float alpha_degrees = 2.0f;
};

struct HairSample {
  Vec3 wi;
  RGB f;  // S(wo, wi): f times |cos theta_i|, what eval() returns
  float pdf = 0;
};

class HairBsdf {
 public:
  static constexpr int kPMax = 3;
  explicit HairBsdf(const HairParams& params);

  // S(wo, wi), and the density sample() draws wi with when `pdf` is given (one pass for both).
  RGB eval(Vec3 wo, Vec3 wi, float* pdf = nullptr) const;
  float pdf(Vec3 wo, Vec3 wi) const;
  // Chooses a lobe with u_lobe (reused, rescaled, for the azimuth), theta_i with u.x and the
  // cone around it with u.y. False when no direction was made.
  bool sample(Vec3 wo, float u_lobe, Vec2 u, HairSample* out) const;

 private:
  struct Attenuation {
    RGB a[kPMax + 1];
  };
  // Terms of wo shared by eval, pdf and sample.
  struct Outgoing {
    float sin_theta_o, cos_theta_o, phi_o, gamma_o, gamma_t;
    Attenuation ap;
    float ap_pdf[kPMax + 1];
    float sin_theta_op[kPMax], cos_theta_op[kPMax];  // theta_o tilted by the cuticle, per lobe
  };
  Outgoing outgoing(Vec3 wo) const;
  void evaluate(const Outgoing& o, Vec3 wi, RGB* f, float* pdf) const;
  float phi(int p, float gamma_o, float gamma_t) const;

  float h_, eta_;
  RGB sigma_a_;
  float v_[kPMax + 1];
  float s_;
  float alpha_;  // radians
};

}  // namespace liondance::render
