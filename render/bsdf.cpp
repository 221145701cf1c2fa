#include "render/bsdf.h"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <array>
#include <cmath>

#include "render/flush_denormals.h"
#include "render/sampler.h"

namespace liondance::render {

namespace {

constexpr float kMinAlpha = 2e-3f;
// Sheen narrower than this (sheen roughness 0.1) is too peaked to integrate reliably.
constexpr float kMinSheenAlpha = 1e-2f;

float pow5(float x) {
  const float x2 = x * x;
  return x2 * x2 * x;
}

// A table over (mu, r) in [0,1]^2 with nodes at i / (N - 1), read bilinearly; r = sqrt(alpha)
// (the perceptual roughness) spreads the nodes where the lobes change fastest.
template <int N>
struct Table2D {
  std::array<float, N * N> values{};
  float& at(int i, int j) { return values[size_t(j * N + i)]; }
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

constexpr int kTableSize = 32;
constexpr int kTableSamples = 1024;
constexpr int kSheenTableSamples = 4096;

Vec3 direction_from_mu(float mu) {
  mu = std::max(mu, 1e-3f);
  return {std::sqrt(std::max(0.0f, 1 - mu * mu)), 0, mu};
}

// 2D points of a (0,2)-sequence for the tables' quadrature (Sobol dimensions 0 and 1).
Vec2 quadrature_point(int k) {
  return {sobol::to_unit_float(sobol::sample(uint32_t(k), 0)),
          sobol::to_unit_float(sobol::sample(uint32_t(k), 1))};
}

template <class Row>
void parallel_rows(const Row& row) {
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(0, kTableSize, [&](int j) {
      ScopedFlushDenormals ftz;  // as in a render tile, whichever thread computes the row
      row(j);
    });
  });
}

struct GgxTables {
  Table2D<kTableSize> e1, e2;  // integral of D G2 / (4 mu_o mu_i) mu_i, weighted by 1 and (1-vh)^5
  GgxTables() {
    // Rows in parallel (a farm task's first frame waits for these); each entry's sum runs in
    // a fixed order, so the tables are the same whatever the thread count. Isolated: this runs
    // inside a static's initialisation, and a thread waiting here must not pick up other work
    // that asks for the tables again.
    parallel_rows([&](int j) {
      const float r = float(j) / float(kTableSize - 1);
      const float alpha = std::max(r * r, kMinAlpha);
      for (int i = 0; i < kTableSize; ++i) {
        const Vec3 wo = direction_from_mu(float(i) / float(kTableSize - 1));
        double s1 = 0, s2 = 0;
        for (int k = 0; k < kTableSamples; ++k) {
          // VNDF sampling: the estimator of the F = 1 albedo is G2 / G1(wo).
          const Vec3 h = ggx::sample_visible_normal(wo, alpha, quadrature_point(k));
          const float vh = dot(wo, h);
          const Vec3 wi = h * (2 * vh) - wo;
          if (wi.z <= 0) continue;
          const float w = ggx::g2(wo, wi, alpha) / ggx::g1(wo, alpha);
          s1 += w;
          s2 += w * pow5(1 - std::max(0.0f, vh));
        }
        e1.at(i, j) = float(s1 / kTableSamples);
        e2.at(i, j) = float(s2 / kTableSamples);
      }
    });
  }
};

struct SheenTable {
  Table2D<kTableSize> e;  // integral of D V mu_i over the hemisphere
  SheenTable() {
    parallel_rows([&](int j) {  // as GgxTables
      const float r = float(j) / float(kTableSize - 1);
      const float alpha = std::max(r * r, kMinSheenAlpha);
      for (int i = 0; i < kTableSize; ++i) {
        const Vec3 wo = direction_from_mu(float(i) / float(kTableSize - 1));
        double s = 0;
        for (int k = 0; k < kSheenTableSamples; ++k) {
          const Vec3 wi = sample_uniform_hemisphere(quadrature_point(k));
          const Vec3 h = normalize(wo + wi);
          s += sheen::d(h, alpha) * sheen::v(wo, wi, alpha) * wi.z * (2 * kPi);
        }
        e.at(i, j) = float(std::min(1.0, s / kSheenTableSamples));
      }
    });
  }
};

const GgxTables& ggx_tables() {
  static const GgxTables tables;
  return tables;
}

const SheenTable& sheen_table() {
  static const SheenTable table;
  return table;
}

}  // namespace

void prepare_bsdf_tables() {
  (void)ggx_tables();
  (void)sheen_table();
}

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

float albedo(float mu, float alpha, float f0, float f90) {
  const GgxTables& t = ggx_tables();
  return f0 * t.e1.lookup(mu, alpha) + (f90 - f0) * t.e2.lookup(mu, alpha);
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

float albedo(float mu, float alpha) {
  return sheen_table().e.lookup(mu, alpha);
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
