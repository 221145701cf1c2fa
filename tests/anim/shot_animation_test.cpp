// The shot file's animation section: lion.rhythm, lion.characters, fps; errors name the file,
// the JSON pointer and the line.

#include <gtest/gtest.h>

#include <string>

#include "shot/shot.h"

namespace liondance::shot {
namespace {

// Four piles on lines 2-3; with `top_extra` (one line) the lion is on line 5, else line 4, and
// `lion_extra` starts a new line after it.
std::string shot_with(const std::string& lion_extra, const std::string& top_extra = "") {
  return "{\n"
         "  \"piles\": [{\"x\": 0, \"y\": 0, \"height\": 1}, {\"x\": 0, \"y\": 0.5, \"height\": "
         "1},\n"
         "            {\"x\": 1, \"y\": 0, \"height\": 1}, {\"x\": 1, \"y\": 0.5, \"height\": "
         "1}],\n" +
         top_extra + "  \"lion\": {\"start\": [3, 2, 1, 0], \"goal\": [3, 2, 1, 0]" + lion_extra +
         "}\n}\n";
}

TEST(ShotAnimation, DefaultsWhenAbsent) {
  const Shot s = parse_shot(shot_with(""), "a.json");
  EXPECT_EQ(s.animation.fps, 24.0);
  EXPECT_EQ(s.animation.rhythm.bpm, anim::Rhythm{}.bpm);
  EXPECT_TRUE(s.animation.characters.empty());
}

TEST(ShotAnimation, ReadsRhythmFpsAndCharacters) {
  const Shot s = parse_shot(
      shot_with(
          ",\n    \"rhythm\": {\"bpm\": 120, \"beats_per_step\": 1.5, \"exaggeration\": 1.8},\n"
          "    \"characters\": {\"dancer\": {\"asset\": \"me.glb\", \"joint_map\": "
          "{\"Hips\": \"pelvis\"}},\n"
          "                   \"costume\": \"/abs/lion.glb\"}",
          "  \"fps\": 30,\n"),
      "dir/a.json");
  EXPECT_EQ(s.animation.fps, 30.0);
  EXPECT_EQ(s.animation.rhythm.bpm, 120.0);
  EXPECT_EQ(s.animation.rhythm.beats_per_step, 1.5);
  EXPECT_EQ(s.animation.rhythm.exaggeration, 1.8);
  ASSERT_EQ(s.animation.characters.size(), 2u);
  const CharacterInput& d = s.animation.characters.at("dancer");
  EXPECT_EQ(d.asset, "me.glb");
  EXPECT_EQ(d.joint_map.at("Hips"), "pelvis");
  EXPECT_EQ(d.pointer, "/lion/characters/dancer/asset");
  EXPECT_EQ(d.line, 7);
  EXPECT_EQ(s.resolve(d.asset), std::filesystem::path("dir/me.glb"));
  EXPECT_EQ(s.resolve(s.animation.characters.at("costume").asset),
            std::filesystem::path("/abs/lion.glb"));
}

void expect_error(const std::string& text, const std::string& pointer, int line,
                  const std::string& words) {
  try {
    parse_shot(text, "bad.json");
    FAIL() << "accepted: " << text;
  } catch (const ShotError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.pointer(), pointer) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(ShotAnimation, BadFieldsNamePointerAndLine) {
  expect_error(shot_with(",\n    \"rhythm\": {\"bpm\": -5}"), "/lion/rhythm/bpm", 5, "positive");
  expect_error(shot_with(",\n    \"rhythm\": {\"exaggeration\": 3}"), "/lion/rhythm/exaggeration",
               5, "[0, 2]");
  expect_error(shot_with(",\n    \"rhythm\": 4"), "/lion/rhythm", 5, "expected an object");
  expect_error(shot_with("", "  \"fps\": 0,\n"), "/fps", 4, "positive");
  expect_error(shot_with(",\n    \"characters\": {\"horse\": \"h.glb\"}"), "/lion/characters/horse",
               5, "unknown character");
  expect_error(shot_with(",\n    \"characters\": {\"costume\": {}}"),
               "/lion/characters/costume/asset", 5, "missing required field");
  expect_error(shot_with(",\n    \"characters\": {\"costume\": {\"asset\": \"c.glb\",\n"
                         "      \"joint_map\": {\"a\": 3}}}"),
               "/lion/characters/costume/joint_map/a", 6, "expected a string");
  expect_error(
      shot_with(",\n    \"characters\": {\"dancer\": \"d.glb\", \"head_dancer\": \"h.glb\"}"),
      "/lion/characters/dancer", 5, "not both");
}

}  // namespace
}  // namespace liondance::shot
