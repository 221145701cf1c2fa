// What the renderer cannot represent (render/limits.h): cameras along the up axis or out of
// reach, samples that overflow, lights and skies too bright, half floats beyond 65504 and films
// larger than memory. Nothing here may crash, write Inf or allocate blindly.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "render/environment.h"
#include "render/exr_output.h"
#include "render/film_output.h"
#include "render/limits.h"
#include "render/memory.h"
#include "render/renderer.h"
#include "tests/render/render_scenes.h"
#include "tests/render/temp_dir.h"

namespace lr = liondance::render;

namespace {

// A grey ground square lit by a white sky, with a bright marker on its -Z half (the shot's +y).
lr::Scene marked_ground(const lr::Mat4& camera) {
  lr::Scene scene;
  scene.materials = {lr::testing::lambert("floor", 0.5f), lr::testing::emitter("marker", 4)};
  scene.meshes = {lr::testing::ground(2, 0, "floor"),
                  lr::testing::quad({-0.5f, 0.01f, -1.5f}, {1, 0, 0}, {0, 0, 1}, "marker")};
  scene.environment.type = lr::Environment::Type::kUniform;
  scene.environment.colour = lr::RGB(1.0f);
  scene.camera.camera_to_world = camera;
  return scene;
}

// Pixels of rows [y0, y1) brighter than the lit ground and the sky: the marker's.
int marker_pixels(const lr::Film& film, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < film.width; ++x)
      n += film.layer("beauty").at(film.width, x, y)[0] > 2;
  return n;
}

TEST(Limits, AStraightDownCameraRendersTheViewWithMinusZUp) {
  const lr::RenderSettings s = lr::testing::tiny_settings(32, 18, 4);
  // Looking along the up axis (Embree aborted on its NaN rays) ...
  const lr::RenderResult down =
      lr::render(marked_ground(lr::Mat4::look_at({0, 6, 0}, {0, 0, 0}, {0, 1, 0})), s);
  // ... renders what a camera told to keep -Z up renders
  const lr::RenderResult told =
      lr::render(marked_ground(lr::Mat4::look_at({0, 6, 0}, {0, 0, 0}, {0, 0, -1})), s);
  const std::vector<float>& a = down.film.layer("beauty").pixels;
  const std::vector<float>& b = told.film.layer("beauty").pixels;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(float)));
  EXPECT_EQ(down.stats.nan_samples, 0u);
  // The ground fills the frame, and the marker (on -Z) is in the image's top half
  EXPECT_GT(down.film.layer("beauty").at(32, 16, 9)[0], 0.1f);
  EXPECT_GT(marker_pixels(down.film, 0, 9), 8);
  EXPECT_EQ(marker_pixels(down.film, 9, 18), 0);
}

TEST(Limits, CamerasOutOfReachAreRefusedNotTraced) {
  const lr::RenderSettings s = lr::testing::tiny_settings(8, 4, 1);
  for (const lr::Mat4& camera : {lr::Mat4::translate({1e38f, 0, 0}), lr::Mat4::scale({0, 0, 0}),
                                 lr::Mat4::look_at({0, 1e30f, 0}, {0, -1e30f, 0}, {0, 1, 0})}) {
    try {
      lr::render(marked_ground(camera), s);
      ADD_FAILURE() << "a camera that cannot render must throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("camera: ", 0), 0u) << e.what();
    }
  }
}

// A left-half quad so bright (base colour 1e30 under a 1e5 sun) that its samples overflow a
// float, beside a black background.
lr::Scene overflowing_quad() {
  lr::Scene scene;
  lr::Material white = lr::testing::lambert("white", 1);
  white.base_colour = lr::RGB(1e30f);
  scene.materials = {white};
  scene.meshes = {lr::testing::quad({-2, -2, 0}, {2, 0, 0}, {0, 4, 0}, "white")};
  scene.sun.enabled = true;
  scene.sun.direction = {0, 0, 1};
  scene.sun.irradiance = lr::RGB(1e5f);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 2}, {0, 0, 0}, {0, 1, 0});
  return scene;
}

TEST(Limits, OverflowingSamplesAreClampedCountedAndKept) {
  lr::RenderSettings s = lr::testing::tiny_settings(16, 8, 4);
  s.max_bounces = 1;
  const lr::RenderResult r = lr::render(overflowing_quad(), s);
  EXPECT_GT(r.stats.clamped_samples, 16u * 4u);
  EXPECT_EQ(r.stats.nan_samples, 0u);  // Inf was dropped as NaN before
  for (const char* layer : {"beauty", "variance", "albedo"})
    for (float v : r.film.layer(layer).pixels)
      ASSERT_TRUE(std::isfinite(v)) << layer;
  // Inside the quad every sample is kept, at the clamp; the edge's variance is finite and large
  EXPECT_EQ(r.film.layer("samples").at(16, 2, 4)[0], 4.0f);
  EXPECT_EQ(r.film.layer("beauty").at(16, 2, 4)[0], lr::kMaxRadiance);
  float largest_variance = 0;
  for (float v : r.film.layer("variance").pixels)
    largest_variance = std::max(largest_variance, v);
  EXPECT_GT(largest_variance, 1e35f);
}

TEST(Limits, TheBrightestSunOfTheShotWritesNoInfInHalfFloats) {
  // The shot's documented maximum: sun.irradiance 1e6 of a warm colour on a white ground
  lr::Scene scene;
  scene.materials = {lr::testing::lambert("floor", 0.8f)};
  scene.meshes = {lr::testing::ground(50, 0, "floor")};
  scene.sun.enabled = true;
  scene.sun.direction = {0.3f, 1, 0.2f};
  scene.sun.irradiance = lr::RGB(1.0f, 0.8f, 0.58f) * 1e6f;
  scene.environment.type = lr::Environment::Type::kSky;
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 2, 4}, {0, 0, 0}, {0, 1, 0});
  const lr::RenderResult r = lr::render(scene, lr::testing::tiny_settings(32, 18, 4));
  EXPECT_EQ(r.stats.nan_samples, 0u);

  liondance::render::TempDir dir;
  const auto file = dir.path / "sun.exr";
  const std::uint64_t clamped = lr::write_exr(file, 32, 18, lr::exr_layers(r.film, true), {});
  EXPECT_GT(clamped, 0u);
  const lr::ExrImage image = lr::read_exr(file);
  for (const lr::ExrChannel& c : image.channels) {
    if (c.name == "Z") continue;  // +inf where no sample hit anything, by design (float)
    for (float v : c.pixels)
      ASSERT_TRUE(std::isfinite(v)) << c.name;
  }
  const lr::ExrChannel* red = image.channel("R");
  ASSERT_TRUE(red);
  EXPECT_EQ(*std::max_element(red->pixels.begin(), red->pixels.end()), lr::kMaxHalf);
}

// The message of the std::invalid_argument a render of `scene` throws, or "".
std::string refusal(const lr::Scene& scene) {
  try {
    lr::render(scene, lr::testing::tiny_settings(4, 4, 1));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Limits, LightsMaterialsAndSkiesBeyondWhatItRepresentsAreRefused) {
  lr::Scene scene;
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 2}, {0, 0, 0}, {0, 1, 0});
  scene.meshes = {lr::testing::quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, "hot")};
  scene.materials = {lr::testing::emitter("hot", 1e30f)};
  EXPECT_NE(refusal(scene).find("material 'hot'"), std::string::npos) << refusal(scene);
  scene.materials = {lr::testing::lambert("hot", 0.5f)};
  scene.materials[0].base_colour.g = INFINITY;
  EXPECT_NE(refusal(scene).find("material 'hot'"), std::string::npos) << refusal(scene);
  scene.materials = {lr::testing::lambert("hot", 0.5f)};
  ASSERT_EQ(refusal(scene), "");

  lr::Scene sun = scene;
  sun.sun.enabled = true;
  sun.sun.irradiance = lr::RGB(1e38f);  // its radiance overflows a float
  EXPECT_NE(refusal(sun).find("sun: "), std::string::npos) << refusal(sun);

  lr::Scene sky = scene;
  sky.environment.type = lr::Environment::Type::kUniform;
  sky.environment.colour = lr::RGB(1e30f);
  EXPECT_NE(refusal(sky).find("environment: "), std::string::npos) << refusal(sky);
  sky.environment.colour = lr::RGB(1.0f);
  sky.environment.rotation.m[0][0] = NAN;
  EXPECT_NE(refusal(sky).find("rotation"), std::string::npos) << refusal(sky);
  sky.environment = {};
  sky.environment.type = lr::Environment::Type::kImage;
  sky.environment.image_width = 2;
  sky.environment.image_height = 1;
  sky.environment.image_rgb = {1, 1, 1, 1, 1e30f, 1};
  EXPECT_NE(refusal(sky).find("a texel of 1e+30"), std::string::npos) << refusal(sky);
}

TEST(Limits, EnvironmentLookupsOfNanDirectionsGiveNanNotACrash) {
  lr::Environment env;
  env.type = lr::Environment::Type::kImage;
  env.image_width = 4;
  env.image_height = 2;
  env.image_rgb.assign(4 * 2 * 3, 0.5f);
  const lr::EnvironmentLight light(env, {});
  EXPECT_TRUE(std::isnan(light.radiance({NAN, NAN, NAN}).r));
  EXPECT_TRUE(std::isnan(light.radiance({INFINITY, 0, 0}).g));
  EXPECT_EQ(light.pdf({NAN, 0, 0}), 0.0f);
  EXPECT_FLOAT_EQ(light.radiance({0, 1, 0}).b, 0.5f);
}

TEST(Limits, AFilmLargerThanMemorySaysHowMuchItWouldNeed) {
  EXPECT_EQ(lr::Film::bytes(32768, 32768), 77309411328u);  // 18 floats a pixel
  lr::RenderSettings s = lr::testing::tiny_settings(1000000, 1000000, 1);
  try {
    lr::render(lr::Scene{}, s);
    FAIL() << "a 10^12-pixel film must be refused";
  } catch (const lr::OutOfMemoryError& e) {
    EXPECT_NE(std::string(e.what()).find("a 1000000x1000000 film would need 72000.0 GB"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
