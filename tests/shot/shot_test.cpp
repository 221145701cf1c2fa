#include "shot/shot.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "shot/pile_overlaps.h"

namespace liondance::shot {
namespace {

// Line numbers in the comments are the ones the tests below expect.
const std::string kBase = R"({
  "piles": [
    {"x": 0.0, "y": 0.0, "height": 1.0},
    {"x": 0.0, "y": 0.5, "height": 1.0},
    {"x": 1.0, "y": 0.0, "height": 1.2, "radius": 0.2},
    {"x": 1.0, "y": 0.5, "height": 1.2}
  ],
  "lion": {
    "start": [3, 2, 1, 0],
    "goal": [3, 2, 1, 0]
  }
}
)";
// line 1  {
// line 3  pile 0      line 4  pile 1      line 5  pile 2      line 6  pile 3
// line 7  ]           line 8  "lion"      line 9  start       line 10 goal
// line 11 }           line 12 }

// kBase with the first occurrence of `from` replaced by `to` (which must be there).
std::string edit(const std::string& from, const std::string& to, std::string text = kBase) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test input lacks: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The ShotError that parsing `text` throws; fails the test when it parses.
ShotError error_of(const std::string& text) {
  try {
    parse_shot(text, "t.json");
  } catch (const ShotError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ShotError for:\n" << text;
  return ShotError("", "<no error>", -1, "");
}

#define EXPECT_SHOT_ERROR(text, expected_pointer, expected_line) \
  do {                                                           \
    ShotError e_ = error_of(text);                               \
    EXPECT_EQ(e_.pointer(), expected_pointer) << e_.what();      \
    EXPECT_EQ(e_.line(), expected_line) << e_.what();            \
    EXPECT_EQ(e_.file(), "t.json");                              \
  } while (0)

TEST(ParseShot, MinimalFileTakesDefaults) {
  Shot shot = parse_shot(kBase, "t.json");
  EXPECT_EQ(shot.file, "t.json");
  const PlannerInput& in = shot.planner;
  ASSERT_EQ(in.piles.size(), 4u);
  EXPECT_DOUBLE_EQ(in.piles[1].y, 0.5);
  EXPECT_DOUBLE_EQ(in.piles[2].x, 1.0);
  EXPECT_DOUBLE_EQ(in.piles[2].height, 1.2);
  EXPECT_DOUBLE_EQ(in.piles[2].radius, 0.2);
  EXPECT_DOUBLE_EQ(in.piles[0].radius, planner::Pile{}.radius);
  EXPECT_EQ(in.start, (planner::Configuration{{3, 2, 1, 0}}));
  EXPECT_EQ(in.goal, (planner::Configuration{{3, 2, 1, 0}}));

  const planner::Limits d;
  EXPECT_EQ(in.limits.max_step, d.max_step);
  EXPECT_EQ(in.limits.max_step_up, d.max_step_up);
  EXPECT_EQ(in.limits.max_step_down, d.max_step_down);
  EXPECT_EQ(in.limits.min_spread, d.min_spread);
  EXPECT_EQ(in.limits.max_spread, d.max_spread);
  EXPECT_EQ(in.limits.max_height_gap, d.max_height_gap);
  EXPECT_EQ(in.limits.min_separation, kShotMinSeparation);  // closer for shots
  EXPECT_LT(kShotMinSeparation, d.min_separation);
  // The costume's length bounds the separation, and the grip (L7) is on: both from the
  // performers the animator poses.
  EXPECT_EQ(in.limits.max_separation, planner::costume_separation(planner::Troupe{}));
  EXPECT_TRUE(in.limits.grip.enabled());
  EXPECT_FALSE(d.grip.enabled());
  EXPECT_EQ(in.limits.max_jump, d.max_jump);
  EXPECT_EQ(in.limits.shared_plate_radius, d.shared_plate_radius);
  EXPECT_TRUE(std::isinf(in.limits.max_swing_lift));
  const planner::CostWeights c = shot_costs();
  EXPECT_EQ(in.costs.step, c.step);
  EXPECT_EQ(in.costs.distance, c.distance);
  EXPECT_EQ(in.costs.climb, c.climb);
  EXPECT_EQ(in.costs.posture, c.posture);
  EXPECT_EQ(in.costs.connection, 0.0);  // the grip is a hard condition: no soft term needed
}

// The lion's jump lag is given once, in the limits, and the animator flies with the lag the
// planner checked the flight with.
TEST(ParseShot, TheLionJumpLagIsOneFieldForPlannerAndAnimator) {
  const Shot shot = parse_shot(edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0],
    "limits": {"lion_jump_lag": 0.3})"),
                               "t.json");
  EXPECT_EQ(shot.planner.limits.lion_jump_lag, 0.3);
  EXPECT_EQ(shot.animation.rhythm.lion_jump_lag, 0.3);
  EXPECT_SHOT_ERROR(edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0],
    "rhythm": {"lion_jump_lag": 0.3})"),
                    "/lion/rhythm/lion_jump_lag", 11);
}

TEST(ParseShot, ReadsEveryLimitAndCost) {
  std::string text = edit(R"("goal": [3, 2, 1, 0])", R"("goal": [0, 1, 2, 3],
    "limits": {"max_step": 1.1, "max_step_up": 0.4, "max_step_down": 0.7, "min_spread": 0.3,
               "max_spread": 0.9, "max_height_gap": 0.5, "min_separation": 0.8,
               "max_separation": 1.5, "max_swing_lift": 0.35, "max_jump": 1.7,
               "max_jump_up": 0.45, "max_jump_down": 0.9, "shared_plate_radius": 0.0,
               "grip": false},
    "costs": {"step": 0.2, "jump": 1.5, "lion_jump": 2.5, "distance": 2.0, "climb": 0.0,
              "posture": 0.3, "connection": 0.0})");
  PlannerInput in = parse_shot(text, "t.json").planner;
  EXPECT_EQ(in.goal, (planner::Configuration{{0, 1, 2, 3}}));
  EXPECT_DOUBLE_EQ(in.limits.max_step, 1.1);
  EXPECT_DOUBLE_EQ(in.limits.max_step_up, 0.4);
  EXPECT_DOUBLE_EQ(in.limits.max_step_down, 0.7);
  EXPECT_DOUBLE_EQ(in.limits.min_spread, 0.3);
  EXPECT_DOUBLE_EQ(in.limits.max_spread, 0.9);
  EXPECT_DOUBLE_EQ(in.limits.max_height_gap, 0.5);
  EXPECT_DOUBLE_EQ(in.limits.min_separation, 0.8);
  EXPECT_DOUBLE_EQ(in.limits.max_separation, 1.5);
  EXPECT_DOUBLE_EQ(in.limits.max_swing_lift, 0.35);
  EXPECT_DOUBLE_EQ(in.limits.max_jump, 1.7);
  EXPECT_DOUBLE_EQ(in.limits.max_jump_up, 0.45);
  EXPECT_DOUBLE_EQ(in.limits.max_jump_down, 0.9);
  EXPECT_EQ(in.limits.shared_plate_radius, 0.0);
  EXPECT_FALSE(in.limits.grip.enabled());
  EXPECT_DOUBLE_EQ(in.costs.step, 0.2);
  EXPECT_DOUBLE_EQ(in.costs.jump, 1.5);
  EXPECT_DOUBLE_EQ(in.costs.lion_jump, 2.5);
  EXPECT_DOUBLE_EQ(in.costs.distance, 2.0);
  EXPECT_DOUBLE_EQ(in.costs.climb, 0.0);
  EXPECT_DOUBLE_EQ(in.costs.posture, 0.3);
  EXPECT_DOUBLE_EQ(in.costs.connection, 0.0);
}

TEST(ParseShot, PartialLimitsKeepTheOtherDefaults) {
  std::string text =
      edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0], "limits": {"max_step": 0.9})");
  PlannerInput in = parse_shot(text, "t.json").planner;
  EXPECT_DOUBLE_EQ(in.limits.max_step, 0.9);
  EXPECT_EQ(in.limits.max_spread, planner::Limits{}.max_spread);
  EXPECT_EQ(in.costs.posture, planner::CostWeights{}.posture);
}

TEST(ParseShot, TopLevelTakesSchemaAndDescription) {
  const std::string text =
      edit(R"("piles": [)", R"("$schema": "../scenes/shot.schema.json", "description": "Figure 8",
  "piles": [)");
  EXPECT_EQ(parse_shot(text, "t.json").planner.piles.size(), 4u);
  EXPECT_SHOT_ERROR(edit(R"("piles": [)", R"("description": 8, "piles": [)"), "/description", 2);
}

// Every section refuses a field it does not know, naming the closest known one.
TEST(ShotErrors, UnknownFieldsSuggestTheClosestName) {
  struct Case {
    std::string text, pointer;
    int line;
    std::string problem;
  };
  const std::string lion_extra = R"("goal": [3, 2, 1, 0],
    )";
  auto in_lion = [&](const std::string& extra) {
    return edit(R"("goal": [3, 2, 1, 0])", lion_extra + extra);
  };
  const Case cases[] = {
      {edit(R"("piles": [)", R"("camra": {}, "piles": [)"), "/camra", 2,
       R"(unknown field "camra" (did you mean "camera"?))"},
      {edit(R"("piles": [)", R"("lightning": {}, "piles": [)"), "/lightning", 2,
       R"(unknown field "lightning" (did you mean "lighting"?))"},
      {edit(R"("height": 1.0},)", R"("height": 1.0, "radus": 0.2},)"), "/piles/0/radus", 3,
       R"(unknown field "radus" (did you mean "radius"?))"},
      {in_lion(R"("limits": {"max_stpe": 1})"), "/lion/limits/max_stpe", 11,
       R"(unknown field "max_stpe" (did you mean "max_step"?))"},
      {in_lion(R"("costs": {"postrue": 1})"), "/lion/costs/postrue", 11,
       R"(unknown field "postrue" (did you mean "posture"?))"},
      {in_lion(R"("rhythm": {"bmp": 120})"), "/lion/rhythm/bmp", 11,
       R"(unknown field "bmp" (did you mean "bpm"?))"},
      {in_lion(R"("limit": {})"), "/lion/limit", 11,
       R"(unknown field "limit" (did you mean "limits"?))"},
      {in_lion(R"("characters": {"costume": {"asset": "c.glb", "jointmap": {}}})"),
       "/lion/characters/costume/jointmap", 11,
       R"(unknown field "jointmap" (did you mean "joint_map"?))"},
      {in_lion(R"("characters": {"dancr": "d.glb"})"), "/lion/characters/dancr", 11,
       R"(unknown character "dancr" (did you mean "dancer"?))"},
      {edit(R"("piles": [)", R"("camera": {"azimuth": 10}, "piles": [)"), "/camera/azimuth", 2,
       R"(unknown field "azimuth" (did you mean "azimuth_degrees"?))"},
      {edit(R"("piles": [)", R"("render": {"SPP": 4}, "piles": [)"), "/render/SPP", 2,
       R"(unknown field "SPP" (did you mean "spp"?))"},
      {edit(R"("piles": [)", R"("lighting": {"lamps": [{"position": [0, 0, 1], "colr": [1, 1, 1]}]},
  "piles": [)"),
       "/lighting/lamps/0/colr", 2, R"(unknown field "colr" (did you mean "colour"?))"},
      // Nothing close: the known names instead.
      {edit(R"("height": 1.0},)", R"("height": 1.0, "z": 0},)"), "/piles/0/z", 3,
       R"(unknown field "z" (known: x, y, height, radius))"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    ShotError e = error_of(c.text);
    EXPECT_EQ(e.pointer(), c.pointer) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.problem(), c.problem);
    EXPECT_EQ(e.problems().size(), 1u) << e.what();
  }
  // A layout shot is as strict.
  EXPECT_SHOT_ERROR(R"({"layout": {"kind": "grid"}, "lion": {"rhythm": {"bpm": 90, "hold": 1}}})",
                    "/lion/rhythm/hold", 1);
}

TEST(ShotErrors, EveryProblemAtOnceInLineOrder) {
  const std::string text = R"({
  "piles": [
    {"x": 0.0, "y": 0.0, "height": -1.0},
    {"x": "a", "y": 0.5, "height": 1.0, "hieght": 2}
  ],
  "lion": {"start": [0, 1, 0, 7], "goal": [0, 1, 0, 1], "rhythm": {"bpm": 0}},
  "camra": {},
  "render": {"spp": 0, "width": 1.5},
  "lighting": {"sun": {"colour": [1, 1e38, 1]}}
}
)";
  ShotError e = error_of(text);
  // By line; within a line in the reader's order (unknown fields first).
  const std::vector<std::pair<std::string, int>> want = {
      {"/piles/0/height", 3}, {"/piles/1/hieght", 4},  {"/piles/1/x", 4},
      {"/lion/start/3", 6},   {"/lion/rhythm/bpm", 6}, {"/camra", 7},
      {"/render/width", 8},   {"/render/spp", 8},      {"/lighting/sun/colour/1", 9}};
  ASSERT_EQ(e.problems().size(), want.size()) << e.what();
  EXPECT_EQ(e.total(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(e.problems()[i].pointer, want[i].first) << i << "\n" << e.what();
    EXPECT_EQ(e.problems()[i].line, want[i].second) << i << "\n" << e.what();
  }
  // The accessors describe the first; the message has one problem a line.
  EXPECT_EQ(e.pointer(), "/piles/0/height");
  EXPECT_EQ(e.line(), 3);
  const std::string what = e.what();
  EXPECT_EQ(what.rfind("t.json:3: /piles/0/height: expected a non-negative number, got -1.0\n"
                       "t.json:4: /piles/1/hieght: unknown field \"hieght\" (did you mean "
                       "\"height\"?)\n",
                       0),
            0u)
      << what;
  EXPECT_NE(what.find("\nt.json:6: /lion/start/3: index out of range: 7, field has 2 piles\n"),
            std::string::npos)
      << what;
  EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), long(want.size() - 1)) << what;
}

TEST(ShotErrors, ProblemsThatFollowFromAnotherAreNotReported) {
  // A pile that could not be read is not checked for overlaps; the start is still checked
  // against the number of piles.
  ShotError e = error_of(edit(R"({"x": 0.0, "y": 0.5,)", R"({"x": 0.0, "y": "0.0",)"));
  EXPECT_EQ(e.problems().size(), 1u) << e.what();
  // Limits that could not be read generate no layout.
  e = error_of(R"({"layout": {"kind": "grid"}, "lion": {"limits": {"max_step": -1}}})");
  EXPECT_EQ(e.problems().size(), 1u) << e.what();
  EXPECT_EQ(e.pointer(), "/lion/limits/max_step");
  // A bad layout field generates none either; the lion's own start is still read.
  EXPECT_SHOT_ERROR(R"({"layout": {"kind": "competition", "spacing": "wide"}})", "/layout/spacing",
                    1);
  e = error_of(R"({"layout": {"kind": "grid", "count": 0}, "lion": {"start": [0, 1, 2]}})");
  ASSERT_EQ(e.problems().size(), 2u) << e.what();
  EXPECT_EQ(e.problems()[0].pointer, "/layout/count");
  EXPECT_EQ(e.problems()[1].pointer, "/lion/start");
}

TEST(ShotErrors, TwentyProblemsThenACount) {
  std::string piles;
  for (int i = 0; i < 25; ++i)
    piles += std::string(i ? ",\n" : "\n") + R"(  {"x": )" + std::to_string(i) +
             R"(, "y": 0, "height": -1})";
  const std::string text =
      "{\"piles\": [" + piles + "],\n\"lion\": {\"start\": [0, 1, 2, 3], \"goal\": [0, 1, 2, 3]}}";
  ShotError e = error_of(text);
  EXPECT_EQ(e.problems().size(), ShotError::kMaxReportedProblems);
  EXPECT_EQ(e.total(), 25u);
  EXPECT_EQ(e.problems().back().pointer, "/piles/19/height");
  const std::string what = e.what();
  EXPECT_EQ(what.substr(what.rfind('\n') + 1), "(and 5 more)") << what;
  EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 20) << what;
}

// Values the renderer could not represent are refused where they are written.
TEST(ShotErrors, ColoursAndPositionsStayRepresentable) {
  auto with = [](const std::string& section) {
    return edit(R"("piles": [)", section + R"(,
  "piles": [)");
  };
  struct Case {
    std::string section, pointer;
  };
  const Case refused[] = {
      {R"("lighting": {"sun": {"colour": [1, 1e38, 1]}})", "/lighting/sun/colour/1"},
      {R"("lighting": {"sun": {"colour": [10000.5, 1, 1]}})", "/lighting/sun/colour/0"},
      {R"("lighting": {"sky": {"zenith": [1, 1, 2e4]}})", "/lighting/sky/zenith/2"},
      {R"("lighting": {"sky": {"type": "uniform", "colour": [1e30, 1, 1]}})",
       "/lighting/sky/colour/0"},
      {R"("lighting": {"ground_colour": [1.5, 0.5, 0.5]})", "/lighting/ground_colour/0"},
      {R"("lighting": {"lamps": [{"position": [0, 0, 1], "colour": [1e38, 1, 1]}]})",
       "/lighting/lamps/0/colour/0"},
      {R"("lighting": {"lamps": [{"position": [0, 0, 1e300]}]})", "/lighting/lamps/0/position/2"},
      {R"("camera": {"mode": "fixed", "position": [1e308, 0, 0]})", "/camera/position/0"},
      {R"("camera": {"look_at": [0, -2e6, 0]})", "/camera/look_at/1"},
      {R"("camera": {"aim_offset": [0, 0, 1e308]})", "/camera/aim_offset/2"},
  };
  for (const Case& c : refused) {
    SCOPED_TRACE(c.section);
    EXPECT_SHOT_ERROR(with(c.section), c.pointer, 2);
  }
  EXPECT_NE(error_of(with(R"("lighting": {"sun": {"colour": [1, 1e38, 1]}})"))
                .problem()
                .find("[0, 10000]"),
            std::string::npos);
  // The bounds themselves are allowed.
  const Shot shot = parse_shot(with(R"("lighting": {"sun": {"colour": [10000, 0, 1]},
    "ground_colour": [1, 1, 1], "lamps": [{"position": [1e6, -1e6, 0]}]},
  "camera": {"mode": "fixed", "position": [-1e6, 0, 1e6], "aim_offset": [0, 1e6, 0]})"),
                               "t.json");
  EXPECT_EQ(shot.lighting.sun.colour[0], 1e4);
  EXPECT_EQ(shot.camera.position[2], 1e6);
}

TEST(ShotErrors, PilesStayWithinAMillionMetresAndSaneRadii) {
  EXPECT_SHOT_ERROR(edit(R"({"x": 0.0, "y": 0.5,)", R"({"x": 1e7, "y": 0.5,)"), "/piles/1/x", 4);
  EXPECT_SHOT_ERROR(edit(R"({"x": 0.0, "y": 0.5,)", R"({"x": 0.0, "y": -1e300,)"), "/piles/1/y", 4);
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2})", R"("height": 1e9})"), "/piles/3/height", 6);
  EXPECT_SHOT_ERROR(edit(R"("radius": 0.2)", R"("radius": 101)"), "/piles/2/radius", 5);
  EXPECT_SHOT_ERROR(edit(R"("radius": 0.2)", R"("radius": 1e-300)"), "/piles/2/radius", 5);
}

TEST(ParseShot, CrlfLineEndingsCountLines) {
  std::string text;
  for (char c : kBase) {
    if (c == '\n') text += '\r';
    text += c;
  }
  EXPECT_NO_THROW(parse_shot(text, "t.json"));
  EXPECT_SHOT_ERROR(edit("[3, 2, 1, 0]", "[3, 2, 9, 0]", text), "/lion/start/2", 9);
}

TEST(ShotErrors, MissingFieldsNameTheObjectThatLacksThem) {
  EXPECT_SHOT_ERROR(edit(R"("y": 0.5, "height": 1.0)", R"("y": 0.5)"), "/piles/1/height", 4);
  EXPECT_SHOT_ERROR(edit(R"({"x": 1.0, "y": 0.5, )", R"({"y": 0.5, )"), "/piles/3/x", 6);
  EXPECT_SHOT_ERROR(edit(R"(,
    "goal": [3, 2, 1, 0])",
                         ""),
                    "/lion/goal", 8);
  EXPECT_SHOT_ERROR(R"({"lion": {"start": [0, 0, 0, 0], "goal": [0, 0, 0, 0]}})", "/piles", 1);
  EXPECT_SHOT_ERROR(R"({
  "piles": [{"x": 0, "y": 0, "height": 1}]
})",
                    "/lion", 1);
  ShotError e = error_of(edit(R"("y": 0.5, "height": 1.0)", R"("y": 0.5)"));
  EXPECT_NE(std::string(e.what()).find("height"), std::string::npos);
}

TEST(ShotErrors, WrongTypes) {
  EXPECT_SHOT_ERROR(edit(R"({"x": 0.0, "y": 0.0,)", R"({"x": "0.0", "y": 0.0,)"), "/piles/0/x", 3);
  EXPECT_EQ(error_of(edit(R"({"x": 0.0, "y": 0.0,)", R"({"x": "0.0", "y": 0.0,)")).problem(),
            "expected a number, got a string");
  EXPECT_SHOT_ERROR(edit(R"("start": [3, 2, 1, 0])", R"("start": "3 2 1 0")"), "/lion/start", 9);
  EXPECT_SHOT_ERROR(edit(R"("start": [3, 2, 1, 0])", R"("start": [3, null, 1, 0])"),
                    "/lion/start/1", 9);
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2})", R"("height": true})"), "/piles/3/height", 6);
  EXPECT_SHOT_ERROR(R"([1, 2])", "", 1);
  EXPECT_SHOT_ERROR(R"({
  "piles": {"a": 1}, "lion": {"start": [0, 0, 0, 0], "goal": [0, 0, 0, 0]}})",
                    "/piles", 2);
  EXPECT_SHOT_ERROR(edit(R"({"x": 0.0, "y": 0.5, "height": 1.0},)", R"(7,)"), "/piles/1", 4);
  EXPECT_SHOT_ERROR(edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0], "limits": [])"),
                    "/lion/limits", 10);
  EXPECT_SHOT_ERROR(
      edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0], "costs": {"climb": "x"})"),
      "/lion/costs/climb", 10);
}

TEST(ParseShot, FurIsOnUnlessTheRenderTurnsItOff) {
  EXPECT_TRUE(parse_shot(kBase, "t.json").render.fur);
  const std::string off =
      edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0]}, "render": {"fur": false)");
  EXPECT_FALSE(parse_shot(off, "t.json").render.fur);
  EXPECT_SHOT_ERROR(
      edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0]}, "render": {"fur": "no")"),
      "/render/fur", 10);
}

TEST(ShotErrors, PileIndices) {
  ShotError e = error_of(edit("[3, 2, 1, 0]", "[3, 2, 25, 0]"));
  EXPECT_EQ(e.pointer(), "/lion/start/2");
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.problem(), "index out of range: 25, field has 4 piles");
  EXPECT_SHOT_ERROR(edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 4])"), "/lion/goal/3", 10);
  EXPECT_SHOT_ERROR(edit("[3, 2, 1, 0]", "[3, -1, 1, 0]"), "/lion/start/1", 9);
  EXPECT_SHOT_ERROR(edit("[3, 2, 1, 0]", "[3, 2, 1.5, 0]"), "/lion/start/2", 9);
  EXPECT_SHOT_ERROR(edit("[3, 2, 1, 0]", "[3, 2, 1, 1e999]"), "/lion/start/3", 9);
  // 2.0 is an integer written as a decimal: accepted.
  EXPECT_EQ(parse_shot(edit("[3, 2, 1, 0]", "[3, 2.0, 1, 0]"), "t.json").planner.start[1], 2u);
}

TEST(ShotErrors, ConfigurationsNeedExactlyFourLegs) {
  EXPECT_SHOT_ERROR(edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1])"), "/lion/goal", 10);
  EXPECT_SHOT_ERROR(edit("[3, 2, 1, 0]", "[3, 2, 1, 0, 1]"), "/lion/start", 9);
  EXPECT_SHOT_ERROR(edit("[3, 2, 1, 0]", "[]"), "/lion/start", 9);
}

TEST(ShotErrors, PileValues) {
  EXPECT_SHOT_ERROR(edit(R"("radius": 0.2)", R"("radius": -0.2)"), "/piles/2/radius", 5);
  EXPECT_EQ(error_of(edit(R"("radius": 0.2)", R"("radius": -0.2)")).problem(),
            "expected a positive number, got -0.2");
  EXPECT_SHOT_ERROR(edit(R"("radius": 0.2)", R"("radius": 0)"), "/piles/2/radius", 5);
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2, "radius")", R"("height": -0.1, "radius")"),
                    "/piles/2/height", 5);
  // Height zero is a plate on the ground: allowed.
  EXPECT_NO_THROW(parse_shot(edit(R"("height": 1.2, "radius")", R"("height": 0, "radius")"), "t"));
  EXPECT_SHOT_ERROR(R"({"piles": [], "lion": {"start": [0, 0, 0, 0], "goal": [0, 0, 0, 0]}})",
                    "/piles", 1);
}

TEST(ShotErrors, NonFiniteNumbers) {
  EXPECT_SHOT_ERROR(edit(R"({"x": 0.0, "y": 0.5,)", R"({"x": 0.0, "y": 1e999,)"), "/piles/1/y", 4);
  EXPECT_EQ(error_of(edit(R"({"x": 0.0, "y": 0.5,)", R"({"x": 0.0, "y": 1e999,)")).problem(),
            "expected a finite number, got 1e999");
  EXPECT_SHOT_ERROR(edit(R"({"x": 0.0, "y": 0.5,)", R"({"x": -1E+400, "y": 0.5,)"), "/piles/1/x",
                    4);
  EXPECT_SHOT_ERROR(edit(R"("goal": [3, 2, 1, 0])",
                         R"("goal": [3, 2, 1, 0],
    "limits": {"max_step": 1e999})"),
                    "/lion/limits/max_step", 11);
  // NaN and Infinity are not JSON: a syntax error, still located at the field.
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2})", R"("height": NaN})"), "/piles/3/height", 6);
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2})", R"("height": -Infinity})"), "/piles/3/height", 6);
  // Underflow is just zero.
  EXPECT_NO_THROW(parse_shot(edit(R"("y": 0.0,)", R"("y": 1e-999,)"), "t.json"));
}

TEST(ShotErrors, OverlappingPlatesNameBothPiles) {
  // Pile 3 at 0.3 m from pile 2 (radii 0.2 + 0.19).
  std::string text = edit(R"({"x": 1.0, "y": 0.5,)", R"({"x": 1.0, "y": 0.3,)");
  ShotError e = error_of(text);
  EXPECT_EQ(e.pointer(), "/piles/3");
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(e.problem().find("pile 3"), std::string::npos) << e.problem();
  EXPECT_NE(e.problem().find("pile 2"), std::string::npos) << e.problem();
  // The same position as another pile.
  EXPECT_SHOT_ERROR(edit(R"({"x": 0.0, "y": 0.5,)", R"({"x": 0.0, "y": 0.0,)"), "/piles/1", 4);
  // Touching plates are fine.
  EXPECT_NO_THROW(parse_shot(R"({"piles": [{"x": 0, "y": 0, "height": 1, "radius": 0.25},
    {"x": 0.5, "y": 0, "height": 1, "radius": 0.25}],
    "lion": {"start": [0, 1, 0, 1], "goal": [0, 1, 0, 1]}})",
                             "t.json"));
}

TEST(ShotErrors, OverlapCheckSeesAcrossCellsAndBigPlates) {
  // One large plate far from the origin swallowing a small one in the next grid cell.
  std::string text = R"({"piles": [
  {"x": 103.0, "y": 100.0, "height": 1, "radius": 2.0},
  {"x": 0, "y": 0, "height": 1},
  {"x": 104.5, "y": 100.0, "height": 1},
  {"x": 106.0, "y": 100.0, "height": 1}],
  "lion": {"start": [0, 1, 2, 3], "goal": [0, 1, 2, 3]}})";
  ShotError e = error_of(text);
  EXPECT_EQ(e.pointer(), "/piles/2");
  EXPECT_EQ(e.line(), 4);
}

// The level grids find what comparing every pair finds, over plates from 1 mm to 100 m.
TEST(PileOverlaps, SameAnswerAsEveryPair) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int overlapping = 0;
  for (int round = 0; round < 300; ++round) {
    planner::Piles piles;
    const double span = std::pow(10.0, 1 + 3 * unit(random));
    const int n = 2 + int(random() % 150);
    for (int i = 0; i < n; ++i) {
      planner::Pile p;
      p.x = span * unit(random);
      p.y = span * unit(random);
      p.radius = std::pow(10.0, -3 + 4 * std::pow(unit(random), 3)) * (round % 2 ? 1 : 0.1);
      p.radius = std::clamp(p.radius, detail::kMinPileRadius, detail::kMaxPileRadius);
      piles.push_back(p);
    }
    std::optional<std::pair<std::size_t, std::size_t>> want;
    for (std::size_t j = 0; j < piles.size() && !want; ++j)
      for (std::size_t i = 0; i < j && !want; ++i)
        if (std::hypot(piles[i].x - piles[j].x, piles[i].y - piles[j].y) <
            piles[i].radius + piles[j].radius)
          want = std::pair{j, i};
    EXPECT_EQ(detail::first_overlap(piles), want) << "round " << round;
    overlapping += want.has_value();
  }
  EXPECT_GT(overlapping, 50);
  EXPECT_LT(overlapping, 250);
}

// A large plate far off and 65,534 small ones packed in its grid cell took 14.6 s in a single
// grid of the largest plate's size; the levels keep each look to a few neighbours.
TEST(PileOverlaps, PackedSmallPlatesBesideALargeOne) {
  planner::Piles piles;
  piles.push_back({1e5, 1e5, 1.0, 100.0});
  const int side = 256;
  for (int i = 0; i < 65534; ++i)
    piles.push_back({(i % side) * 0.0021, (i / side) * 0.0021, 1.0, 0.001});
  EXPECT_FALSE(detail::first_overlap(piles));
  piles.push_back({1e5 + 150, 1e5, 1.0, 60.0});  // meets the large one
  EXPECT_EQ(detail::first_overlap(piles), (std::pair<std::size_t, std::size_t>{65535, 0}));
}

TEST(ShotErrors, LimitsAndCosts) {
  auto with = [](const std::string& extra) {
    return edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0],
)" + extra);
  };
  ShotError e = error_of(with(R"(    "limits": {"max_step_up": 0.5,
      "max_step": -1})"));
  EXPECT_EQ(e.pointer(), "/lion/limits/max_step");
  EXPECT_EQ(e.line(), 12);
  EXPECT_STREQ(e.what(), "t.json:12: /lion/limits/max_step: expected a positive number, got -1");

  EXPECT_SHOT_ERROR(with(R"(    "limits": {"max_step_down": 0})"), "/lion/limits/max_step_down",
                    11);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {"min_spread": 1.2})"), "/lion/limits/min_spread", 11);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {"max_spread": 0.1})"), "/lion/limits/max_spread", 11);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {
      "max_separation": 0.9,
      "min_separation": 1.0})"),
                    "/lion/limits/min_separation", 13);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {"max_swing_lift": -0.1})"),
                    "/lion/limits/max_swing_lift", 11);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {"max_jump": -1})"), "/lion/limits/max_jump", 11);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {"shared_plate_radius": "big"})"),
                    "/lion/limits/shared_plate_radius", 11);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {"grip": 1})"), "/lion/limits/grip", 11);
  EXPECT_SHOT_ERROR(with(R"(    "limits": {"lion_jump_lag": 1.5})"), "/lion/limits/lion_jump_lag",
                    11);
  EXPECT_TRUE(std::isinf(parse_shot(with(R"(    "limits": {"max_swing_lift": null})"), "t")
                             .planner.limits.max_swing_lift));
  EXPECT_SHOT_ERROR(with(R"(    "costs": {"step": 0.1,
      "posture": -0.2})"),
                    "/lion/costs/posture", 12);
  EXPECT_SHOT_ERROR(with(R"(    "costs": {"distance": 1e999})"), "/lion/costs/distance", 11);
}

// Every rhythm field's bounds: accepted at them (a step or tempo of 0 excepted), rejected just
// past them, the message giving the range.
TEST(ShotErrors, RhythmFieldsKeepTheirRanges) {
  auto with = [](const std::string& field, double value) {
    std::ostringstream v;
    v.precision(17);
    v << value;
    return edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0],
    "rhythm": {")" + field + "\": " + v.str() + "}");
  };
  for (const anim::RhythmField& f : anim::rhythm_fields()) {
    SCOPED_TRACE(f.name);
    const std::string pointer = std::string("/lion/rhythm/") + f.name;
    EXPECT_EQ(parse_shot(with(f.name, f.max), "t.json").animation.rhythm.*f.member, f.max);
    EXPECT_SHOT_ERROR(with(f.name, f.max * 1.001), pointer, 11);
    if (f.above_min) {
      EXPECT_SHOT_ERROR(with(f.name, f.min), pointer, 11);
    } else {
      EXPECT_EQ(parse_shot(with(f.name, f.min), "t.json").animation.rhythm.*f.member, f.min);
      EXPECT_SHOT_ERROR(with(f.name, f.min - 0.001), pointer, 11);
    }
  }
  EXPECT_STREQ(error_of(with("bpm", 500)).what(),
               "t.json:11: /lion/rhythm/bpm: expected a number in (0, 400], got 500");
}

TEST(ShotErrors, LineOfTheValueNotTheKey) {
  // Several values share a line; the bad value sits on the line after its key.
  std::string text = R"({"piles": [{"x": 0, "y": 0, "height": 1}, {"x": 1,
  "y": 0, "height":
  -1}], "lion": {"start": [0, 0, 0, 0], "goal": [0, 0, 0, 0]}})";
  EXPECT_SHOT_ERROR(text, "/piles/1/height", 3);
  std::string one_line =
      R"({"piles": [{"x": 0, "y": 0, "height": 1}], "lion": {"start": [0, 0, 0, 0], "goal": [0, 0, 7, 0]}})";
  EXPECT_SHOT_ERROR(one_line, "/lion/goal/2", 1);
  std::string spread = R"({"piles": [{"x": 0, "y": 0, "height": 1}],
  "lion": {"start": [0, 0, 0, 0], "goal": [
    0,
    0,
    0,
    5
  ]}})";
  EXPECT_SHOT_ERROR(spread, "/lion/goal/3", 6);
}

TEST(ShotErrors, MalformedJson) {
  // Trailing comma after the last pile (line 6).
  std::string trailing = edit(R"("height": 1.2}
  ],)",
                              R"("height": 1.2},
  ],)");
  ShotError e = error_of(trailing);
  EXPECT_EQ(e.line(), 6) << e.what();
  EXPECT_NE(std::string(e.what()).find("t.json:6:"), std::string::npos) << e.what();
  // Trailing comma in an object.
  EXPECT_EQ(error_of(edit(R"("goal": [3, 2, 1, 0])", R"("goal": [3, 2, 1, 0],)")).line(), 10);
  // Missing final brace: reported on the last line with content.
  std::string unclosed = kBase.substr(0, kBase.rfind('}'));
  EXPECT_EQ(error_of(unclosed).line(), 11);
  // Missing comma between members on lines 9 and 10.
  EXPECT_EQ(error_of(edit(R"("start": [3, 2, 1, 0],)", R"("start": [3, 2, 1, 0])")).line(), 10);
  // Unterminated string, bad literal, bad number, garbage after the document.
  EXPECT_EQ(error_of(edit(R"("height": 1.2})", R"("height": "1.2})")).line(), 6);
  EXPECT_EQ(error_of(edit(R"("height": 1.2})", R"("height": tru})")).line(), 6);
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2})", R"("height": 01.2})"), "/piles/3/height", 6);
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2})", R"("height": 1.})"), "/piles/3/height", 6);
  EXPECT_EQ(error_of(kBase + "x\n").line(), 13);
  EXPECT_EQ(error_of("").line(), 1);
  EXPECT_EQ(error_of("\n\n   \n").line(), 1);
  // Single quotes are not JSON.
  EXPECT_EQ(error_of("{\n'piles': []}").line(), 2);
  // Duplicate members would be ambiguous.
  EXPECT_SHOT_ERROR(edit(R"("height": 1.2})", R"("height": 1.2, "height": 2})"), "/piles/3/height",
                    6);
  // Malformed text says so in the message.
  EXPECT_NE(error_of(unclosed).problem().find("JSON"), std::string::npos);
}

// parse_shot takes any bytes: what a hostile file can make it do is bounded.
TEST(ShotErrors, HostileTextIsAnErrorNotACrash) {
  // Deep nesting stops at 256 levels, with the pointer of where it stopped.
  ShotError deep = error_of(R"({"lion": {"characters": )" + std::string(100000, '[') + "\n");
  EXPECT_NE(deep.problem().find("nesting deeper than 256 levels"), std::string::npos)
      << deep.what();
  EXPECT_EQ(deep.pointer().rfind("/lion/characters/0/0/0/", 0), 0u);
  // A file past 16 MiB is not read.
  ShotError big = error_of(kBase + std::string(kMaxShotFileBytes, ' '));
  EXPECT_NE(big.problem().find("at most 16777216"), std::string::npos) << big.what();
  // A million values at most (65,535 piles take a third of that).
  std::string many = R"({"description": [)";
  for (int i = 0; i < 1'000'001; ++i)
    many += i ? ",0" : "0";
  EXPECT_NE(error_of(many + "]}").problem().find("more than 1000000 values"), std::string::npos);
  // A key's control characters and great length stay out of the message's lines.
  ShotError odd = error_of(edit(
      R"("piles": [)", "\"ca\\nmera\": 1, \"" + std::string(5000, 'k') + "\": 2,\n  \"piles\": ["));
  ASSERT_EQ(odd.problems().size(), 2u) << odd.what();
  EXPECT_EQ(odd.problems()[0].pointer, "/ca\nmera");
  const std::string what = odd.what();
  EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 1) << what;
  EXPECT_NE(what.find(R"(t.json:2: /ca\u000amera: unknown field "ca\u000amera" (did you mean )"
                      R"("camera"?))"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find(R"(unknown field ")" + std::string(60, 'k') + R"(..." (known: )"),
            std::string::npos);
  // A number's text is quoted in part.
  EXPECT_EQ(error_of(edit(R"("height": 1.2})", R"("height": 1)" + std::string(1000, 'x') + "}"))
                .problem()
                .size(),
            std::string("invalid JSON: invalid number '").size() + 40 +
                std::string("': unexpected character").size());
}

TEST(LoadShot, EndlessInputStopsAtTheLimit) {
  try {
    load_shot("/dev/zero");
    FAIL() << "read /dev/zero";
  } catch (const ShotError& e) {
    EXPECT_NE(e.problem().find("larger than 16777216 bytes"), std::string::npos) << e.what();
  }
}

TEST(ShotErrors, TooManyPiles) {
  std::string text = "{\"piles\": [\n";
  const std::size_t n = planner::kMaxPiles + 1;
  for (std::size_t i = 0; i < n; ++i) {
    text += "{\"x\": " + std::to_string(i % 300) + ", \"y\": " + std::to_string(i / 300) +
            ", \"height\": 1}";
    text += i + 1 < n ? ",\n" : "\n";
  }
  text += "], \"lion\": {\"start\": [0, 1, 2, 3], \"goal\": [0, 1, 2, 3]}}";
  EXPECT_SHOT_ERROR(text, "/piles", 1);
}

TEST(ShotErrors, WhatReadsFileLinePointerProblem) {
  ShotError with_line("a.json", "/p", 3, "bad");
  EXPECT_STREQ(with_line.what(), "a.json:3: /p: bad");
  ShotError no_line("a.json", "", 0, "cannot open");
  EXPECT_STREQ(no_line.what(), "a.json: cannot open");
  ShotError no_pointer("a.json", "", 4, "invalid JSON");
  EXPECT_STREQ(no_pointer.what(), "a.json:4: invalid JSON");
}

class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "shot_test_XXXXXX").string();
    if (!mkdtemp(pattern.data())) ADD_FAILURE() << "mkdtemp failed";
    path_ = pattern;
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

TEST(LoadShot, MissingFileNamesIt) {
  TempDir dir;
  std::filesystem::path missing = dir.path() / "nope.json";
  try {
    load_shot(missing);
    FAIL() << "no error for a missing file";
  } catch (const ShotError& e) {
    EXPECT_EQ(e.pointer(), "");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
  }
  EXPECT_THROW(load_shot(dir.path()), ShotError);
}

TEST(LoadShot, ReadsAFileAndReportsItsName) {
  TempDir dir;
  std::filesystem::path file = dir.path() / "shot.json";
  {
    std::ofstream out(file);
    out << edit("[3, 2, 1, 0]", "[3, 2, 1, 0]");
  }
  Shot shot = load_shot(file);
  EXPECT_EQ(shot.file, file.string());
  EXPECT_EQ(shot.planner.piles.size(), 4u);
  {
    std::ofstream out(file);
    out << edit("[3, 2, 1, 0]", "[3, 2, 1, 40]");
  }
  try {
    load_shot(file);
    FAIL() << "no error";
  } catch (const ShotError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 9);
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":9: /lion/start/3: ", 0), 0u)
        << e.what();
  }
}

TEST(PlannerInputJson, RoundTripsWithinAMillimetre) {
  PlannerInput in;
  for (int i = 0; i < 30; ++i) {
    planner::Pile p;
    p.x = 0.6123456 * (i % 6) - 1.0;
    p.y = 0.5987654 * (i / 6) + 1e-5;
    p.height = 1.0 + 0.0137 * i;
    p.radius = i % 2 ? 0.19 : 0.2044;
    in.piles.push_back(p);
  }
  in.start = {{7, 6, 1, 0}};
  in.goal = {{29, 28, 23, 22}};
  in.limits.max_step = 1.05;
  in.limits.min_spread = 0.123456789;
  in.limits.max_swing_lift = 0.4;
  in.limits.max_jump = 1.55;
  in.limits.lion_jump_lag = 0.25;
  in.costs.lion_jump = 1.75;
  in.limits.grip = planner::GripReach();
  in.costs.posture = 0.0001;
  in.costs.climb = 0.0;
  in.costs.connection = 1.25;

  std::string text = planner_input_json(in);
  PlannerInput out = parse_shot(text, "rt.json").planner;
  ASSERT_EQ(out.piles.size(), in.piles.size());
  for (std::size_t i = 0; i < in.piles.size(); ++i) {
    EXPECT_NEAR(out.piles[i].x, in.piles[i].x, 1e-3) << i;
    EXPECT_NEAR(out.piles[i].y, in.piles[i].y, 1e-3) << i;
    EXPECT_NEAR(out.piles[i].height, in.piles[i].height, 1e-3) << i;
    EXPECT_NEAR(out.piles[i].radius, in.piles[i].radius, 1e-3) << i;
  }
  EXPECT_EQ(out.start, in.start);
  EXPECT_EQ(out.goal, in.goal);
  EXPECT_NEAR(out.limits.max_step, 1.05, 1e-9);
  EXPECT_NEAR(out.limits.min_spread, 0.123456789, 1e-9);
  EXPECT_NEAR(out.limits.max_swing_lift, 0.4, 1e-9);
  EXPECT_NEAR(out.limits.max_separation, planner::Limits{}.max_separation, 1e-9);
  EXPECT_NEAR(out.limits.max_jump, 1.55, 1e-9);
  EXPECT_NEAR(out.limits.lion_jump_lag, 0.25, 1e-9);
  EXPECT_EQ(out.costs.lion_jump, 1.75);
  EXPECT_FALSE(out.limits.grip.enabled());
  EXPECT_NEAR(out.costs.posture, 0.0001, 1e-12);
  EXPECT_EQ(out.costs.climb, 0.0);
  EXPECT_EQ(out.costs.connection, 1.25);

  // Millimetres, one pile a line.
  EXPECT_NE(text.find(R"({"x": -1.000, "y": 0.000, "height": 1.000, "radius": 0.204})"),
            std::string::npos)
      << text;
  std::size_t pile_lines = 0;
  for (std::size_t at = text.find("\n    {\"x\": "); at != std::string::npos;
       at = text.find("\n    {\"x\": ", at + 1))
    ++pile_lines;
  EXPECT_EQ(pile_lines, in.piles.size());
  EXPECT_EQ(text.find("-0.000"), std::string::npos);
}

TEST(PlannerInputJson, InfiniteSwingLiftIsLeftOut) {
  PlannerInput in;
  in.piles = {planner::Pile{0, 0, 1, 0.19}, planner::Pile{1, 0, 1, 0.19}};
  in.start = in.goal = {{0, 1, 0, 1}};
  std::string text = planner_input_json(in);
  EXPECT_EQ(text.find("max_swing_lift"), std::string::npos);
  EXPECT_EQ(text.rfind("{\n  \"piles\": [\n", 0), 0u) << text;
  EXPECT_TRUE(std::isinf(parse_shot(text, "t").planner.limits.max_swing_lift));
  // Written twice, the same text: the writer is deterministic.
  EXPECT_EQ(planner_input_json(parse_shot(text, "t").planner), text);
}

}  // namespace
}  // namespace liondance::shot

// scenes/shot.schema.json and the reader agree: every property the schema gives a default is
// accepted, and the schema's defaults are the reader's (a file setting them all reads the same
// as a file setting none).
namespace schema_check {
using liondance::shot::parse_shot;
using liondance::shot::Shot;

TEST(ShotSchema, DefaultsInTheSchemaAreTheReadersDefaults) {
  std::ifstream in(LIONDANCE_SOURCE_DIR "/scenes/shot.schema.json");
  ASSERT_TRUE(in) << "scenes/shot.schema.json";
  const nlohmann::json schema = nlohmann::json::parse(in);
  const nlohmann::json& props = schema.at("properties");
  nlohmann::json all = {{"layout", nlohmann::json::object()}};
  std::size_t fields = 0;
  auto fill = [&](const nlohmann::json& section_props, nlohmann::json& into) {
    for (auto& [name, p] : section_props.items())
      if (p.contains("default")) {
        into[name] = p["default"];
        ++fields;
      }
  };
  for (const char* section : {"camera", "render"})
    fill(props.at(section).at("properties"), all[section]);
  for (const char* part : {"sun", "sky"})
    fill(props.at("lighting").at("properties").at(part).at("properties"), all["lighting"][part]);
  all["lighting"]["ground_colour"] =
      props.at("lighting").at("properties").at("ground_colour").at("default");
  fill(props.at("output").at("oneOf").at(1).at("properties"), all["output"]);
  fill(props.at("layout").at("properties"), all["layout"]);
  EXPECT_GE(fields, 40u);
  const Shot with = parse_shot(all.dump(), "all.json");
  const Shot without = parse_shot(R"({"layout": {}})", "none.json");
  EXPECT_TRUE(with.camera == without.camera);
  EXPECT_TRUE(with.lighting == without.lighting);
  EXPECT_TRUE(with.render == without.render);
  EXPECT_TRUE(with.output == without.output);
  EXPECT_EQ(with.planner.piles.size(), without.planner.piles.size());
  EXPECT_EQ(with.planner.start, without.planner.start);
}
}  // namespace schema_check
