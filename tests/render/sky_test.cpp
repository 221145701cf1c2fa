// The physical sky (Preetham et al. 1999): positive above the horizon, brightest around the sun,
// the zenith at the paper's fitted luminance and chromaticity; as an Environment it follows the
// Sun's direction and is importance sampled with a density that integrates to 1.

#include "render/sky.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "render/environment.h"
#include "render/renderer.h"
#include "tests/render/render_scenes.h"

namespace lr = liondance::render;

namespace {

lr::Vec3 from_angles(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

TEST(PreethamSky, PositiveAboveTheHorizonAndBrightestAroundTheSun) {
  // (At T = 2 the fit's horizon band outshines the circumsolar region: not tested here.)
  for (float turbidity : {3.0f, 4.5f, 6.0f, 10.0f})
    for (float elevation_deg : {15.0f, 40.0f, 70.0f}) {
      const float theta_s = (90 - elevation_deg) * lr::kPi / 180;
      const lr::Vec3 sun = from_angles(theta_s, 0.7f);
      const lr::PreethamSky sky(sun, turbidity);
      float best = 0;
      lr::Vec3 best_dir;
      for (int i = 0; i < 60; ++i)
        for (int j = 0; j < 120; ++j) {
          const lr::Vec3 d =
              from_angles((i + 0.5f) / 60 * lr::kPi / 2, (j + 0.5f) / 120 * 2 * lr::kPi);
          const lr::Xyz c = sky.radiance(d);
          ASSERT_GT(c.y, 0) << "T " << turbidity << " elevation " << elevation_deg;
          ASSERT_GT(c.x, 0);
          ASSERT_GT(c.z, 0);
          if (c.y > best) best = c.y, best_dir = d;
        }
      const float angle = std::acos(std::clamp(lr::dot(best_dir, lr::normalize(sun)), -1.0f, 1.0f));
      EXPECT_LT(angle, 5 * lr::kPi / 180) << "T " << turbidity << " elevation " << elevation_deg;
      // Opposite the sun, 30 degrees up, is darker than 10 degrees from it.
      const lr::Vec3 away = from_angles(lr::kPi / 3, 0.7f + lr::kPi);
      const lr::Vec3 near = from_angles(std::max(theta_s - 10 * lr::kPi / 180, 0.01f), 0.7f);
      EXPECT_LT(sky.radiance(away).y, sky.radiance(near).y);
    }
}

TEST(PreethamSky, ZenithTakesThePapersFittedValues) {
  // T = 3, sun 30 degrees up (theta_s = 60): chi = (4/9 - 3/120)(pi - 2 pi/3) = 0.43924,
  // Y_z = (4.0453 * 3 - 4.9710) tan(chi) - 0.2155 * 3 + 2.4192 = 5.1389 kcd/m^2.
  const lr::PreethamSky sky(from_angles(lr::kPi / 3, 0), 3);
  EXPECT_NEAR(sky.zenith_luminance(), 5.1389f, 2e-3f);
  const lr::Xyz z = sky.radiance({0, 1, 0});
  EXPECT_NEAR(z.y, sky.zenith_luminance(), 1e-3f * sky.zenith_luminance());
  const float sum = z.x + z.y + z.z;
  EXPECT_NEAR(z.x / sum, sky.zenith_chromaticity().x, 1e-4f);
  EXPECT_NEAR(z.y / sum, sky.zenith_chromaticity().y, 1e-4f);
  // A bluish white: x_z, y_z a little below D65's (0.3127, 0.3290).
  EXPECT_GT(sky.zenith_chromaticity().x, 0.24f);
  EXPECT_LT(sky.zenith_chromaticity().x, 0.3127f);
  // The zenith darkens and the horizon-to-zenith contrast grows as the sun sets.
  const lr::PreethamSky low(from_angles(80 * lr::kPi / 180, 0), 3);
  EXPECT_LT(low.zenith_luminance(), sky.zenith_luminance());
}

lr::Environment physical_sky() {
  lr::Environment env;
  env.type = lr::Environment::Type::kPhysicalSky;
  env.intensity = 0.1f;
  env.sky_turbidity = 3;
  return env;
}

TEST(PhysicalSkyEnvironment, FollowsTheSunAndIsSampledWithADensityThatIntegratesToOne) {
  const lr::Environment env = physical_sky();
  lr::Sun sun;
  sun.direction = {1, 1, 0};  // 45 degrees up towards +x; the disc need not be enabled
  const lr::EnvironmentLight light(env, sun);
  ASSERT_TRUE(light.active());
  const lr::RGB towards = light.radiance(lr::normalize(lr::Vec3{1, 1.05f, 0}));
  const lr::RGB away = light.radiance(lr::normalize(lr::Vec3{-1, 1.05f, 0}));
  EXPECT_GT(towards.average(), 3 * away.average());
  EXPECT_GT(away.b, away.r) << "the sky away from the sun is blue";
  const lr::RGB below = light.radiance({0, -1, 0});
  EXPECT_NEAR(below.r, env.sky_ground.r * env.intensity, 1e-6f);

  // The tabulated density integrates to 1 and sample() reports pdf().
  double integral = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double theta = M_PI * (i + 0.5) / n, phi = 2 * M_PI * (j + 0.5) / (2 * n);
      integral += light.pdf(from_angles(float(theta), float(phi))) * std::sin(theta) * (M_PI / n) *
                  (2 * M_PI / (2 * n));
    }
  EXPECT_NEAR(integral, 1.0, 5e-3);
  int near_sun = 0;
  for (int k = 0; k < 1000; ++k) {
    float pdf = 0;
    const lr::Vec3 d = light.sample({(k + 0.5f) / 1000, std::fmod(k * 0.618034f, 1.0f)}, &pdf);
    EXPECT_NEAR(pdf, light.pdf(d), 1e-3f * pdf);
    if (lr::dot(d, lr::normalize(sun.direction)) > std::cos(0.5f)) ++near_sun;
  }
  // The cone of 0.5 rad around the sun is 4 % of the sphere; the sampler favours it.
  EXPECT_GT(near_sun, 80);
}

TEST(PhysicalSkyEnvironment, LightsAPlaneTheSameWithAndWithoutLightSampling) {
  lr::Scene scene;
  scene.materials = {lr::testing::lambert("floor", 0.5f)};
  scene.meshes = {lr::testing::ground(50, 0, "floor")};
  scene.environment = physical_sky();
  scene.sun.direction = {0.3f, 1, 0.2f};
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 1, 0}, {0, 0, 0}, {0, 0, -1});
  scene.camera.vertical_fov_degrees = 20;
  lr::RenderSettings s = lr::testing::tiny_settings(8, 8, 256);
  s.max_bounces = 1;
  const lr::RenderResult nee = lr::render(scene, s);
  s.next_event_estimation = false;
  s.spp = 1024;
  const lr::RenderResult bsdf = lr::render(scene, s);
  const double a = lr::testing::layer_mean(nee.film, "beauty", 1);
  const double b = lr::testing::layer_mean(bsdf.film, "beauty", 1);
  const double se = std::hypot(lr::testing::beauty_standard_error(nee.film, 1),
                               lr::testing::beauty_standard_error(bsdf.film, 1));
  EXPECT_GT(a, 0.01);
  EXPECT_NEAR(a, b, 4 * se + 1e-4) << "standard error " << se;
}

TEST(PhysicalSkyEnvironment, RefusesTurbidityOutsideTheFitAndNoSunDirection) {
  lr::Environment env = physical_sky();
  lr::Sun sun;
  sun.direction = {0, 1, 0};
  env.sky_turbidity = 12;
  EXPECT_THROW(lr::EnvironmentLight(env, sun), std::invalid_argument);
  env.sky_turbidity = 3;
  sun.direction = {0, 0, 0};
  EXPECT_THROW(lr::EnvironmentLight(env, sun), std::invalid_argument);
}

}  // namespace
