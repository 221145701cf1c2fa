// The BSDF: energy (sampled albedo <= 1), and chi-square tests that importance sampling draws
// directions with the density pdf() reports (as Mitsuba's tests do), for each lobe alone and
// combined; the densities integrate to the fraction of samples that succeed (<= 1).

#include "render/bsdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "tests/render/chi_square.h"

namespace lr = liondance::render;

namespace {

lr::Vec3 spherical(double theta, double phi) {
  return {float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
          float(std::cos(theta))};
}

float uniform(std::mt19937& rng) {
  return float(rng() >> 8) * 0x1p-24f;  // [0, 1)
}

struct ChiSquare {
  double p_value;
  double integrated_pdf;    // over the sphere
  double success_fraction;  // samples that produced a direction
};

// Bins theta in [0, pi] x phi in [0, 2 pi); expected counts integrate pdf numerically.
ChiSquare chi_square(const std::function<bool(lr::Vec2, float, lr::Vec3*)>& sample,
                     const std::function<float(lr::Vec3)>& pdf, int samples, uint32_t seed) {
  constexpr int kTheta = 20, kPhi = 40, kSub = 16;
  std::vector<double> observed(kTheta * kPhi, 0), expected(kTheta * kPhi, 0);
  std::mt19937 rng(seed);
  int successes = 0;
  for (int i = 0; i < samples; ++i) {
    lr::Vec3 w;
    const float u_lobe = uniform(rng);
    const lr::Vec2 u{uniform(rng), uniform(rng)};
    if (!sample(u, u_lobe, &w)) continue;
    ++successes;
    const double theta = std::acos(std::clamp(double(w.z), -1.0, 1.0));
    double phi = std::atan2(double(w.y), double(w.x));
    if (phi < 0) phi += 2 * M_PI;
    const int ti = std::min(int(theta / M_PI * kTheta), kTheta - 1);
    const int pi = std::min(int(phi / (2 * M_PI) * kPhi), kPhi - 1);
    observed[size_t(ti * kPhi + pi)] += 1;
  }
  double integral = 0;
  for (int ti = 0; ti < kTheta; ++ti)
    for (int pi = 0; pi < kPhi; ++pi) {
      const double t0 = M_PI * ti / kTheta, t1 = M_PI * (ti + 1) / kTheta;
      const double p0 = 2 * M_PI * pi / kPhi, p1 = 2 * M_PI * (pi + 1) / kPhi;
      // Midpoint rule on kSub x kSub sub-cells (never evaluates on the horizon itself).
      double sum = 0;
      for (int a = 0; a < kSub; ++a)
        for (int b = 0; b < kSub; ++b) {
          const double t = t0 + (t1 - t0) * (a + 0.5) / kSub;
          const double p = p0 + (p1 - p0) * (b + 0.5) / kSub;
          sum += pdf(spherical(t, p)) * std::sin(t);
        }
      const double cell = sum * (t1 - t0) / kSub * (p1 - p0) / kSub;
      expected[size_t(ti * kPhi + pi)] = cell * samples;
      integral += cell;
    }
  // Pool the bins expecting fewer than 5 samples, then Pearson's statistic.
  double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
  int dof = -1;
  for (size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] < 5) {
      pooled_obs += observed[i];
      pooled_exp += expected[i];
      continue;
    }
    chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++dof;
  }
  if (pooled_exp > 0) {
    chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
    ++dof;
  }
  return {lr::testing::gamma_q(0.5 * dof, 0.5 * chi2), integral, double(successes) / samples};
}

void expect_sampling_matches_pdf(const lr::BsdfParams& params, float theta_o, const char* what) {
  const lr::Bsdf bsdf(params);
  const lr::Vec3 wo = spherical(theta_o, 0.3);
  const ChiSquare r = chi_square(
      [&](lr::Vec2 u, float u_lobe, lr::Vec3* w) {
        lr::BsdfSample s;
        if (!bsdf.sample(wo, u_lobe, u, &s)) return false;
        EXPECT_NEAR(s.pdf, bsdf.pdf(wo, s.wi), 1e-3f * s.pdf);
        *w = s.wi;
        return true;
      },
      [&](lr::Vec3 wi) { return bsdf.pdf(wo, wi); }, 200000, 1234);
  EXPECT_GT(r.p_value, 0.01) << what << " theta_o " << theta_o;
  EXPECT_NEAR(r.integrated_pdf, r.success_fraction, 0.01) << what << " theta_o " << theta_o;
  EXPECT_LE(r.integrated_pdf, 1.005) << what;
}

lr::BsdfParams lambert() {
  lr::BsdfParams p;
  p.base_colour = lr::RGB(1.0f);
  p.specular = 0;
  return p;
}

lr::BsdfParams metal(float roughness) {
  lr::BsdfParams p;
  p.base_colour = lr::RGB(1.0f);
  p.metallic = 1;
  p.roughness = roughness;
  return p;
}

lr::BsdfParams sheen(float roughness) {
  lr::BsdfParams p;
  p.base_colour = lr::RGB(0.0f);
  p.specular = 0;
  p.sheen_colour = lr::RGB(1.0f);
  p.sheen_roughness = roughness;
  return p;
}

TEST(BsdfChiSquare, Lambert) {
  for (float t : {0.2f, 1.2f})
    expect_sampling_matches_pdf(lambert(), t, "lambert");
  // The cosine density integrates to exactly 1.
  const lr::Bsdf b(lambert());
  EXPECT_NEAR(b.pdf({0, 0, 1}, {0, 0, 1}), 1 / lr::kPi, 1e-6);
}

TEST(BsdfChiSquare, GgxAtSeveralRoughnesses) {
  for (float roughness : {0.3f, 0.6f, 1.0f})
    for (float t : {0.25f, 1.0f, 1.4f})
      expect_sampling_matches_pdf(metal(roughness), t, "ggx");
}

TEST(BsdfChiSquare, Sheen) {
  for (float roughness : {0.3f, 1.0f})
    for (float t : {0.3f, 1.3f})
      expect_sampling_matches_pdf(sheen(roughness), t, "sheen");
}

TEST(BsdfChiSquare, AllLobesCombined) {
  lr::BsdfParams p;
  p.base_colour = {0.7f, 0.5f, 0.3f};
  p.metallic = 0.3f;
  p.roughness = 0.5f;
  p.sheen_colour = lr::RGB(0.5f);
  p.sheen_roughness = 0.5f;
  for (float t : {0.4f, 1.2f})
    expect_sampling_matches_pdf(p, t, "combined");
}

// Directional albedo by importance sampling: mean of f cos / pdf.
double sampled_albedo(const lr::Bsdf& bsdf, float theta_o, int n) {
  const lr::Vec3 wo = spherical(theta_o, 0);
  std::mt19937 rng(99);
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    lr::BsdfSample s;
    const float u_lobe = uniform(rng);
    const lr::Vec2 u{uniform(rng), uniform(rng)};
    if (bsdf.sample(wo, u_lobe, u, &s)) sum += s.f.average() * s.wi.z / s.pdf;
  }
  return sum / n;
}

TEST(BsdfEnergy, AlbedoNeverExceedsOneAcrossAnglesAndRoughness) {
  for (float roughness : {0.05f, 0.2f, 0.5f, 0.8f, 1.0f})
    for (float metallic : {0.0f, 1.0f})
      for (float sheen_colour : {0.0f, 1.0f}) {
        lr::BsdfParams p;
        p.base_colour = lr::RGB(1.0f);
        p.metallic = metallic;
        p.roughness = roughness;
        p.sheen_colour = lr::RGB(sheen_colour);
        p.sheen_roughness = roughness;
        const lr::Bsdf bsdf(p);
        for (float t : {0.0f, 0.5f, 1.0f, 1.3f, 1.5f}) {
          const double a = sampled_albedo(bsdf, t, 20000);
          EXPECT_LE(a, 1.01) << "roughness " << roughness << " metallic " << metallic << " sheen "
                             << sheen_colour << " theta " << t;
          EXPECT_GT(a, 0.3) << "roughness " << roughness << " theta " << t;
        }
      }
}

TEST(BsdfEnergy, WhiteLambertReflectsEverything) {
  const lr::Bsdf bsdf(lambert());
  for (float t : {0.0f, 0.7f, 1.4f})
    EXPECT_NEAR(sampled_albedo(bsdf, t, 20000), 1.0, 1e-3);
}

TEST(BsdfEnergy, DielectricSpecularPlusDiffuseIsNearlyWhite) {
  // Base colour 1, specular on: the diffuse takes what the GGX layer leaves, so the sum is 1
  // up to the layer's own multiple-scattering loss.
  lr::BsdfParams p;
  p.base_colour = lr::RGB(1.0f);
  p.roughness = 0.5f;
  const lr::Bsdf bsdf(p);
  for (float t : {0.0f, 0.8f, 1.4f}) {
    const double a = sampled_albedo(bsdf, t, 40000);
    EXPECT_LE(a, 1.01);
    EXPECT_GT(a, 0.97);
  }
}

TEST(Ggx, TabulatedAlbedoMatchesSampling) {
  for (float alpha : {0.1f, 0.5f, 1.0f})
    for (float mu : {0.2f, 0.6f, 1.0f}) {
      lr::BsdfParams p = metal(std::sqrt(alpha));
      const double sampled = sampled_albedo(lr::Bsdf(p), std::acos(mu), 40000);
      EXPECT_NEAR(lr::ggx::albedo(mu, alpha, 1, 1), sampled, 0.01) << alpha << " " << mu;
    }
}

TEST(Ggx, VisibleNormalDensityIntegratesToOne) {
  // The VNDF D_wo(h) = G1(wo) max(0, wo.h) D(h) / wo.z is a density over h.
  for (float alpha : {0.2f, 0.7f}) {
    const lr::Vec3 wo = spherical(1.0, 0);
    double sum = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 2 * n; ++j) {
        const double t = (i + 0.5) * (M_PI / 2) / n, p = (j + 0.5) * 2 * M_PI / (2 * n);
        const lr::Vec3 h = spherical(t, p);
        sum += lr::ggx::g1(wo, alpha) * std::max(0.0f, lr::dot(wo, h)) * lr::ggx::d(h, alpha) /
               wo.z * std::sin(t) * (M_PI / 2 / n) * (2 * M_PI / (2 * n));
      }
    EXPECT_NEAR(sum, 1.0, 5e-3) << alpha;
  }
}

}  // namespace
