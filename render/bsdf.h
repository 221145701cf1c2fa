#pragma once
// The surface scattering model: glTF metallic-roughness (Lambert diffuse + GGX specular with
// Smith height-correlated shadowing, Schlick Fresnel, visible-normal sampling after Heitz 2018)
// under a KHR_materials_sheen layer (Charlie sheen, Estevez & Kulla 2017). docs/render.md has
// the formulas. Directions are in the local shading frame (z = normal), pointing away from the
// surface; the BSDF reflects only (wo.z > 0 and wi.z > 0).

#include "render/math.h"

namespace liondance::render {

// Sampling helpers, exposed for tests.
Vec2 sample_concentric_disc(Vec2 u);
Vec3 sample_cosine_hemisphere(Vec2 u);            // pdf cos(theta) / pi
Vec3 sample_uniform_hemisphere(Vec2 u);           // pdf 1 / (2 pi)
Vec3 sample_uniform_cone(Vec2 u, float cos_max);  // about +z, pdf 1 / (2 pi (1 - cos_max))

namespace ggx {
float d(Vec3 h, float alpha);
float lambda(Vec3 w, float alpha);
float g1(Vec3 w, float alpha);
float g2(Vec3 wo, Vec3 wi, float alpha);  // height-correlated Smith
Vec3 sample_visible_normal(Vec3 wo, float alpha, Vec2 u);
// Directional albedo of the GGX lobe for Schlick Fresnel F0 + (F90 - F0)(1 - cos)^5, from tables
// integrated numerically at build time (render/bsdf_tables.h): f0 * E1(mu, alpha) + (f90 - f0)
// * E2(mu, alpha).
float albedo(float mu, float alpha, float f0, float f90);
}  // namespace ggx

namespace sheen {
float d(Vec3 h, float alpha);
float v(Vec3 wo, Vec3 wi, float alpha);  // Estevez-Kulla visibility (as glTF's sample viewer)
float albedo(float mu, float alpha);     // directional albedo of d * v, tabulated
}  // namespace sheen

// The BSDF's parameters after textures have been applied.
struct BsdfParams {
  RGB base_colour{0.8f};
  float metallic = 0;
  float roughness = 0.5f;
  float specular = 1;
  RGB sheen_colour{0.0f};
  float sheen_roughness = 0;
};

struct BsdfSample {
  Vec3 wi;
  RGB f;                // BSDF value (without the cosine)
  float pdf = 0;        // solid-angle density of wi, all lobes combined
  bool glossy = false;  // the GGX lobe was chosen (else diffuse or sheen)
};

class Bsdf {
 public:
  explicit Bsdf(const BsdfParams& params);

  RGB eval(Vec3 wo, Vec3 wi) const;
  float pdf(Vec3 wo, Vec3 wi) const;
  // Chooses a lobe with u_lobe, then a direction with u. False when no direction was made.
  bool sample(Vec3 wo, float u_lobe, Vec2 u, BsdfSample* out) const;

  float alpha() const { return alpha_; }

 private:
  struct LobeWeights {
    float diffuse, glossy, sheen;
  };
  LobeWeights lobe_probabilities(Vec3 wo) const;

  RGB diffuse_colour_;  // (1 - metallic) * base colour
  RGB f0_;
  float f90_;
  float dielectric_f0_, dielectric_f90_;
  float alpha_;
  RGB sheen_colour_;
  float sheen_alpha_;
  bool specular_ = true;  // false when f0 and f90 are 0: the GGX layer adds nothing
  float sheen_max_;
};

}  // namespace liondance::render
