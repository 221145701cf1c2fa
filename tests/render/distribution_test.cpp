#include "render/distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/environment.h"

namespace lr = liondance::render;

namespace {

TEST(Distribution1D, PicksBinsInProportionAndSkipsEmptyOnes) {
  const lr::Distribution1D d({1, 0, 3});
  EXPECT_FLOAT_EQ(d.discrete_probability(0), 0.25f);
  EXPECT_FLOAT_EQ(d.discrete_probability(1), 0);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 1000; ++i) {
    float p = 0;
    ++counts[d.sample_discrete((float(i) + 0.5f) / 1000, &p)];
  }
  EXPECT_EQ(counts[0], 250);
  EXPECT_EQ(counts[1], 0);
  EXPECT_EQ(counts[2], 750);
  float pdf = 0;
  const float x = d.sample_continuous(0.1f, &pdf);
  EXPECT_FLOAT_EQ(pdf, 0.75f);  // 0.25 probability over a bin a third wide
  EXPECT_FLOAT_EQ(d.pdf(x), pdf);
}

TEST(Distribution1D, AllZeroWeightsFallBackToUniform) {
  const lr::Distribution1D d({0, 0});
  EXPECT_FLOAT_EQ(d.pdf(0.7f), 1.0f);
}

TEST(Distribution1D, WeightsBeyondAFloatGiveFiniteProbabilities) {
  // Light powers (radiance * area * 2 pi) of bright, large emitters overflow a float
  const lr::Distribution1D bright({1e300, 1});
  EXPECT_FLOAT_EQ(bright.discrete_probability(0), 1.0f);
  float p = 0;
  EXPECT_EQ(bright.sample_discrete(0.5f, &p), 0u);
  EXPECT_FLOAT_EQ(p, 1.0f);
  // Even where their sum overflows a double
  const lr::Distribution1D both({1e308, 1e308, 0});
  EXPECT_FLOAT_EQ(both.discrete_probability(0), 0.5f);
  EXPECT_FLOAT_EQ(both.discrete_probability(1), 0.5f);
  EXPECT_TRUE(std::isfinite(both.pdf(0.1f)));
}

TEST(Distribution2D, DensityIntegratesToOneAndMatchesSamples) {
  std::vector<float> w(8 * 4);
  std::mt19937 rng(5);
  for (float& v : w)
    v = float(rng() % 7);
  const lr::Distribution2D d(w, 8, 4);
  double integral = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 80; ++x)
      integral += d.pdf({(float(x) + 0.5f) / 80, (float(y) + 0.5f) / 40}) / (80.0 * 40.0);
  EXPECT_NEAR(integral, 1.0, 1e-5);
  for (int i = 0; i < 100; ++i) {
    float pdf = 0;
    const lr::Vec2 p = d.sample({float(rng() % 1000) / 1000, float(rng() % 1000) / 1000}, &pdf);
    EXPECT_GT(pdf, 0);
    EXPECT_FLOAT_EQ(d.pdf(p), pdf);
    EXPECT_GT(w[size_t(int(p.y * 4) * 8 + int(p.x * 8))], 0);
  }
}

// Integrates an environment's solid-angle pdf over the sphere.
double integrate_pdf(const lr::EnvironmentLight& env) {
  const int nt = 400, np = 800;
  double sum = 0;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const double t = (i + 0.5) * M_PI / nt, p = (j + 0.5) * 2 * M_PI / np;
      const lr::Vec3 d{float(std::sin(t) * std::cos(p)), float(std::cos(t)),
                       float(std::sin(t) * std::sin(p))};
      sum += env.pdf(d) * std::sin(t) * (M_PI / nt) * (2 * M_PI / np);
    }
  return sum;
}

TEST(EnvironmentSampling, ImageDensityIntegratesToOneAndSamplesAgreeWithIt) {
  lr::Environment e;
  e.type = lr::Environment::Type::kImage;
  e.image_width = 16;
  e.image_height = 8;
  e.image_rgb.assign(16 * 8 * 3, 0.1f);
  for (int c = 0; c < 3; ++c)
    e.image_rgb[size_t((2 * 16 + 5) * 3 + c)] = 50;
  e.rotation = lr::Mat4::rotate({0, 1, 0}, 0.7f);
  const lr::EnvironmentLight env(e, lr::Sun{});
  EXPECT_NEAR(integrate_pdf(env), 1.0, 2e-3);
  std::mt19937 rng(1);
  int bright = 0;
  for (int i = 0; i < 1000; ++i) {
    float pdf = 0;
    const lr::Vec3 d = env.sample({float(rng() % 4096) / 4096, float(rng() % 4096) / 4096}, &pdf);
    EXPECT_NEAR(env.pdf(d), pdf, 1e-3f * pdf);
    bright += env.radiance(d).r > 1;
  }
  EXPECT_GT(bright, 500);  // the one bright texel holds most of the power
}

TEST(EnvironmentSampling, SkyDensityIntegratesToOne) {
  lr::Environment e;
  e.type = lr::Environment::Type::kSky;
  e.sky_glow = lr::RGB(5.0f);
  lr::Sun sun;
  sun.enabled = true;
  sun.direction = {0.3f, 0.5f, 0.2f};
  sun.irradiance = lr::RGB(1.0f);
  const lr::EnvironmentLight env(e, sun);
  EXPECT_NEAR(integrate_pdf(env), 1.0, 2e-3);
  // The glow is brightest towards the sun, the zenith bluer than the horizon.
  EXPECT_GT(env.radiance(lr::normalize(sun.direction)).r, env.radiance({0, 1, 0}).r);
  EXPECT_GT(env.radiance({0, 1, 0}).b / env.radiance({0, 1, 0}).r,
            env.radiance({1, 0.01f, 0}).b / env.radiance({1, 0.01f, 0}).r);
}

TEST(EnvironmentSampling, LatLongMappingRoundTrips) {
  for (float u : {0.1f, 0.5f, 0.9f})
    for (float v : {0.2f, 0.5f, 0.8f}) {
      const lr::Vec2 back = lr::direction_to_latlong(lr::latlong_to_direction({u, v}));
      EXPECT_NEAR(back.x, u, 1e-5);
      EXPECT_NEAR(back.y, v, 1e-5);
    }
  // Straight up is v = 0; -Z is the middle of the image.
  EXPECT_NEAR(lr::direction_to_latlong({0, 1, 0}).y, 0, 1e-6);
  EXPECT_NEAR(lr::direction_to_latlong({0, 0, -1}).x, 0.5, 1e-6);
}

}  // namespace
