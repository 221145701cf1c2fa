#include "render/bsdf.h"

#include <algorithm>
#include <cmath>

#include "render/bsdf_tables.h"
#include "render/sampler.h"

namespace liondance::render {

namespace {

#include "bsdf_tables.inc"  // generated at build time: kGgxE1, kGgxE2, kSheenE

// A table over (mu, r) in [0,1]^2 with nodes at i / (N - 1), read bilinearly; r = sqrt(alpha)
// (the perceptual roughness) spreads the nodes where the lobes change fastest.
template <int N>
struct Table2D {
  const float (&values)[N * N];
  float lookup(float mu, float alpha) const {
    const float x = std::clamp(mu, 0.0f, 1.0f) * float(N - 1);
    const float y = std::sqrt(std::clamp(alpha, 0.0f, 1.0f)) * float(N - 1);
    const int i = std::min(int(x), N - 2), j = std::min(int(y), N - 2);
    const float tx = x - float(i), ty = y - float(j);
    const auto v = [&](int a, int b) { return values[size_t(b * N + a)]; };
    return (v(i, j) * (1 - tx) + v(i + 1, j) * tx) * (1 - ty) +
           (v(i, j + 1) * (1 - tx) + v(i + 1, j + 1) * tx) * ty;
  }
};

constexpr Table2D<kTableSize> kGgxTable1{kGgxE1}, kGgxTable2{kGgxE2}, kSheenTable{kSheenE};

}  // namespace

namespace ggx {

float albedo(float mu, float alpha, float f0, float f90) {
  return f0 * kGgxTable1.lookup(mu, alpha) + (f90 - f0) * kGgxTable2.lookup(mu, alpha);
}

}  // namespace ggx

namespace sheen {

float albedo(float mu, float alpha) {
  return kSheenTable.lookup(mu, alpha);
}

}  // namespace sheen

Bsdf::Bsdf(const BsdfParams& p) {
  const float metallic = std::clamp(p.metallic, 0.0f, 1.0f);
  const float specular = std::clamp(p.specular, 0.0f, 1.0f);
  diffuse_colour_ = p.base_colour * (1 - metallic);
  dielectric_f0_ = 0.04f * specular;
  dielectric_f90_ = specular;
  f0_ = lerp(RGB(dielectric_f0_), p.base_colour, metallic);
  f90_ = dielectric_f90_ + (1 - dielectric_f90_) * metallic;
  const float roughness = std::clamp(p.roughness, 0.0f, 1.0f);
  alpha_ = std::max(roughness * roughness, kMinAlpha);
  specular_ = f0_.max_component() > 0 || f90_ > 0;
  sheen_colour_ = p.sheen_colour;
  sheen_max_ = std::max(0.0f, sheen_colour_.max_component());
  const float sr = std::clamp(p.sheen_roughness, 0.0f, 1.0f);
  sheen_alpha_ = std::max(sr * sr, kMinSheenAlpha);
}

RGB Bsdf::eval(Vec3 wo, Vec3 wi) const {
  if (wo.z <= 0 || wi.z <= 0) return RGB(0.0f);
  if (!specular_ && sheen_max_ <= 0) return diffuse_colour_ * kInvPi;  // Lambert alone
  // Base layer: GGX with Schlick Fresnel, plus Lambert scaled by what the dielectric
  // specular layer does not reflect (so the two never add up to more than 1).
  const Vec3 h = normalize(wo + wi);
  const float vh = std::max(0.0f, dot(wo, h));
  const float fw = pow5(1 - vh);
  const RGB fresnel = f0_ + (RGB(f90_) - f0_) * fw;
  const float spec = ggx::d(h, alpha_) * ggx::g2(wo, wi, alpha_) / (4 * wo.z * wi.z);
  const float diffuse_scale =
      (1 - ggx::albedo(wo.z, alpha_, dielectric_f0_, dielectric_f90_)) * kInvPi;
  RGB f = fresnel * spec + diffuse_colour_ * diffuse_scale;
  if (sheen_max_ > 0) {
    // KHR_materials_sheen layering: f = f_sheen + base * albedo scaling.
    const float scale = std::min(1 - sheen_max_ * sheen::albedo(wo.z, sheen_alpha_),
                                 1 - sheen_max_ * sheen::albedo(wi.z, sheen_alpha_));
    f = f * scale + sheen_colour_ * (sheen::d(h, sheen_alpha_) * sheen::v(wo, wi, sheen_alpha_));
  }
  return f;
}

Bsdf::LobeWeights Bsdf::lobe_probabilities(Vec3 wo) const {
  // Roughly each lobe's share of the directional albedo at wo.
  const float glossy = specular_ ? ggx::albedo(wo.z, alpha_, f0_.average(), f90_) : 0.0f;
  const float diffuse =
      diffuse_colour_.average() *
      (specular_ ? 1 - ggx::albedo(wo.z, alpha_, dielectric_f0_, dielectric_f90_) : 1.0f);
  float sheen = 0, scale = 1;
  if (sheen_max_ > 0) {
    sheen = sheen_colour_.average() * sheen::albedo(wo.z, sheen_alpha_);
    scale = 1 - sheen_max_ * sheen::albedo(wo.z, sheen_alpha_);
  }
  LobeWeights w{std::max(0.0f, diffuse * scale), std::max(0.0f, glossy * scale),
                std::max(0.0f, sheen)};
  const float total = w.diffuse + w.glossy + w.sheen;
  if (!(total > 0)) return {0, 0, 0};
  return {w.diffuse / total, w.glossy / total, w.sheen / total};
}

float Bsdf::pdf(Vec3 wo, Vec3 wi) const {
  if (wo.z <= 0 || wi.z <= 0) return 0;
  const LobeWeights p = lobe_probabilities(wo);
  float pdf = 0;
  if (p.diffuse > 0) pdf += p.diffuse * wi.z * kInvPi;
  if (p.glossy > 0) {
    const Vec3 h = normalize(wo + wi);
    pdf += p.glossy * ggx::g1(wo, alpha_) * ggx::d(h, alpha_) / (4 * wo.z);
  }
  if (p.sheen > 0) pdf += p.sheen / (2 * kPi);
  return pdf;
}

bool Bsdf::sample(Vec3 wo, float u_lobe, Vec2 u, BsdfSample* out) const {
  if (wo.z <= 0) return false;
  const LobeWeights p = lobe_probabilities(wo);
  if (p.diffuse + p.glossy + p.sheen <= 0) return false;
  Vec3 wi;
  bool glossy = false;
  if (u_lobe < p.diffuse) {
    wi = sample_cosine_hemisphere(u);
  } else if (u_lobe < p.diffuse + p.glossy || p.sheen <= 0) {
    const Vec3 h = ggx::sample_visible_normal(wo, alpha_, u);
    wi = h * (2 * dot(wo, h)) - wo;
    glossy = true;
  } else {
    wi = sample_uniform_hemisphere(u);
  }
  if (wi.z <= 0) return false;
  out->wi = wi;
  out->f = eval(wo, wi);
  out->pdf = pdf(wo, wi);
  out->glossy = glossy;
  return out->pdf > 0;
}

}  // namespace liondance::render
