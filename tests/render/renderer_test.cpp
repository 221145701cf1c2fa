// The renderer as a whole: determinism across threads and tiles, NaN handling, motion blur,
// prototype caching, progress and the AOV layers.

#include "render/renderer.h"

#include "render/embree_scene.h"

#include <gtest/gtest.h>
#include <xmmintrin.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>

#include "tests/render/render_scenes.h"

namespace lr = liondance::render;

namespace {

// A bit of everything: a smooth glossy sphere, a sheen sphere, instanced pillars on a ground
// prototype, a square area light, the sun and a gradient sky, with depth of field.
lr::Scene busy_scene() {
  lr::Scene scene;
  lr::Material red;
  red.name = "red";
  red.base_colour = {0.8f, 0.2f, 0.1f};
  red.roughness = 0.3f;
  lr::Material cloth = lr::testing::lambert("cloth", 0.4f);
  cloth.sheen_colour = lr::RGB(0.8f);
  cloth.sheen_roughness = 0.5f;
  scene.materials = {red, cloth, lr::testing::lambert("floor", 0.6f),
                     lr::testing::emitter("light", 5)};
  lr::Mesh a = lr::testing::sphere({-0.6f, 0.5f, 0}, 0.5f, 12, 24, true);
  a.material = "red";
  lr::Mesh b = lr::testing::sphere({0.6f, 0.5f, 0}, 0.5f, 12, 24, true);
  b.material = "cloth";
  scene.meshes = {a, b, lr::testing::quad({-0.5f, 2, -0.5f}, {1, 0, 0}, {0, 0, 1}, "light")};
  auto ground = std::make_shared<lr::Prototype>();
  ground->name = "ground";
  ground->meshes.push_back(lr::testing::ground(5, 0, "floor"));
  auto pillar = std::make_shared<lr::Prototype>();
  pillar->name = "pillar";
  lr::Mesh p = lr::testing::sphere({0, 0, 0}, 0.1f, 6, 8);
  p.transform = lr::Mat4::scale({1, 6, 1});
  p.material = "floor";
  pillar->meshes.push_back(p);
  scene.prototypes = {ground, pillar};
  scene.instances.push_back({0, lr::Mat4::identity()});
  for (int i = 0; i < 5; ++i)
    scene.instances.push_back({1, lr::Mat4::translate({-1.2f + 0.6f * float(i), 0.3f, -1})});
  scene.sun.enabled = true;
  scene.sun.direction = {1, 2, 1};
  scene.sun.irradiance = lr::RGB(1.0f);
  scene.environment.type = lr::Environment::Type::kSky;
  scene.environment.sky_glow = lr::RGB(2.0f);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 1, 3.5f}, {0, 0.4f, 0}, {0, 1, 0});
  scene.camera.focal_length_mm = 35;
  scene.camera.f_stop = 2;
  scene.camera.focus_distance = 3.5f;
  return scene;
}

void expect_identical(const lr::Film& a, const lr::Film& b) {
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (size_t i = 0; i < a.layers.size(); ++i) {
    ASSERT_EQ(a.layers[i].pixels.size(), b.layers[i].pixels.size());
    EXPECT_EQ(0, std::memcmp(a.layers[i].pixels.data(), b.layers[i].pixels.data(),
                             a.layers[i].pixels.size() * sizeof(float)))
        << a.layers[i].name;
  }
}

TEST(Renderer, BitIdenticalForAnyThreadCountAndTileSize) {
  const lr::Scene scene = busy_scene();
  lr::RenderSettings s = lr::testing::tiny_settings(24, 16, 4);
  s.max_bounces = 6;
  s.seed = 7;
  s.threads = 1;
  s.tile_size = 8;
  const lr::RenderResult one = lr::render(scene, s);
  s.threads = 2;
  s.tile_size = 5;
  const lr::RenderResult two = lr::render(scene, s);
  expect_identical(one.film, two.film);
  EXPECT_EQ(one.stats.rays, two.stats.rays);
  // With Embree pinned to SSE2 kernels (what every x86-64 machine has), likewise.
  lr::Renderer sse2("isa=sse2");
  const lr::RenderResult pinned_two = sse2.render(scene, s);
  s.threads = 1;
  s.tile_size = 8;
  expect_identical(pinned_two.film, sse2.render(scene, s).film);
  EXPECT_GT(lr::testing::layer_mean(one.film, "beauty", 0), 0);

  // A different seed or frame gives a different (but equally valid) image.
  s.seed = 8;
  const lr::RenderResult other = lr::render(scene, s);
  EXPECT_NE(0, std::memcmp(one.film.layer("beauty").pixels.data(),
                           other.film.layer("beauty").pixels.data(),
                           one.film.layer("beauty").pixels.size() * sizeof(float)));
}

// The default kernels are pinned (default_embree_config), not Embree's widest: a renderer left
// at its default and one told the pinned ISA explicitly give the same bits, and on a CPU with
// AVX-512 its own kernels would not (which is why the default is pinned).
TEST(Renderer, DefaultEmbreeKernelsArePinnedAcrossInstructionSets) {
  const std::string pinned = lr::default_embree_config();
  EXPECT_TRUE(pinned == "isa=avx2" || pinned == "isa=sse4.2" || pinned == "isa=sse2") << pinned;
  const lr::Scene scene = busy_scene();
  lr::RenderSettings s = lr::testing::tiny_settings(48, 32, 4);
  s.max_bounces = 6;
  s.seed = 3;
  lr::Renderer by_default, explicit_isa(pinned);
  const lr::RenderResult a = by_default.render(scene, s), b = explicit_isa.render(scene, s);
  expect_identical(a.film, b.film);
  __builtin_cpu_init();
  if (pinned == "isa=avx2" && __builtin_cpu_supports("avx512f")) {
    lr::Renderer widest("isa=avx512");
    const lr::RenderResult c = widest.render(scene, s);
    std::cout << "AVX-512 kernels vs the pinned AVX2 ones: "
              << (std::memcmp(a.film.layer("beauty").pixels.data(),
                              c.film.layer("beauty").pixels.data(),
                              a.film.layer("beauty").pixels.size() * sizeof(float)) == 0
                      ? "same bits"
                      : "different bits")
              << " on this scene\n";
  }
}

TEST(Renderer, NanSamplesAreCountedAndNeverReachTheFilm) {
  lr::Scene scene;
  // A NaN from a texture: the material's own numbers are refused up front (limits_test.cpp)
  lr::Material broken = lr::testing::lambert("broken", 0.5f);
  broken.emission = lr::RGB(1.0f);
  broken.emissive_texture = std::make_shared<lr::ImageTexture>(1, 1, std::vector<float>{NAN, 1, 1});
  scene.materials = {broken};
  // The quad covers the left half of the view.
  scene.meshes.push_back(lr::testing::quad({-2, -2, 0}, {2, 0, 0}, {0, 4, 0}, "broken"));
  // A degenerate triangle and one with a NaN vertex in view: Embree skips both.
  lr::Mesh bad;
  bad.name = "bad";
  bad.positions = {{{0.5f, 0, 0}, {0.5f, 0, 0}, {0.6f, 0.1f, 0}, {NAN, 0, 0}, {1, 1, 0}}};
  bad.indices = {0, 1, 2, 3, 4, 2};
  scene.meshes.push_back(bad);
  scene.environment.type = lr::Environment::Type::kUniform;
  scene.environment.colour = lr::RGB(1.0f);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 2}, {0, 0, 0}, {0, 1, 0});
  const lr::RenderSettings s = lr::testing::tiny_settings(16, 8, 4);
  const lr::RenderResult r = lr::render(scene, s);
  EXPECT_GT(r.stats.nan_samples, 100u);
  EXPECT_LT(r.stats.nan_samples, uint64_t(16 * 8 * 4));
  for (const char* name : {"beauty", "variance", "albedo", "N", "P", "samples"})
    for (float v : r.film.layer(name).pixels)
      ASSERT_TRUE(std::isfinite(v)) << name;
  // Pixels well inside the quad kept no sample; pixels on the other side kept all of them.
  EXPECT_EQ(r.film.layer("samples").at(16, 1, 4)[0], 0.0f);
  EXPECT_EQ(r.film.layer("samples").at(16, 14, 4)[0], 4.0f);
  EXPECT_FLOAT_EQ(r.film.layer("beauty").at(16, 14, 4)[0], 1.0f);
}

// A white emissive square that moves +0.5 m in x over the frame, seen head-on against black.
lr::Scene moving_square(bool moving) {
  lr::Scene scene;
  scene.materials = {lr::testing::emitter("white", 1)};
  lr::Mesh m = lr::testing::quad({-0.5f, -0.5f, 0}, {1, 0, 0}, {0, 1, 0}, "white");
  if (moving) {
    std::vector<lr::Vec3> later = m.positions[0];
    for (lr::Vec3& p : later)
      p.x += 0.5f;
    m.positions.push_back(later);
  }
  scene.meshes.push_back(m);
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
  scene.camera.vertical_fov_degrees = 30;
  return scene;
}

int partial_pixels(const lr::Film& film) {
  int n = 0;
  for (int y = 0; y < film.height; ++y)
    for (int x = 0; x < film.width; ++x) {
      const float v = film.layer("beauty").at(film.width, x, y)[0];
      n += v > 0.15f && v < 0.85f;
    }
  return n;
}

TEST(MotionBlur, AMovingSquareSmearsAndAClosedShutterMatchesTheStaticOne) {
  lr::RenderSettings s = lr::testing::tiny_settings(32, 32, 16);
  s.filter.type = lr::FilterType::kBox;
  s.filter.width = 1;
  lr::Scene blurred = moving_square(true);
  blurred.camera.shutter_open = 0;
  blurred.camera.shutter_close = 1;
  const lr::RenderResult smear = lr::render(blurred, s);
  const lr::RenderResult still = lr::render(moving_square(false), s);
  // The left and right edges sweep 0.5 m (about 7 pixels): bands of partly covered pixels,
  // where the still square has partial pixels only along its outline.
  EXPECT_GT(partial_pixels(smear.film), 2 * partial_pixels(still.film));
  // Same total light as the square's average coverage: the mean is unchanged by blur.
  EXPECT_NEAR(lr::testing::layer_mean(smear.film, "beauty", 0),
              lr::testing::layer_mean(still.film, "beauty", 0), 0.01);

  // Shutter closed at the open time: the moving mesh at time 0 is the static mesh.
  lr::Scene closed = moving_square(true);
  closed.camera.shutter_open = closed.camera.shutter_close = 0;
  const lr::RenderResult at_open = lr::render(closed, s);
  const auto& a = at_open.film.layer("beauty").pixels;
  const auto& b = still.film.layer("beauty").pixels;
  double max_diff = 0;
  for (size_t i = 0; i < a.size(); ++i)
    max_diff = std::max(max_diff, double(std::abs(a[i] - b[i])));
  EXPECT_LT(max_diff, 1e-6);
}

TEST(DepthOfField, OnlyTheFocusPlaneIsSharp) {
  // Two emissive squares against black, 1 m and 8 m away, each about 7 px wide; a 50 mm f/1
  // lens focused at 1 m keeps the near square's edges sharp and blurs the far one's (blur
  // circle: 50 mm aperture * 7 m / 1 m = 0.35 m at 8 m, about 3 px).
  lr::Scene scene;
  scene.materials = {lr::testing::emitter("white", 1)};
  scene.meshes.push_back(
      lr::testing::quad({-0.15f, -0.05f, -1}, {0.1f, 0, 0}, {0, 0.1f, 0}, "white"));
  scene.meshes.push_back(lr::testing::quad({0.4f, -0.4f, -8}, {0.8f, 0, 0}, {0, 0.8f, 0}, "white"));
  scene.camera.focal_length_mm = 50;
  scene.camera.f_stop = 1;
  scene.camera.focus_distance = 1;
  lr::RenderSettings s = lr::testing::tiny_settings(48, 32, 32);
  s.filter = {lr::FilterType::kBox, 1};
  const lr::RenderResult r = lr::render(scene, s);
  int near_partial = 0, far_partial = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const float v = r.film.layer("beauty").at(s.width, x, y)[0];
      if (v > 0.1f && v < 0.9f) ++(x < s.width / 2 ? near_partial : far_partial);
    }
  // Same size on screen, so only defocus can widen the far square's band of partial pixels.
  EXPECT_GT(far_partial, 2 * near_partial) << near_partial << " vs " << far_partial;
  // A pinhole renders both sharp.
  scene.camera.f_stop = 0;
  const lr::RenderResult pin = lr::render(scene, s);
  int pin_far = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = s.width / 2; x < s.width; ++x) {
      const float v = pin.film.layer("beauty").at(s.width, x, y)[0];
      pin_far += v > 0.1f && v < 0.9f;
    }
  EXPECT_LT(pin_far, far_partial);
}

TEST(Renderer, PrototypesAreBuiltOnceAndDeformingMeshesRefitAcrossFrames) {
  lr::Scene scene = busy_scene();
  lr::Renderer renderer;
  const lr::RenderSettings s = lr::testing::tiny_settings(12, 8, 2);
  EXPECT_FALSE(renderer.render(scene, s).stats.refitted);
  EXPECT_EQ(renderer.prototype_builds(), 2);
  // The next frame: a deforming mesh moves, an instance moves. Same topology: refit.
  for (lr::Vec3& p : scene.meshes[0].positions[0])
    p.y += 0.2f;
  scene.instances[1].transform = lr::Mat4::translate({-1.2f, 0.5f, -1.2f});
  const lr::RenderResult refit = renderer.render(scene, s);
  EXPECT_TRUE(refit.stats.refitted);
  EXPECT_EQ(renderer.prototype_builds(), 2);
  // The refitted BVH finds the same hits as a fresh build of that frame.
  expect_identical(refit.film, lr::render(scene, s).film);
  // A replaced prototype is built anew, and the top level rebuilt.
  scene.prototypes[1] = std::make_shared<lr::Prototype>(*scene.prototypes[1]);
  EXPECT_FALSE(renderer.render(scene, s).stats.refitted);
  EXPECT_EQ(renderer.prototype_builds(), 3);
  // New topology: rebuilt.
  scene.meshes.pop_back();
  EXPECT_FALSE(renderer.render(scene, s).stats.refitted);
}

TEST(Renderer, RenderThreadsFlushDenormalsAndTheCallerIsRestored) {
  const unsigned before = _mm_getcsr();
  bool ftz_daz = true;
  lr::render(busy_scene(), lr::testing::tiny_settings(16, 16, 1), [&](uint64_t, uint64_t) {
    // The callback runs on the render thread that finished a tile.
    ftz_daz = ftz_daz && (_mm_getcsr() & 0x8040u) == 0x8040u;
  });
  EXPECT_TRUE(ftz_daz);
  EXPECT_EQ(_mm_getcsr(), before);
}

TEST(Renderer, ProgressCountsUpToTheTotal) {
  lr::RenderSettings s = lr::testing::tiny_settings(20, 12, 3);
  s.tile_size = 4;
  uint64_t last = 0, calls = 0, total = 0;
  bool monotonic = true;
  lr::render(busy_scene(), s, [&](uint64_t done, uint64_t all) {
    monotonic = monotonic && done > last;
    last = done;
    total = all;
    ++calls;
  });
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(total, 20u * 12u * 3u);
  EXPECT_EQ(last, total);
  EXPECT_EQ(calls, 5u * 3u);  // one per tile
}

TEST(Renderer, AovLayersDescribeTheFirstHit) {
  // Looking straight down at a floor 2 m below: N = +Y, Z = 2, P.y = 0, albedo = base colour.
  lr::Scene scene;
  scene.materials = {lr::testing::lambert("floor", 0.3f)};
  scene.meshes.push_back(lr::testing::ground(50, 0, "floor"));
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 2, 0}, {0, 0, 0}, {0, 0, -1});
  scene.camera.vertical_fov_degrees = 20;
  lr::RenderSettings s = lr::testing::tiny_settings(9, 9, 2);
  s.transparent_background = true;
  const lr::RenderResult r = lr::render(scene, s);
  const lr::Film& f = r.film;
  EXPECT_NEAR(f.layer("N").at(9, 4, 4)[1], 1, 1e-5);
  EXPECT_NEAR(f.layer("Z").at(9, 4, 4)[0], 2, 1e-3);
  EXPECT_NEAR(f.layer("P").at(9, 4, 4)[1], 0, 1e-4);
  EXPECT_NEAR(f.layer("albedo").at(9, 4, 4)[0], 0.3, 1e-6);
  EXPECT_EQ(f.layer("beauty").at(9, 4, 4)[3], 1);
  EXPECT_EQ(f.layer("samples").at(9, 4, 4)[0], 2);
  // Nothing is seen looking up: alpha 0 and infinite depth.
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 2, 0}, {0, 4, 0}, {0, 0, -1});
  const lr::RenderResult up = lr::render(scene, s);
  EXPECT_EQ(up.film.layer("beauty").at(9, 4, 4)[3], 0);
  EXPECT_TRUE(std::isinf(up.film.layer("Z").at(9, 4, 4)[0]));
}

TEST(Renderer, RejectsMalformedInput) {
  lr::Scene scene;
  lr::Mesh m = lr::testing::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.indices.push_back(99);
  m.indices.push_back(0);
  m.indices.push_back(1);
  scene.meshes.push_back(m);
  EXPECT_THROW(lr::render(scene, lr::testing::tiny_settings(4, 4, 1)), std::invalid_argument);
  scene.meshes[0] = lr::testing::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, "missing");
  EXPECT_THROW(lr::render(scene, lr::testing::tiny_settings(4, 4, 1)), std::invalid_argument);
  lr::RenderSettings zero = lr::testing::tiny_settings(4, 4, 0);
  scene.meshes.clear();
  EXPECT_THROW(lr::render(scene, zero), std::invalid_argument);
}

}  // namespace
