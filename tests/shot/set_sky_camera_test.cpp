// The set (set.floor, set.backdrop), the physical sky (lighting.sky preetham) and the keyed
// camera (camera.keys, camera.focus): read, defaulted, and refused naming pointer and line.

#include <gtest/gtest.h>

#include <string>

#include "shot/shot.h"

namespace liondance::shot {
namespace {

Shot with(const std::string& fields) {
  return parse_shot("{\"layout\": {\"kind\": \"grid\"},\n" + fields + "\n}\n", "s.json");
}

// The first problem of a bad file, as "line pointer: problem".
std::string problem_of(const std::string& fields) {
  try {
    with(fields);
  } catch (const ShotError& e) {
    return std::to_string(e.line()) + " " + e.pointer() + ": " + e.problem();
  }
  return "no problem";
}

TEST(ShotSet, DefaultsArePlainFloorAndNoBackdrop) {
  const Shot s = parse_shot(R"({"layout": {}})", "none.json");
  EXPECT_EQ(s.set.floor.type, FloorInput::Type::kPlain);
  EXPECT_FALSE(s.set.floor.colour);
  EXPECT_EQ(s.set.backdrop.type, BackdropInput::Type::kNone);
}

TEST(ShotSet, ReadsFloorAndBackdrop) {
  const Shot s = with(R"("set": {"floor": {"type": "wood", "board_width": 0.1},
  "backdrop": {"type": "cyclorama", "colour": [0.1, 0.2, 0.3], "height": 4,
               "azimuth_degrees": 90}})");
  EXPECT_EQ(s.set.floor.type, FloorInput::Type::kWood);
  EXPECT_EQ(s.set.floor.board_width, 0.1);
  EXPECT_EQ(s.set.backdrop.type, BackdropInput::Type::kCyclorama);
  EXPECT_EQ(s.set.backdrop.colour, (std::array<double, 3>{0.1, 0.2, 0.3}));
  EXPECT_EQ(s.set.backdrop.height, 4);
  ASSERT_TRUE(s.set.backdrop.azimuth_degrees);
  EXPECT_EQ(*s.set.backdrop.azimuth_degrees, 90);
  EXPECT_EQ(
      with(R"("set": {"floor": {"type": "painted", "colour": [0.5, 0.1, 0.1]}})").set.floor.colour,
      (std::array<double, 3>{0.5, 0.1, 0.1}));
}

TEST(ShotSet, BadFieldsNameThePointerAndLine) {
  EXPECT_EQ(problem_of(R"("set": {"floor": {"type": "marble"}})"),
            "2 /set/floor/type: unknown floor \"marble\" (use plain, wood or painted)");
  EXPECT_EQ(problem_of("\"set\": {\n\"backdrop\": {\"colour\": [2, 0, 0]}}"),
            "3 /set/backdrop/colour/0: expected a number in [0, 1], got 2");
  EXPECT_EQ(problem_of(R"("set": {"backdrop": {"type": "curtain"}})"),
            "2 /set/backdrop/type: unknown backdrop \"curtain\" (use none, wall or cyclorama)");
  EXPECT_NE(problem_of(R"("set": {"flor": {}})").find("(did you mean \"floor\"?)"),
            std::string::npos);
}

TEST(ShotSky, PreethamWithTurbidity) {
  const Shot s = with(R"("lighting": {"sky": {"type": "preetham", "turbidity": 2.5}})");
  EXPECT_EQ(s.lighting.sky.type, SkyInput::Type::kPreetham);
  EXPECT_EQ(s.lighting.sky.turbidity, 2.5);
  const Shot m = with(R"("lighting": {"sky": {"type": "physical", "model": "preetham"}})");
  EXPECT_EQ(m.lighting.sky.type, SkyInput::Type::kPreetham);
  EXPECT_EQ(m.lighting.sky.turbidity, 3.0) << "the default";
}

TEST(ShotSky, BadTurbidityOrModelIsRefused) {
  EXPECT_EQ(problem_of(R"("lighting": {"sky": {"type": "preetham", "turbidity": 12}})"),
            "2 /lighting/sky/turbidity: expected a number in [1.7, 10], got 12");
  EXPECT_EQ(problem_of(R"("lighting": {"sky": {"type": "preetham", "turbidity": 1}})"),
            "2 /lighting/sky/turbidity: expected a number in [1.7, 10], got 1");
  EXPECT_EQ(problem_of(R"("lighting": {"sky": {"model": "hosek"}})"),
            "2 /lighting/sky/model: unknown sky model \"hosek\" (use preetham)");
}

const char* kKeys = R"("camera": {"keys": [
  {"time": 0, "position": [0, -8, 3], "look_at": [0, 0, 2]},
  {"time": 2.5, "position": [4, -8, 3], "look_at": [4, 0, 2]}
], "focus": "lion_head", "f_stop": 2.8})";

TEST(ShotCamera, KeysMakeAKeyedCamera) {
  const Shot s = with(kKeys);
  EXPECT_EQ(s.camera.mode, CameraInput::Mode::kKeyed);
  ASSERT_EQ(s.camera.keys.size(), 2u);
  EXPECT_EQ(s.camera.keys[1].time, 2.5);
  EXPECT_EQ(s.camera.keys[1].position, (std::array<double, 3>{4, -8, 3}));
  EXPECT_EQ(s.camera.focus, CameraInput::Focus::kLionHead);
  EXPECT_EQ(parse_shot(R"({"layout": {}})", "n.json").camera.focus, CameraInput::Focus::kLion);
}

TEST(ShotCamera, BadKeysAreRefused) {
  EXPECT_EQ(problem_of(R"("camera": {"keys": [{"time": 0, "position": [0, 0, 0],
    "look_at": [1, 0, 0]}]})"),
            "2 /camera/keys: expected at least 2 camera keys, got 1");
  EXPECT_EQ(problem_of(R"("camera": {"keys": [
  {"time": 1, "position": [0, -8, 3], "look_at": [0, 0, 2]},
  {"time": 1, "position": [4, -8, 3], "look_at": [4, 0, 2]}]})"),
            "4 /camera/keys/1/time: camera keys must be sorted by time: 1 does not come after 1");
  EXPECT_EQ(problem_of(R"("camera": {"keys": [
  {"time": 0, "position": [0, -8, 3], "look_at": [0, 0, 2]},
  {"time": 1, "position": [4, -8, NaN], "look_at": [4, 0, 2]}]})"),
            "4 /camera/keys/1/position/2: invalid JSON: JSON has no NaN; write a finite number");
  EXPECT_EQ(problem_of(R"("camera": {"keys": [
  {"time": 0, "position": [0, -8, 3], "look_at": [0, -8, 3]},
  {"time": 1, "position": [4, -8, 3], "look_at": [4, 0, 2]}]})"),
            "3 /camera/keys/0/look_at: look_at is the key's position");
  EXPECT_EQ(problem_of(R"("camera": {"mode": "keyed"})"),
            "2 /camera/keys: a keyed camera needs keys: at least 2 of them");
  EXPECT_EQ(problem_of(R"("camera": {"focus": "tail"})"),
            "2 /camera/focus: unknown focus \"tail\" (use lion or lion_head)");
  EXPECT_EQ(problem_of(R"("camera": {"focus": "lion", "focus_distance": 5})"),
            "2 /camera/focus: give focus (a tracked subject) or focus_distance (metres), not both");
}

}  // namespace
}  // namespace liondance::shot
