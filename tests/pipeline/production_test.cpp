#include "pipeline/production.h"

#include <gtest/gtest.h>

#include <stdlib.h>
#include "tests/temp_dir.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "render/math.h"
#include "render/renderer.h"

namespace liondance::pipeline {
namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

shot::Shot tiny_shot(const std::string& extra = "",
                     const std::string& render = R"({"width": 64, "height": 36, "spp": 2})") {
  return shot::parse_shot(
      R"({"layout": {"kind": "quincunx", "seed": 2}, "fps": 12, "render": )" + render + extra + "}",
      "tiny.json");
}

TEST(Production, PatternsExpand) {
  EXPECT_EQ(expand_pattern("renders/<shot>.####.exr", "default", 7), "renders/default.0007.exr");
  EXPECT_EQ(expand_pattern("a/<shot>_#.exr", "s", 123), "a/s_123.exr");
  EXPECT_EQ(expand_pattern("<shot>/<shot>.######.exr", "x", 42), "x/x.000042.exr");
  EXPECT_EQ(shot_name("a/b/default.json"), "default");
}

TEST(Production, AShotOfOnlyALayoutHasFramesCameraAndLights) {
  TempDir dir;
  const Production p(tiny_shot(), dir.path);
  const std::vector<int> frames = p.all_frames();
  ASSERT_GT(frames.size(), 10u);
  EXPECT_EQ(frames.front(), 1);
  EXPECT_NEAR(p.time_of(frames.back()), p.duration(), 1.0 / 12);
  const render::Scene s = p.scene(5);
  EXPECT_GT(s.meshes.size(), 5u) << "both dancers and the costume";
  for (const render::Mesh& m : s.meshes) {
    EXPECT_EQ(m.positions.size(), 2u) << m.name << ": open and close of the shutter";
    EXPECT_FALSE(m.material.empty()) << m.name;
    EXPECT_TRUE(std::any_of(s.materials.begin(), s.materials.end(),
                            [&](const render::Material& x) { return x.name == m.material; }))
        << m.name << " uses a material the scene defines: " << m.material;
  }
  EXPECT_TRUE(s.sun.enabled);
  EXPECT_EQ(s.environment.type, render::Environment::Type::kSky);
  ASSERT_EQ(s.prototypes.size(), 1u);
  EXPECT_FALSE(p.plan_from_cache());
  EXPECT_TRUE(Production(tiny_shot(), dir.path).plan_from_cache()) << "planned once";
}

// The scene of a frame depends on the frame alone: built twice, in any order, byte-equal.
TEST(Production, AFramesSceneIsAPureFunctionOfTheFrame) {
  TempDir dir;
  const Production p(tiny_shot(), dir.path);
  const render::Scene a = p.scene(9);
  (void)p.scene(3);
  const render::Scene b = Production(tiny_shot(), dir.path).scene(9);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t m = 0; m < a.meshes.size(); ++m)
    for (std::size_t s = 0; s < a.meshes[m].positions.size(); ++s)
      ASSERT_EQ(0, std::memcmp(a.meshes[m].positions[s].data(), b.meshes[m].positions[s].data(),
                               a.meshes[m].positions[s].size() * sizeof(render::Vec3)));
  EXPECT_EQ(0, std::memcmp(&a.camera, &b.camera, sizeof a.camera));
}

// The follow camera keeps the lion in the middle of the frame, and focuses on it.
TEST(Production, FollowCameraFramesTheLion) {
  TempDir dir;
  const Production p(tiny_shot(), dir.path);
  for (int frame : p.all_frames()) {
    if (frame % 5 != 0) continue;
    const render::Scene s = p.scene(frame);
    render::Vec3 centre{0, 0, 0};
    std::size_t n = 0;
    for (const render::Mesh& m : s.meshes)
      for (const render::Vec3& v : m.positions[0])
        centre = centre + v, ++n;
    centre = centre * (1.0f / float(n));
    const render::Vec3 local = s.camera.camera_to_world.inverse().point(centre);
    ASSERT_LT(local.z, 0.0f) << "in front of the camera, frame " << frame;
    const float vfov_tan = 0.5f * s.camera.sensor_height_mm / s.camera.focal_length_mm;
    EXPECT_LT(std::fabs(local.y / -local.z), 0.5f * vfov_tan) << "frame " << frame;
    EXPECT_LT(std::fabs(local.x / -local.z), 0.5f * vfov_tan * 16 / 9) << "frame " << frame;
    EXPECT_NEAR(s.camera.focus_distance, -local.z, 0.6f) << "focus on the lion, frame " << frame;
  }
}

TEST(Production, FixedCameraAndNoMotionBlur) {
  TempDir dir;
  const Production p(
      tiny_shot(R"(, "camera": {"mode": "fixed", "position": [0, -8, 3], "look_at": [0, 0, 1]})",
                R"({"width": 64, "height": 36, "motion_steps": 1})"),
      dir.path);
  const render::Scene s = p.scene(2);
  const render::Vec3 eye = s.camera.camera_to_world.point({0, 0, 0});
  EXPECT_NEAR(eye.x, 0.0f, 1e-5f);
  EXPECT_NEAR(eye.y, 3.0f, 1e-5f) << "z up in the shot is y up in the renderer";
  EXPECT_NEAR(eye.z, 8.0f, 1e-5f);
  for (const render::Mesh& m : s.meshes)
    EXPECT_EQ(m.positions.size(), 1u);
  EXPECT_EQ(s.camera.shutter_close, s.camera.shutter_open);
}

}  // namespace
}  // namespace liondance::pipeline

namespace liondance::pipeline {
namespace {

double mean_beauty(const render::Scene& scene, render::RenderSettings s) {
  s.threads = 2;
  const render::RenderResult r = render::render(scene, s);
  const std::vector<float>& px = r.film.layer("beauty").pixels;
  double sum = 0;
  for (std::size_t i = 0; i < px.size(); i += 4)
    sum += px[i] + px[i + 1] + px[i + 2];
  return sum / double(px.size() / 4);
}

// A lamp is an emitter the path tracer finds: in a night shot (no sun, no sky) the frame is
// black without it and lit with it.
TEST(Production, LampsLightANightShot) {
  TempDir dir;
  const std::string night = R"(, "lighting": {"sun": {"enabled": false}, "sky": {"type": "none"})";
  const Production dark(tiny_shot(night + "}"), dir.path);
  const Production lit(
      tiny_shot(night +
                R"(, "lamps": [{"position": [2, -2, 3], "radius": 0.2, "intensity": 50}]})"),
      dir.path);
  const render::Scene with = lit.scene(3);
  ASSERT_EQ(with.prototypes.size(), 1u);
  EXPECT_EQ(with.prototypes[0]->meshes.back().name, "stage/lamp0");
  EXPECT_EQ(mean_beauty(dark.scene(3), dark.settings(3, 2)), 0.0);
  EXPECT_GT(mean_beauty(with, lit.settings(3, 2)), 0.01);
}

}  // namespace
}  // namespace liondance::pipeline

namespace liondance::pipeline {
namespace {

// The cached search rebuilds the same performance bit for bit: every pose of every frame and
// every mesh vertex of the frame's scene are equal to the searched one's.
TEST(Production, CachedAnimationIsBitwiseTheSearchedOne) {
  TempDir dir;
  const Production searched(tiny_shot(), dir.path);
  EXPECT_FALSE(searched.performance_from_cache());
  const Production cached(tiny_shot(), dir.path);
  EXPECT_TRUE(cached.performance_from_cache());
  for (int frame : searched.all_frames()) {
    if (frame % 3 != 0) continue;
    const render::Scene a = searched.scene(frame), b = cached.scene(frame);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m)
      for (std::size_t s = 0; s < a.meshes[m].positions.size(); ++s)
        ASSERT_EQ(0, std::memcmp(a.meshes[m].positions[s].data(), b.meshes[m].positions[s].data(),
                                 a.meshes[m].positions[s].size() * sizeof(render::Vec3)))
            << "frame " << frame << " mesh " << a.meshes[m].name;
    ASSERT_EQ(0, std::memcmp(&a.camera, &b.camera, sizeof a.camera)) << "frame " << frame;
  }
  // A cache file that does not parse or does not fit is replaced, not trusted.
  for (const auto& e : std::filesystem::directory_iterator(dir.path))
    if (e.path().filename().string().rfind("performance-", 0) == 0)
      std::ofstream(e.path(), std::ios::trunc) << "liondance-performance junk 1 1\n";
  EXPECT_FALSE(Production(tiny_shot(), dir.path).performance_from_cache());
  EXPECT_TRUE(Production(tiny_shot(), dir.path).performance_from_cache());
}

}  // namespace
}  // namespace liondance::pipeline
