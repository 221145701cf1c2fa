// The hair BSDF (Chiang et al. 2016): a white fibre scatters all it receives (white furnace);
// absorption only loses energy; sample() draws directions with the density pdf() reports
// (chi-square over a theta-phi grid, as pbrt and Mitsuba test); pdf() integrates to 1; the
// sampled estimate f / pdf agrees with the quadrature of eval(); the pieces (Mp, the trimmed
// logistic, the colour mapping) integrate and invert as they should.

#include "render/hair_bsdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "tests/render/chi_square.h"

namespace lr = liondance::render;

namespace {

// A direction from the hair frame's coordinates: x = sin theta along the fibre, phi about it.
lr::Vec3 hair_direction(double x, double phi) {
  const double c = std::sqrt(std::max(0.0, 1 - x * x));
  return {float(x), float(c * std::cos(phi)), float(c * std::sin(phi))};
}

// wo at longitudinal angle theta_o, azimuth pi/2 (facing the viewer, as the renderer builds it).
lr::Vec3 outgoing(float theta_o) {
  return {std::sin(theta_o), 0, std::cos(theta_o)};
}

// Midpoint quadrature over the sphere in (x = sin theta, phi), where d omega = dx dphi.
template <typename F>
double integrate_sphere(const F& f, int nx = 256, int nphi = 256) {
  double sum = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nphi; ++j) {
      const double x = -1 + 2 * (i + 0.5) / nx;
      const double phi = -M_PI + 2 * M_PI * (j + 0.5) / nphi;
      sum += f(hair_direction(x, phi));
    }
  return sum * (2.0 / nx) * (2 * M_PI / nphi);
}

lr::HairParams params(float beta_m, float beta_n, float h, lr::RGB sigma_a = lr::RGB(0.0f)) {
  lr::HairParams p;
  p.beta_m = beta_m;
  p.beta_n = beta_n;
  p.h = h;
  p.sigma_a = sigma_a;
  p.alpha_degrees = 2;
  return p;
}

float uniform(std::mt19937& rng) {
  return float(rng() >> 8) * 0x1p-24f;
}

std::string label(float bm, float bn, float h, float theta_o) {
  return "beta_m " + std::to_string(bm) + " beta_n " + std::to_string(bn) + " h " +
         std::to_string(h) + " theta_o " + std::to_string(theta_o);
}

TEST(HairBsdf, WhiteFurnaceScattersEverything) {
  // sigma_a = 0: the lobes' attenuations sum to 1 and each Mp, Np integrates to 1.
  for (float bm : {0.1f, 0.3f, 0.7f})
    for (float bn : {0.2f, 0.5f, 0.9f})
      for (float h : {-0.8f, 0.0f, 0.5f})
        for (float theta_o : {0.0f, 0.6f}) {
          const lr::HairBsdf hair(params(bm, bn, h));
          const lr::Vec3 wo = outgoing(theta_o);
          const double e = integrate_sphere([&](lr::Vec3 wi) { return hair.eval(wo, wi).g; });
          EXPECT_NEAR(e, 1.0, 2e-3) << label(bm, bn, h, theta_o);
        }
}

TEST(HairBsdf, AbsorptionOnlyLosesEnergy) {
  const lr::RGB sigma_a(0.3f, 1.0f, 3.0f);
  for (float bm : {0.2f, 0.6f})
    for (float h : {-0.5f, 0.3f}) {
      const lr::HairBsdf hair(params(bm, 0.4f, h, sigma_a));
      const lr::Vec3 wo = outgoing(0.3f);
      double r = 0, g = 0, b = 0;
      integrate_sphere([&](lr::Vec3 wi) {
        const lr::RGB f = hair.eval(wo, wi);
        r += f.r, g += f.g, b += f.b;
        return 0.0;
      });
      const double cell = (2.0 / 256) * (2 * M_PI / 256);
      r *= cell, g *= cell, b *= cell;
      EXPECT_LT(r, 1.0);
      EXPECT_LT(g, r) << "more absorption, less energy";
      EXPECT_LT(b, g);
      EXPECT_GT(b, 0.02) << "R reflects off the cuticle whatever is absorbed inside";
    }
}

TEST(HairBsdf, PdfIntegratesToOne) {
  for (float bm : {0.15f, 0.4f, 0.8f})
    for (float h : {-0.7f, 0.2f}) {
      const lr::HairBsdf hair(params(bm, 0.3f, h, lr::RGB(0.5f, 1.0f, 2.0f)));
      const lr::Vec3 wo = outgoing(-0.4f);
      EXPECT_NEAR(integrate_sphere([&](lr::Vec3 wi) { return hair.pdf(wo, wi); }), 1.0, 2e-3)
          << label(bm, 0.3f, h, -0.4f);
    }
}

// Pearson's chi-square between sample() and pdf() over 20 x 40 equal-area cells in (x, phi).
double chi_square_p_value(const lr::HairBsdf& hair, lr::Vec3 wo, int samples, uint32_t seed) {
  constexpr int kX = 20, kPhi = 40, kSub = 12;
  std::vector<double> observed(kX * kPhi, 0), expected(kX * kPhi, 0);
  std::mt19937 rng(seed);
  for (int i = 0; i < samples; ++i) {
    lr::HairSample s;
    const float u_lobe = uniform(rng);
    const lr::Vec2 u{uniform(rng), uniform(rng)};
    if (!hair.sample(wo, u_lobe, u, &s)) continue;
    const double x = std::clamp(double(s.wi.x), -1.0, 1.0);
    const double phi = std::atan2(double(s.wi.z), double(s.wi.y));
    const int xi = std::min(int((x + 1) / 2 * kX), kX - 1);
    const int pi = std::min(int((phi + M_PI) / (2 * M_PI) * kPhi), kPhi - 1);
    observed[size_t(xi * kPhi + pi)] += 1;
  }
  for (int xi = 0; xi < kX; ++xi)
    for (int pi = 0; pi < kPhi; ++pi) {
      double sum = 0;
      for (int a = 0; a < kSub; ++a)
        for (int b = 0; b < kSub; ++b) {
          const double x = -1 + 2 * (xi + (a + 0.5) / kSub) / kX;
          const double phi = -M_PI + 2 * M_PI * (pi + (b + 0.5) / kSub) / kPhi;
          sum += hair.pdf(wo, hair_direction(x, phi));
        }
      expected[size_t(xi * kPhi + pi)] =
          sum / (kSub * kSub) * (2.0 / kX) * (2 * M_PI / kPhi) * samples;
    }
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
  return lr::testing::gamma_q(0.5 * dof, 0.5 * chi2);
}

TEST(HairBsdf, SamplingMatchesPdfChiSquare) {
  uint32_t seed = 1;
  for (float bm : {0.25f, 0.5f, 0.9f})
    for (float bn : {0.3f, 0.8f})
      for (float h : {-0.6f, 0.4f}) {
        const lr::HairBsdf hair(params(bm, bn, h, lr::RGB(0.4f)));
        const float theta_o = 0.5f;
        EXPECT_GT(chi_square_p_value(hair, outgoing(theta_o), 200000, seed++), 0.01)
            << label(bm, bn, h, theta_o);
      }
}

TEST(HairBsdf, SampledEstimateAgreesWithQuadrature) {
  // E[f / pdf] over sample() is the integral of eval: the sample's value and density agree with
  // eval() and pdf(), with and without absorption.
  std::mt19937 rng(7);
  for (const lr::RGB& sigma_a : {lr::RGB(0.0f), lr::RGB(0.2f, 0.8f, 2.0f)})
    for (float bm : {0.2f, 0.6f}) {
      const lr::HairBsdf hair(params(bm, 0.5f, 0.3f, sigma_a));
      const lr::Vec3 wo = outgoing(0.2f);
      const double reference = integrate_sphere([&](lr::Vec3 wi) { return hair.eval(wo, wi).g; });
      double sum = 0;
      const int n = 200000;
      for (int i = 0; i < n; ++i) {
        lr::HairSample s;
        const float u_lobe = uniform(rng);
        if (!hair.sample(wo, u_lobe, {uniform(rng), uniform(rng)}, &s)) continue;
        const lr::RGB f = hair.eval(wo, s.wi);
        EXPECT_NEAR(s.f.g, f.g, 1e-6f * std::max(1.0f, f.g));
        EXPECT_NEAR(s.pdf, hair.pdf(wo, s.wi), 1e-6f * std::max(1.0f, s.pdf));
        sum += s.f.g / s.pdf;
      }
      EXPECT_NEAR(sum / n, reference, 5e-3) << "beta_m " << bm;
    }
}

TEST(HairBsdf, LongitudinalTermIntegratesToOneInBothForms) {
  // Mp is a density over theta_i with measure cos theta_i d theta_i, below and above the v = 0.1
  // switch to the log form; the two forms meet there.
  for (float v : {0.005f, 0.05f, 0.09f, 0.2f, 0.8f})
    for (float theta_o : {-0.7f, 0.0f, 0.4f}) {
      double sum = 0;
      const int n = 20000;
      for (int i = 0; i < n; ++i) {
        const double theta_i = -M_PI / 2 + M_PI * (i + 0.5) / n;
        sum += lr::hair::mp(float(std::cos(theta_i)), std::cos(theta_o), float(std::sin(theta_i)),
                            std::sin(theta_o), v) *
               std::cos(theta_i);
      }
      EXPECT_NEAR(sum * M_PI / n, 1.0, 2e-3) << "v " << v << " theta_o " << theta_o;
    }
  const float c = 0.9f, s = 0.3f;
  EXPECT_NEAR(lr::hair::mp(c, c, -s, s, 0.1f), lr::hair::mp(c, c, -s, s, 0.10001f),
              1e-3f * lr::hair::mp(c, c, -s, s, 0.1f));
}

TEST(HairBsdf, TrimmedLogisticIntegratesToOneAndSamplesItsCdf) {
  for (float s : {0.01f, 0.2f, 1.5f}) {
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i)
      sum += lr::hair::trimmed_logistic(float(-M_PI + 2 * M_PI * (i + 0.5) / n), s);
    EXPECT_NEAR(sum * 2 * M_PI / n, 1.0, 1e-3) << "s " << s;
    EXPECT_NEAR(lr::hair::sample_trimmed_logistic(0.5f, s), 0.0f, 1e-5f);
    EXPECT_LT(lr::hair::sample_trimmed_logistic(0.25f, s), 0.0f);
    EXPECT_GE(lr::hair::sample_trimmed_logistic(0.0f, s), -lr::kPi);
    EXPECT_LE(lr::hair::sample_trimmed_logistic(0.999999f, s), lr::kPi);
  }
}

TEST(HairBsdf, BesselSeriesMeetsItsAsymptote) {
  EXPECT_FLOAT_EQ(lr::hair::bessel_i0(0), 1.0f);
  EXPECT_NEAR(lr::hair::bessel_i0(1), 1.2660659f, 1e-6f);
  EXPECT_NEAR(lr::hair::bessel_i0(10), 2815.7166f, 0.01f);
  EXPECT_NEAR(lr::hair::log_bessel_i0(12.0f), lr::hair::log_bessel_i0(12.0001f), 1e-3f);
  EXPECT_NEAR(lr::hair::log_bessel_i0(50), std::log(2.93255378e20), 1e-4);
}

TEST(HairAbsorption, ColourMappingInvertsAndMelaninDarkens) {
  for (float bn : {0.1f, 0.5f, 0.9f}) {
    const lr::RGB c(0.8f, 0.4f, 0.1f);
    const lr::RGB back = lr::hair_colour_from_sigma_a(lr::hair_sigma_a_from_colour(c, bn), bn);
    EXPECT_NEAR(back.r, c.r, 1e-4f);
    EXPECT_NEAR(back.g, c.g, 1e-4f);
    EXPECT_NEAR(back.b, c.b, 1e-4f);
  }
  const lr::RGB white = lr::hair_sigma_a_from_colour(lr::RGB(1.0f), 0.3f);
  EXPECT_EQ(white.r + white.g + white.b, 0.0f);
  const lr::RGB none = lr::hair_sigma_a_from_melanin(0, 0);
  EXPECT_EQ(none.r + none.g + none.b, 0.0f);
  const lr::RGB brown = lr::hair_sigma_a_from_melanin(1.3f, 0);
  EXPECT_LT(brown.r, brown.b) << "eumelanin absorbs blue most: brown";
  const lr::RGB red = lr::hair_sigma_a_from_melanin(0, 1);
  EXPECT_NEAR(red.r, 0.187f, 1e-6f);
}

}  // namespace
