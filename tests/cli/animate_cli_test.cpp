// `liondance animate` and `liondance assets`, run as a user would: exit codes, outputs, and
// bad shot fields reported with file, JSON pointer and line.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.h"

namespace {

using namespace liondance::cli_test;

// A 2 x 6 grid, 0.5 m apart; the lion walks two columns. Line 5 holds the lion's extras.
std::string shot(const std::string& lion_extra = "") {
  std::string piles;
  for (int c = 0; c < 6; ++c)
    for (int r = 0; r < 2; ++r)
      piles += std::string(piles.empty() ? "" : ", ") + "{\"x\": " + std::to_string(0.5 * c) +
               ", \"y\": " + std::to_string(0.5 * r) + ", \"height\": 1.2}";
  return "{\n  \"piles\": [" + piles +
         "],\n"
         "  \"lion\": {\n"
         "    \"start\": [5, 4, 1, 0], \"goal\": [9, 8, 5, 4]" +
         lion_extra + "\n  }\n}\n";
}

TEST(CliAnimate, WritesGlbReportAndContactSheet) {
  TempDir dir;
  std::ofstream(dir / "shot.json") << shot();
  Result r = run(dir.path(), {"animate", "shot.json", "--glb", "shot.glb", "--contact-sheet",
                              "sheet.png", "--sheet-frames", "3", "--fps", "12"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const std::string glb = read_file(dir / "shot.glb");
  ASSERT_GT(glb.size(), 1000u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  const std::string png = read_file(dir / "sheet.png");
  ASSERT_GT(png.size(), 100u);
  EXPECT_EQ(png.substr(1, 3), "PNG");

  r = run(dir.path(), {"animate", "shot.json", "--json", "--fps", "12"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("fps"), 12.0);
  EXPECT_GT(j.at("frames").get<int>(), 10);
  const double stretch = j.at("costume_stretch").at("max_ratio").get<double>();
  EXPECT_GT(stretch, 1.0);
  EXPECT_LT(stretch, 2.5);
  EXPECT_TRUE(j.at("quality").contains("planted_slide_mm"));

  r = run(dir.path(), {"animate", "shot.json", "--report", "--fps", "12"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "cloth stretch max")) << r.out;
  EXPECT_TRUE(contains(r.out, "planted foot slide")) << r.out;
}

// What issue 25 asks a competition set at real spacing to show: the lion crosses it with
// jumps, the performance holds together (hands on the belt, no IK failure, planted feet still,
// no foot in a pile), and the contact sheet shows a jump in the air.
void expect_real_set_held_together(const std::string& seed) {
  TempDir dir;
  Result r = run(dir.path(), {"piles", "--layout", "competition", "--spacing", "real", "--seed",
                              seed, "-o", "real.json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  r = run(dir.path(), {"plan", "real.json", "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const nlohmann::json plan = nlohmann::json::parse(r.out);
  int jumps = 0;
  for (const nlohmann::json& m : plan.at("moves")) {
    const std::string kind = m.at("kind");
    EXPECT_TRUE(kind == "step" || kind == "jump" || kind == "lion_jump" || kind == "pivot") << kind;
    jumps += kind == "jump" || kind == "lion_jump";
  }
  EXPECT_GT(jumps, 0) << r.out;

  r = run(dir.path(), {"animate", "real.json", "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const nlohmann::json q = nlohmann::json::parse(r.out).at("quality");
  EXPECT_EQ(q.at("ik_failures").get<int>(), 0) << q.dump();
  EXPECT_EQ(q.at("limit_violations").get<int>(), 0) << q.dump();
  EXPECT_EQ(q.at("grip_off_fraction").get<double>(), 0.0) << q.dump();
  EXPECT_LE(q.at("planted_slide_mm").get<double>(), 1.0) << q.dump();
  EXPECT_LE(q.at("penetration_mm").get<double>(), 1.0) << q.dump();

  r = run(dir.path(),
          {"animate", "real.json", "--contact-sheet", "sheet.png", "--sheet-frames", "5"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "(a jump in the air at t ")) << r.out;
  EXPECT_EQ(read_file(dir / "sheet.png").substr(1, 3), "PNG");
}

// Seed 3 is the default shot's set (scenes/default.json).
TEST(CliAnimate, ACompetitionSetAtRealSpacingIsCrossedWithJumpsHeldTogether) {
  expect_real_set_held_together("3");
}

// Seed 1 jumps onto and off a pole 0.68 m above its neighbour at the crest: the hardest set of
// the first sixteen for the grip (docs/anim.md, Status).
TEST(CliAnimate, RealSpacingSeed1HoldsTheBeltOverTheCrest) {
  expect_real_set_held_together("1");
}

TEST(CliAnimate, BadFieldsExit2WithFilePointerAndLine) {
  TempDir dir;
  struct Case {
    std::string extra, expect;
  } cases[] = {
      {",\n    \"rhythm\": {\"bpm\": 0}", "shot.json:5: /lion/rhythm/bpm"},
      {",\n    \"rhythm\": {\"exaggeration\": 2.5}", "shot.json:5: /lion/rhythm/exaggeration"},
      {",\n    \"characters\": {\"costume\": \"missing.glb\"}",
       "shot.json:5: /lion/characters/costume: character asset not found"},
      {",\n    \"characters\": {\"dancer\": {\"asset\": \"bad.glb\"}}",
       "shot.json:5: /lion/characters/dancer/asset"},
      {",\n    \"characters\": {\"dancer\": {\"asset\": \"dancer.glb\", \"joint_map\": "
       "{\"pelvis\": \"nose\"}}}",
       "shot.json:5: /lion/characters/dancer/asset"},
  };
  std::ofstream(dir / "bad.glb") << "not a gltf file";
  Result made = run(dir.path(), {"assets", "--out", "."});
  ASSERT_EQ(made.code, 0) << describe(made);
  for (const Case& c : cases) {
    std::ofstream(dir / "shot.json") << shot(c.extra);
    Result r = run(dir.path(), {"animate", "shot.json"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_TRUE(contains(r.err, c.expect)) << c.expect << "\n" << describe(r);
  }
  std::ofstream(dir / "shot.json") << shot();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"animate", "shot.json", "--fps", "0"},
        std::vector<std::string>{"animate", "shot.json", "--interpolation", "step"},
        std::vector<std::string>{"animate", "missing.json"}}) {
    Result r = run(dir.path(), args);
    EXPECT_EQ(r.code, 2) << describe(r);
  }
}

TEST(CliAnimate, UserCharacterWithJointMap) {
  TempDir dir;
  Result made = run(dir.path(), {"assets", "--out", "."});
  ASSERT_EQ(made.code, 0) << describe(made);
  // The generated dancer, mapped explicitly (identity map) for both dancers.
  std::ofstream(dir / "shot.json") << shot(
      ",\n    \"characters\": {\"dancer\": {\"asset\": \"dancer.glb\", \"joint_map\": "
      "{\"pelvis\": \"pelvis\", \"l_knee\": \"l_knee\"}}}");
  Result r = run(dir.path(), {"animate", "shot.json", "--fps", "6", "--glb", "user.glb"});
  EXPECT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(fs::exists(dir / "user.glb"));
}

TEST(CliAssets, WritesBothAssets) {
  TempDir dir;
  Result r = run(dir.path(), {"assets", "--out", "assets"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_EQ(read_file(dir / "assets" / "dancer.glb").substr(0, 4), "glTF");
  EXPECT_EQ(read_file(dir / "assets" / "lion_costume.glb").substr(0, 4), "glTF");
}

}  // namespace
