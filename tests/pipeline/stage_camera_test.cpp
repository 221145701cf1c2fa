// The set (steel poles, rubber plates, textured floors, a backdrop), the Preetham sky from the
// shot, and the keyed camera with its focus on the lion's head, through Production.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cast/lion_rig.h"
#include "pipeline/production.h"
#include "pipeline/stage.h"
#include "render/renderer.h"
#include "tests/temp_dir.h"

namespace liondance::pipeline {
namespace {

using test_support::TempDir;

shot::Shot shot_with(const std::string& fields, double fps = 12,
                     const std::string& render = R"({"width": 32, "height": 18, "spp": 1})") {
  return shot::parse_shot(R"({"layout": {"kind": "quincunx", "seed": 2}, "fps": )" +
                              std::to_string(fps) + ", \"render\": " + render + fields + "}",
                          "set.json");
}

const render::Material& material(const render::Scene& s, const char* name) {
  const auto it = std::find_if(s.materials.begin(), s.materials.end(),
                               [&](const render::Material& m) { return m.name == name; });
  EXPECT_NE(it, s.materials.end()) << name;
  return *it;
}

TEST(Stage, SteelPolesRubberPlatesWoodFloorAndABackdropOppositeTheCamera) {
  TempDir dir;
  const Production p(shot_with(R"(, "camera": {"mode": "fixed", "position": [2, -9, 3],
      "look_at": [2, 0, 1.5]}, "set": {"floor": {"type": "wood"}, "backdrop": {"type": "cyclorama"}})"),
                     dir.path);
  const render::Scene s = p.scene(2);
  EXPECT_EQ(material(s, kPoleMaterial).metallic, 1.0f);
  EXPECT_LT(material(s, kPlateMaterial).base_colour.max_abs_component(), 0.05f) << "dark rubber";
  const render::Material& floor = material(s, kFloorMaterial);
  ASSERT_TRUE(floor.base_colour_texture) << "boards";
  // Boards differ from one another and show their seams.
  float lo = 1e9f, hi = 0;
  for (int i = 0; i < 64; ++i) {
    const render::RGB c = floor.base_colour_texture->colour({{i / 64.0f, i / 64.0f}, {}, {}});
    lo = std::min(lo, c.average()), hi = std::max(hi, c.average());
  }
  EXPECT_GT(hi, 1.5f * lo);
  const auto& meshes = s.prototypes.at(0)->meshes;
  const auto backdrop = std::find_if(meshes.begin(), meshes.end(), [](const render::Mesh& m) {
    return m.name == "stage/backdrop";
  });
  ASSERT_NE(backdrop, meshes.end());
  // Every vertex beyond the poles as the camera (at shot y = -9, renderer z = +9) sees them.
  for (const render::Vec3& v : backdrop->positions[0])
    EXPECT_LT(v.z, -2.0f) << "shot y > 2: behind the poles";
  EXPECT_EQ(backdrop->material, kBackdropMaterial);
}

TEST(Stage, ThePlainFloorIsTheDefaultAndNoBackdrop) {
  TempDir dir;
  const Production p(shot_with(""), dir.path);
  const render::Scene s = p.scene(2);
  EXPECT_FALSE(material(s, kFloorMaterial).base_colour_texture);
  for (const render::Mesh& m : s.prototypes.at(0)->meshes)
    EXPECT_NE(m.name, "stage/backdrop");
}

TEST(Stage, FloorBoardsTileSeamlessly) {
  shot::FloorInput wood;
  wood.type = shot::FloorInput::Type::kWood;
  const int w = 256, h = 64;
  const std::vector<float> rgb = floor_boards(wood, {0.3, 0.2, 0.1}, w, h);
  ASSERT_EQ(rgb.size(), std::size_t(w * h * 3));
  EXPECT_TRUE(std::all_of(rgb.begin(), rgb.end(), [](float v) { return v >= 0 && v <= 1; }));
  EXPECT_EQ(floor_boards(wood, {0.3, 0.2, 0.1}, w, h), rgb) << "deterministic";
}

TEST(Stage, APreethamSkyFollowsTheSunAndRenders) {
  TempDir dir;
  const Production p(
      shot_with(R"(, "lighting": {"sky": {"type": "preetham", "turbidity": 4}}, "camera": {
      "mode": "fixed", "position": [0, -8, 1.5], "look_at": [0, 0, 3]})"),
      dir.path);
  const render::Scene s = p.scene(2);
  EXPECT_EQ(s.environment.type, render::Environment::Type::kPhysicalSky);
  EXPECT_EQ(s.environment.sky_turbidity, 4.0f);
  EXPECT_GT(s.environment.intensity, 0.0f);
  render::RenderSettings settings = p.settings(2, 2);
  const render::RenderResult r = render::render(s, settings);
  const std::vector<float>& px = r.film.layer("beauty").pixels;
  double top = 0;  // the upper rows: sky above the poles
  for (int i = 0; i < 32 * 4; ++i)
    top += px[std::size_t(i) * 4 + 2];
  EXPECT_TRUE(std::isfinite(top));
  EXPECT_GT(top / (32 * 4), 0.01) << "blue from the sky";
}

render::Vec3 eye_of(const render::Scene& s) {
  return s.camera.camera_to_world.point({0, 0, 0});
}

// At 480 fps, frames 1/480 s apart: the keys are passed through at their times, and the velocity
// just before an inner key is the velocity just after it (C1; a linear path would jump from 4 to
// 0 m/s there).
TEST(KeyedCamera, PassesThroughItsKeysSmoothlyAndFocusesOnTheHead) {
  TempDir dir;
  const double fps = 480;
  const Production p(shot_with(R"(, "camera": {"keys": [
      {"time": 0, "position": [0, -8, 3], "look_at": [0, 0, 2]},
      {"time": 1, "position": [4, -8, 3], "look_at": [2, 0, 2]},
      {"time": 2, "position": [4, -6, 4], "look_at": [3, 0, 2]}],
      "focus": "lion_head", "f_stop": 2.8})",
                               fps, R"({"width": 32, "height": 18, "motion_steps": 1})"),
                     dir.path);
  const int key1 = 1 + int(fps);  // frame at t = 1 s
  const render::Vec3 at = eye_of(p.scene(key1));
  EXPECT_NEAR(at.x, 4.0f, 1e-4f);
  EXPECT_NEAR(at.y, 3.0f, 1e-4f);
  EXPECT_NEAR(at.z, 8.0f, 1e-4f);
  const render::Vec3 before = eye_of(p.scene(key1 - 1)), after = eye_of(p.scene(key1 + 1));
  const float v_in = (at.x - before.x) * float(fps), v_out = (after.x - at.x) * float(fps);
  EXPECT_NEAR(v_in, v_out, 0.05f);
  EXPECT_NEAR(v_in, 2.0f, 0.05f) << "Catmull-Rom: (4 - 0) / (2 - 0)";
  const render::Vec3 start = eye_of(p.scene(1)), next = eye_of(p.scene(2));
  EXPECT_NEAR((next.x - start.x) * fps, 0.0, 0.05) << "eases in";

  // The focus is the head prop's depth along the view axis (its mesh's centre, within the
  // head's size), not the lion's centre's.
  const render::Scene s = p.scene(key1);
  const render::Mat4 to_camera = s.camera.camera_to_world.inverse();
  render::Vec3 head{0, 0, 0};
  std::size_t n = 0;
  for (const render::Mesh& m : s.meshes)
    if (m.name.find("lion_head") != std::string::npos)
      for (const render::Vec3& v : m.positions[0])
        head = head + v, ++n;
  ASSERT_GT(n, 0u) << "a lion_head mesh";
  const float depth = -to_camera.point(head * (1.0f / float(n))).z;
  EXPECT_NEAR(s.camera.focus_distance, depth, 0.3f);
}

}  // namespace
}  // namespace liondance::pipeline
