// Analytic scenes whose answer is known: furnaces, a closed emitting sphere, a diffuse plane
// under a square area light, the sun and a one-texel HDR environment.

#include "render/integrator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.h"
#include "tests/render/render_scenes.h"

namespace lr = liondance::render;
using lr::testing::beauty_standard_error;
using lr::testing::layer_mean;

namespace {

// A camera 4 m from a unit sphere at the origin; the sphere covers the whole image.
lr::Scene furnace(const lr::Material& material, float environment) {
  lr::Scene scene;
  lr::Mesh ball = lr::testing::sphere({0, 0, 0}, 1, 24, 48);
  ball.material = material.name;
  scene.meshes.push_back(ball);
  scene.materials.push_back(material);
  scene.environment.type = lr::Environment::Type::kUniform;
  scene.environment.colour = lr::RGB(environment);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
  scene.camera.vertical_fov_degrees = 15;
  return scene;
}

struct Estimate {
  double mean, error;
};

Estimate render_mean(const lr::Scene& scene, const lr::RenderSettings& settings) {
  const lr::RenderResult result = lr::render(scene, settings);
  EXPECT_EQ(result.stats.nan_samples, 0u);
  return {layer_mean(result.film, "beauty", 0), beauty_standard_error(result.film, 0)};
}

TEST(Furnace, WhiteLambertSphereReturnsTheEnvironment) {
  const float L = 0.75f;
  const Estimate e = render_mean(furnace(lr::testing::lambert("white", 1), L),
                                 lr::testing::tiny_settings(16, 16, 16));
  EXPECT_NEAR(e.mean, L, 4 * e.error + 1e-4) << "error " << e.error;
  EXPECT_LT(e.error, 0.01);
}

TEST(Furnace, SmoothShadingNormalsStayCloseToTheEnvironment) {
  // Interpolated normals break the furnace's exactness only slightly (the shading and geometric
  // hemispheres disagree near facet edges); a bright or dark ring would show a leak.
  lr::Scene scene = furnace(lr::testing::lambert("white", 1), 1);
  scene.meshes[0] = lr::testing::sphere({0, 0, 0}, 1, 24, 48, true);
  scene.meshes[0].material = "white";
  const Estimate e = render_mean(scene, lr::testing::tiny_settings(16, 16, 16));
  EXPECT_NEAR(e.mean, 1, 4 * e.error + 0.01);
}

TEST(Furnace, HalfAlbedoConvexSphereReturnsHalf) {
  // A convex object sees only the environment: one bounce, radiance = albedo * L.
  const float L = 2.0f;
  const Estimate e = render_mean(furnace(lr::testing::lambert("grey", 0.5f), L),
                                 lr::testing::tiny_settings(16, 16, 16));
  EXPECT_NEAR(e.mean, 0.5 * L, 4 * e.error + 1e-4);
}

TEST(Furnace, BaseColourTextureMultipliesTheFactor) {
  lr::Material m = lr::testing::lambert("textured", 1);
  m.base_colour_texture = std::make_shared<lr::ImageTexture>(
      2, 1, std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f});
  const Estimate e = render_mean(furnace(m, 1), lr::testing::tiny_settings(16, 16, 16));
  EXPECT_NEAR(e.mean, 0.5, 4 * e.error + 1e-4);
}

TEST(Furnace, RoughMetalMatchesItsSingleScatteringAlbedo) {
  // A white metal (F = 1) in a uniform environment reflects, per pixel, the GGX lobe's
  // directional albedo at the viewing angle: 1 minus what single scattering loses (more when
  // rough). Expected values come from intersecting each pixel's centre ray with the unit sphere.
  for (const float roughness : {0.1f, 0.5f, 1.0f}) {
    lr::Material metal;
    metal.name = "metal";
    metal.base_colour = lr::RGB(1.0f);
    metal.metallic = 1;
    metal.roughness = roughness;
    const lr::Scene scene = furnace(metal, 1);
    const lr::RenderSettings s = lr::testing::tiny_settings(16, 16, 16);
    const Estimate e = render_mean(scene, s);
    const lr::CameraModel camera(scene.camera, s.width, s.height);
    double expected = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const lr::CameraRay r = camera.generate(float(x) + 0.5f, float(y) + 0.5f, {}, 0);
        const float b = lr::dot(r.origin, r.direction);
        const float t = -b - std::sqrt(b * b - (lr::dot(r.origin, r.origin) - 1));
        const lr::Vec3 n = r.origin + r.direction * t;
        const float alpha = roughness * roughness;
        expected += lr::ggx::albedo(-lr::dot(n, r.direction), alpha, 1, 1);
      }
    expected /= s.width * s.height;
    EXPECT_LE(e.mean, 1 + 4 * e.error) << roughness;
    EXPECT_NEAR(e.mean, expected, 4 * e.error + 0.01) << roughness;
    if (roughness < 0.2f) {
      EXPECT_GT(e.mean, 0.98);
    }
  }
}

TEST(Furnace, DielectricWithSpecularLayerConservesEnergy) {
  lr::Material plastic;
  plastic.name = "plastic";
  plastic.base_colour = lr::RGB(1.0f);
  plastic.roughness = 0.3f;
  const Estimate e = render_mean(furnace(plastic, 1), lr::testing::tiny_settings(16, 16, 16));
  EXPECT_LE(e.mean, 1 + 4 * e.error);
  EXPECT_GT(e.mean, 0.95);
}

TEST(ClosedSphere, EmittingHalfAlbedoInteriorGivesTheGeometricSeries) {
  // Inside a closed surface of albedo a emitting E everywhere: L = E + a L, so L = E / (1 - a).
  // Exercises area-light sampling by power, MIS against BSDF hits, bounces and roulette.
  lr::Scene scene;
  lr::Mesh shell = lr::testing::sphere({0, 0, 0}, 1, 12, 24);
  lr::Material m = lr::testing::lambert("shell", 0.5f);
  m.emission = lr::RGB(1.0f);
  m.emissive_strength = 0.5f;
  shell.material = "shell";
  scene.meshes.push_back(shell);
  scene.materials.push_back(m);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  scene.camera.vertical_fov_degrees = 90;
  const Estimate e = render_mean(scene, lr::testing::tiny_settings(16, 16, 32));
  EXPECT_NEAR(e.mean, 1.0, 4 * e.error + 1e-3) << "error " << e.error;
}

// Form factor from a point to a parallel rectangle x in [0,X], y in [0,Y] at height h, the
// point below a corner.
double corner_form_factor(double x, double y, double h) {
  const double a = x / h, b = y / h;
  return (a / std::sqrt(1 + a * a) * std::atan(b / std::sqrt(1 + a * a)) +
          b / std::sqrt(1 + b * b) * std::atan(a / std::sqrt(1 + b * b))) /
         (2 * M_PI);
}

TEST(DirectLighting, DiffusePlaneUnderASquareLightMatchesTheFormFactor) {
  // A 1 m square light of radiance 3, 1 m above a Lambert plane of albedo 0.5. Under its
  // centre E = pi L F with F = 4 F_corner(0.5, 0.5, 1); the plane's radiance is albedo/pi * E.
  lr::Scene scene;
  scene.materials = {lr::testing::lambert("floor", 0.5f), lr::testing::emitter("light", 3)};
  scene.meshes.push_back(lr::testing::ground(10, 0, "floor"));
  scene.meshes.push_back(lr::testing::quad({-0.5f, 1, -0.5f}, {1, 0, 0}, {0, 0, 1}, "light"));
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0.5f, 0}, {0, 0, 0}, {0, 0, -1});
  scene.camera.vertical_fov_degrees = 1;
  const double expected = 0.5 / M_PI * M_PI * 3 * 4 * corner_form_factor(0.5, 0.5, 1);
  const Estimate e = render_mean(scene, lr::testing::tiny_settings(8, 8, 64));
  EXPECT_NEAR(e.mean, expected, 4 * e.error + 1e-3 * expected) << "error " << e.error;

  // BSDF sampling alone converges to the same answer, with more noise.
  lr::RenderSettings bsdf_only = lr::testing::tiny_settings(8, 8, 256);
  bsdf_only.next_event_estimation = false;
  const Estimate b = render_mean(scene, bsdf_only);
  EXPECT_NEAR(b.mean, expected, 4 * b.error + 1e-3 * expected);
  EXPECT_GT(b.error, e.error);
}

TEST(DirectLighting, SunOnADiffusePlaneIsAlbedoOverPiTimesIrradianceTimesCosine) {
  lr::Scene scene;
  scene.materials = {lr::testing::lambert("floor", 0.5f)};
  scene.meshes.push_back(lr::testing::ground(100, 0, "floor"));
  const float elevation = 30 * lr::kPi / 180;
  scene.sun.enabled = true;
  scene.sun.direction = {std::cos(elevation), std::sin(elevation), 0};
  scene.sun.irradiance = lr::RGB(2.0f);
  scene.sun.angular_diameter_degrees = 5;  // wide, so cone sampling matters
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 2, 0}, {0, 0, 0}, {0, 0, -1});
  scene.camera.vertical_fov_degrees = 30;
  const double expected = 0.5 / M_PI * 2 * std::sin(elevation);
  const Estimate e = render_mean(scene, lr::testing::tiny_settings(8, 8, 16));
  EXPECT_NEAR(e.mean, expected, 4 * e.error + 1e-4) << "error " << e.error;
}

TEST(DirectLighting, OneBrightTexelEnvironmentConvergesFasterWithMis) {
  // A 32 x 16 lat-long map, black but for one texel of radiance 200 in row 3 (theta in
  // [3 pi/16, 4 pi/16]). Over an upward-facing Lambert plane: radiance = albedo/pi times
  // L * dphi * (sin^2 theta1 - sin^2 theta0) / 2.
  const int w = 32, h = 16, row = 3, col = 9;
  lr::Scene scene;
  scene.materials = {lr::testing::lambert("floor", 0.5f)};
  scene.meshes.push_back(lr::testing::ground(1000, 0, "floor"));
  scene.environment.type = lr::Environment::Type::kImage;
  scene.environment.image_width = w;
  scene.environment.image_height = h;
  scene.environment.image_rgb.assign(size_t(w * h * 3), 0.0f);
  for (int c = 0; c < 3; ++c)
    scene.environment.image_rgb[size_t((row * w + col) * 3 + c)] = 200;
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 1, 0}, {0, 0, 0}, {0, 0, -1});
  scene.camera.vertical_fov_degrees = 10;
  const double t0 = M_PI * row / h, t1 = M_PI * (row + 1) / h;
  const double expected = 0.5 / M_PI * 200 * (2 * M_PI / w) *
                          (std::pow(std::sin(t1), 2) - std::pow(std::sin(t0), 2)) / 2;

  const Estimate mis = render_mean(scene, lr::testing::tiny_settings(8, 8, 16));
  EXPECT_NEAR(mis.mean, expected, 4 * mis.error + 1e-3 * expected) << "error " << mis.error;
  lr::RenderSettings bsdf_only = lr::testing::tiny_settings(8, 8, 256);
  bsdf_only.next_event_estimation = false;
  const Estimate b = render_mean(scene, bsdf_only);
  EXPECT_NEAR(b.mean, expected, 4 * b.error + 1e-2 * expected);
  // 16 samples with importance sampling beat 256 without.
  EXPECT_LT(mis.error * 4, b.error) << mis.error << " vs " << b.error;
}

TEST(Integrator, PowerHeuristicWeightsSumToOne) {
  EXPECT_FLOAT_EQ(lr::power_heuristic(1, 3) + lr::power_heuristic(3, 1), 1);
  EXPECT_FLOAT_EQ(lr::power_heuristic(2, 2), 0.5f);
  EXPECT_EQ(lr::power_heuristic(0, 1), 0);
}

TEST(Integrator, MaxBouncesZeroSeesOnlyEmitters) {
  lr::RenderSettings s = lr::testing::tiny_settings(8, 8, 4);
  s.max_bounces = 0;
  const Estimate e = render_mean(furnace(lr::testing::lambert("white", 1), 1), s);
  EXPECT_EQ(e.mean, 0);
}

}  // namespace
