// Runs the real `liondance` binary in temporary directories and checks exit codes and output.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.h"

namespace {

using namespace liondance::cli_test;
using nlohmann::json;

struct P {
  double x, y, height;
};

// One pile a line: pile k is on line k + 3, "start" on line n + 5, "goal" on line n + 6.
std::string shot_text(const std::vector<P>& piles, const std::string& start,
                      const std::string& goal) {
  std::string s = "{\n  \"piles\": [\n";
  for (std::size_t i = 0; i < piles.size(); ++i) {
    std::ostringstream line;
    line << "    {\"x\": " << piles[i].x << ", \"y\": " << piles[i].y
         << ", \"height\": " << piles[i].height << "}" << (i + 1 < piles.size() ? "," : "") << "\n";
    s += line.str();
  }
  s += "  ],\n  \"lion\": {\n    \"start\": " + start + ",\n    \"goal\": " + goal + "\n  }\n}\n";
  return s;
}

// Two rows of 8 piles, 0.5 m apart, 1 m high; pile 2c + r is column c (x = 0.5 c), row r
// (y = 0.5 r, the left side when facing +x). The lion faces +x, legs in the order
// head-left, head-right, tail-left, tail-right; the head stands two columns ahead of the tail
// (separation 1 m), so walking one column at a time keeps every stance legal.
std::vector<P> grid_piles() {
  std::vector<P> piles;
  for (int c = 0; c < 8; ++c)
    for (int r = 0; r < 2; ++r)
      piles.push_back({0.5 * c, 0.5 * r, 1.0});
  return piles;
}
const std::array<unsigned, 4> kGridStart{5, 4, 1, 0};     // head on column 2, tail on 0
const std::array<unsigned, 4> kGridGoal{15, 14, 11, 10};  // head on column 7, tail on 5

std::string config_text(const std::array<unsigned, 4>& q) {
  return "[" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]) +
         ", " + std::to_string(q[3]) + "]";
}

std::string grid_shot() {
  return shot_text(grid_piles(), config_text(kGridStart), config_text(kGridGoal));
}

// The grid, plus a second one 5 m past its end where the goal stands: unreachable.
std::string unreachable_shot() {
  std::vector<P> piles = grid_piles();
  for (int c = 0; c < 2; ++c)
    for (int r = 0; r < 2; ++r)
      piles.push_back({8.5 + 1.0 * c, 0.5 * r, 1.0});
  return shot_text(piles, config_text(kGridStart), "[19, 18, 17, 16]");
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "missing in test input: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// --- bad input: exit 2, and stderr names the file, the line and the field ---

TEST(CliPlanBadInput, MissingFile) {
  TempDir dir;
  Result r = run(dir.path(), {"plan", "nope.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "nope.json")) << describe(r);
}

TEST(CliPlanBadInput, MalformedJson) {
  TempDir dir;
  // Trailing comma after pile 1 (line 4).
  std::string text = shot_text({{0, 0, 1}, {1, 0, 1}}, "[0, 1, 0, 1]", "[0, 1, 0, 1]");
  text = replace_once(text, "\"height\": 1}\n  ],", "\"height\": 1},\n  ],");
  write_file(dir / "bad.json", text);
  Result r = run(dir.path(), {"plan", "bad.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "bad.json:4:")) << describe(r);

  // Missing closing brace: the last line with content (line 9).
  text = shot_text({{0, 0, 1}, {1, 0, 1}}, "[0, 1, 0, 1]", "[0, 1, 0, 1]");
  write_file(dir / "open.json", text.substr(0, text.rfind('}')));
  r = run(dir.path(), {"plan", "open.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "open.json:9:")) << describe(r);
}

TEST(CliPlanBadInput, IndexOutOfRange) {
  TempDir dir;
  // 16 piles: "goal" is on line 22.
  write_file(dir / "shot.json",
             shot_text(grid_piles(), config_text(kGridStart), "[15, 25, 11, 10]"));
  Result r = run(dir.path(), {"plan", "shot.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(
      contains(r.err, "shot.json:22: /lion/goal/1: index out of range: 25, field has 16 piles"))
      << describe(r);
}

TEST(CliPlanBadInput, NotFiniteNumbers) {
  TempDir dir;
  // Pile 2 is on line 5.
  write_file(dir / "nan.json", replace_once(grid_shot(), "{\"x\": 0.5, \"y\": 0, \"height\": 1}",
                                            "{\"x\": 0.5, \"y\": 0, \"height\": NaN}"));
  Result r = run(dir.path(), {"plan", "nan.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "nan.json:5: /piles/2/height")) << describe(r);

  write_file(dir / "inf.json", replace_once(grid_shot(), "{\"x\": 0.5, \"y\": 0, \"height\": 1}",
                                            "{\"x\": 1e999, \"y\": 0, \"height\": 1}"));
  r = run(dir.path(), {"plan", "inf.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "inf.json:5: /piles/2/x")) << describe(r);
  EXPECT_TRUE(contains(r.err, "finite")) << describe(r);
}

TEST(CliPlanBadInput, NegativeRadius) {
  TempDir dir;
  // Pile 3 is on line 6.
  write_file(dir / "shot.json", replace_once(grid_shot(), "{\"x\": 0.5, \"y\": 0.5, \"height\": 1}",
                                             "{\"x\": 0.5, \"y\": 0.5, \"height\": 1, "
                                             "\"radius\": -0.19}"));
  Result r = run(dir.path(), {"plan", "shot.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "shot.json:6: /piles/3/radius")) << describe(r);
}

TEST(CliPlanBadInput, MissingField) {
  TempDir dir;
  // Pile 4 (line 7) without its height.
  write_file(dir / "shot.json", replace_once(grid_shot(), "{\"x\": 1, \"y\": 0, \"height\": 1}",
                                             "{\"x\": 1, \"y\": 0}"));
  Result r = run(dir.path(), {"plan", "shot.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "shot.json:7: /piles/4/height")) << describe(r);
}

TEST(CliPlanBadInput, BadOptions) {
  TempDir dir;
  write_file(dir / "shot.json", grid_shot());
  Result r = run(dir.path(), {"plan", "shot.json", "--algorithm", "nonsense"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "nonsense")) << describe(r);

  r = run(dir.path(), {"plan", "shot.json", "--weight", "0.5"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--weight")) << describe(r);

  r = run(dir.path(), {"plan", "shot.json", "--max-expansions", "-5"});
  EXPECT_EQ(r.code, 2) << describe(r);

  r = run(dir.path(), {"plan"});
  EXPECT_EQ(r.code, 2) << describe(r);
  r = run(dir.path(), {"plan", "shot.json", "--no-such-option"});
  EXPECT_EQ(r.code, 2) << describe(r);
  r = run(dir.path(), {});
  EXPECT_EQ(r.code, 2) << describe(r);
}

// --- planning ---

std::vector<unsigned> as_config(const json& j) {
  return j.get<std::vector<unsigned>>();
}

void expect_valid_plan(const json& plan) {
  ASSERT_EQ(plan.at("status"), "found") << plan.dump(2);
  const json& configs = plan.at("configurations");
  ASSERT_GE(configs.size(), 2u);
  EXPECT_EQ(as_config(configs.front()),
            std::vector<unsigned>(kGridStart.begin(), kGridStart.end()));
  EXPECT_EQ(as_config(configs.back()), std::vector<unsigned>(kGridGoal.begin(), kGridGoal.end()));
  // Each move (pivots aside) takes the configurations one on, moving exactly the legs it lists,
  // from their piles to their targets.
  std::size_t i = 0;
  for (const json& move : plan.at("moves")) {
    if (move.at("kind") == "pivot") continue;
    ASSERT_LT(i + 1, configs.size());
    EXPECT_EQ(move.at("configuration").get<std::size_t>(), i);
    std::vector<unsigned> a = as_config(configs[i]), b = as_config(configs[i + 1]);
    std::vector<bool> moved(4, false);
    for (const json& l : move.at("legs")) {
      const int leg = l.at("leg").get<int>();
      ASSERT_GE(leg, 1);
      ASSERT_LE(leg, 4);
      moved[leg - 1] = true;
      EXPECT_EQ(l.at("from").get<unsigned>(), a[leg - 1]) << i;
      EXPECT_EQ(l.at("to").get<unsigned>(), b[leg - 1]) << i;
    }
    for (int l = 0; l < 4; ++l)
      if (!moved[l]) {
        EXPECT_EQ(a[l], b[l]) << "move " << i << " moves leg " << l + 1 << " unlisted";
      }
    ++i;
  }
  EXPECT_EQ(i + 1, configs.size());
  EXPECT_GT(plan.at("cost").get<double>(), 0.0);
  EXPECT_GT(plan.at("expanded").get<long>(), 0);
  EXPECT_GE(plan.at("generated").get<long>(), plan.at("expanded").get<long>());
  EXPECT_GE(plan.at("seconds").get<double>(), 0.0);
}

TEST(CliPlan, SolvableShotJsonOutputAndFiles) {
  TempDir dir;
  write_file(dir / "shot.json", grid_shot());
  Result r =
      run(dir.path(), {"plan", "shot.json", "--json", "-o", "plan.json", "--svg", "plan.svg"});
  ASSERT_EQ(r.code, 0) << describe(r);
  json plan = json::parse(r.out);
  expect_valid_plan(plan);
  EXPECT_EQ(plan.at("shot"), "shot.json");
  EXPECT_EQ(plan.at("algorithm"), "weighted");  // SearchOptions{} default

  ASSERT_TRUE(fs::exists(dir / "plan.json"));
  EXPECT_EQ(read_file(dir / "plan.json"), r.out);
  std::string svg = read_file(dir / "plan.svg");
  EXPECT_TRUE(svg.rfind("<svg", 0) == 0 || svg.rfind("<?xml", 0) == 0) << svg.substr(0, 80);
}

TEST(CliPlan, EveryAlgorithm) {
  TempDir dir;
  write_file(dir / "shot.json", grid_shot());
  for (const char* algorithm : {"bfp", "astar", "weighted"}) {
    Result r = run(dir.path(), {"plan", "shot.json", "--json", "--algorithm", algorithm});
    ASSERT_EQ(r.code, 0) << algorithm << "\n" << describe(r);
    json plan = json::parse(r.out);
    expect_valid_plan(plan);
    EXPECT_EQ(plan.at("algorithm"), algorithm);
    // Every move is one of the kinds, moving the legs its kind names; every configuration keeps
    // the grip (L7 is on in shot files), so the least margin is never negative.
    std::size_t transitions = 0;
    for (const json& m : plan.at("moves")) {
      const std::string kind = m.at("kind");
      const std::size_t legs = m.at("legs").size();
      const std::size_t expected = kind == "step" ? 1 : kind == "jump" ? 2 : 4;
      if (kind != "pivot") {
        EXPECT_EQ(legs, expected) << m.dump();
        ++transitions;
      }
      if (std::string(algorithm) == "bfp") {  // the paper's planner: steps only
        EXPECT_TRUE(kind == "step" || kind == "pivot") << m.dump();
      }
    }
    EXPECT_EQ(transitions + 1, plan.at("configurations").size());
    EXPECT_GE(plan.at("grip").at("least_margin").get<double>(), 0.0) << plan.at("grip").dump();
    if (std::string(algorithm) == "bfp") {
      EXPECT_TRUE(plan.at("bound").is_null());
    }
    if (std::string(algorithm) == "astar") {
      EXPECT_EQ(plan.at("bound").get<double>(), 1.0);
    }
  }
  Result r = run(dir.path(), {"plan", "shot.json", "--json", "--weight", "2.5"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_EQ(json::parse(r.out).at("bound").get<double>(), 2.5);
}

TEST(CliPlan, HumanSummaryWithoutJson) {
  TempDir dir;
  write_file(dir / "shot.json", grid_shot());
  Result r = run(dir.path(), {"plan", "shot.json", "-o", "plan.json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "found")) << describe(r);
  EXPECT_TRUE(contains(r.out, " moves (")) << describe(r);
  EXPECT_TRUE(contains(r.out, "; grip margin ")) << describe(r);
  EXPECT_FALSE(contains(r.out, "\"configurations\"")) << describe(r);
  expect_valid_plan(json::parse(read_file(dir / "plan.json")));
}

TEST(CliPlan, NoPathExits3WithAReason) {
  TempDir dir;
  write_file(dir / "far.json", unreachable_shot());
  Result r = run(dir.path(), {"plan", "far.json", "--json", "--svg", "far.svg"});
  ASSERT_EQ(r.code, 3) << describe(r);
  json plan = json::parse(r.out);
  EXPECT_EQ(plan.at("status"), "no_path");
  EXPECT_FALSE(plan.at("reason").get<std::string>().empty());
  EXPECT_FALSE(plan.contains("configurations"));
  std::string svg = read_file(dir / "far.svg");
  EXPECT_TRUE(svg.rfind("<svg", 0) == 0 || svg.rfind("<?xml", 0) == 0) << svg.substr(0, 80);

  r = run(dir.path(), {"plan", "far.json"});
  EXPECT_EQ(r.code, 3) << describe(r);
  EXPECT_TRUE(contains(r.err, plan.at("reason").get<std::string>())) << describe(r);
}

TEST(CliPlan, SearchLimitExits4) {
  TempDir dir;
  write_file(dir / "shot.json", grid_shot());
  // The goal is about twenty footsteps away: one expansion cannot reach it.
  Result r = run(dir.path(), {"plan", "shot.json", "--json", "--max-expansions", "1"});
  ASSERT_EQ(r.code, 4) << describe(r);
  EXPECT_EQ(json::parse(r.out).at("status"), "gave_up");
}

// --- piles ---

TEST(CliPiles, GeneratedGridIsPlannable) {
  TempDir dir;
  Result r = run(dir.path(), {"piles", "--layout", "grid", "--seed", "3", "-o", "x.json", "--svg",
                              "field.svg"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "seed 3")) << describe(r);
  ASSERT_TRUE(fs::exists(dir / "x.json"));
  json shot = json::parse(read_file(dir / "x.json"));
  EXPECT_FALSE(shot.at("piles").empty());
  EXPECT_EQ(shot.at("lion").at("start").size(), 4u);
  std::string svg = read_file(dir / "field.svg");
  EXPECT_TRUE(svg.rfind("<svg", 0) == 0 || svg.rfind("<?xml", 0) == 0) << svg.substr(0, 80);

  r = run(dir.path(), {"plan", "x.json", "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  json plan = json::parse(r.out);
  EXPECT_EQ(plan.at("status"), "found");
  EXPECT_EQ(plan.at("configurations").front(), shot.at("lion").at("start"));
  EXPECT_EQ(plan.at("configurations").back(), shot.at("lion").at("goal"));

  // Same seed, same file.
  Result again = run(dir.path(), {"piles", "--layout", "grid", "--seed", "3", "-o", "y.json"});
  ASSERT_EQ(again.code, 0) << describe(again);
  EXPECT_EQ(read_file(dir / "x.json"), read_file(dir / "y.json"));
}

// plan and animate take one road (pipeline/planning.h): animate performs the moves plan prints,
// with no repair stage between; on a competition set at real spacing they include jumps.
TEST(CliPlan, PlanAndAnimateTakeOneRoadWithJumps) {
  TempDir dir;
  Result r = run(dir.path(), {"piles", "--layout", "competition", "--seed", "2", "-o", "q.json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  r = run(dir.path(), {"plan", "q.json", "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const json plan = json::parse(r.out);
  EXPECT_FALSE(plan.contains("rehearsal")) << r.out;
  int jumps = 0;
  for (const json& m : plan.at("moves"))
    jumps += m.at("kind") == "jump" || m.at("kind") == "lion_jump";
  EXPECT_GT(jumps, 0) << r.out;
  const std::size_t transitions = plan.at("configurations").size() - 1;
  r = run(dir.path(), {"animate", "q.json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, ": " + std::to_string(transitions) + " steps, ")) << describe(r);
  r = run(dir.path(), {"plan", "q.json", "--no-rehearsal"});
  EXPECT_NE(r.code, 0) << "the rehearsal is gone, and so is its option";
}

TEST(CliPiles, DefaultLayoutIsCompetition) {
  TempDir dir;
  Result r = run(dir.path(), {"piles", "-o", "c.json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "competition")) << describe(r);
  EXPECT_TRUE(contains(r.out, "seed 1")) << describe(r);
  EXPECT_TRUE(fs::exists(dir / "c.json"));
}

// --spacing real: 21 poles at competition spacing, each dancer's feet on one plate at both ends,
// written with the grip on, and a plan of lion's jumps along the route that keeps 0.04 m of the
// grip's reach in hand (no step reaches the next pole).
TEST(CliPiles, RealSpacingIsCrossedWithLionsJumpsGripOn) {
  TempDir dir;
  Result r = run(dir.path(), {"piles", "--layout", "competition", "--spacing", "real", "--seed",
                              "2", "-o", "r.json", "--svg", "r.svg"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "competition layout (real spacing), 21 piles, seed 2"))
      << describe(r);
  EXPECT_TRUE(r.err.empty()) << describe(r);
  const json shot = json::parse(read_file(dir / "r.json"));
  ASSERT_EQ(shot.at("piles").size(), 21u);
  for (const json& p : shot.at("piles"))
    EXPECT_EQ(p.at("radius"), 0.19);
  for (const char* end : {"start", "goal"}) {
    const json& q = shot.at("lion").at(end);
    EXPECT_EQ(q.at(0), q.at(1)) << end;
    EXPECT_EQ(q.at(2), q.at(3)) << end;
  }
  EXPECT_EQ(shot.at("lion").at("limits").at("grip"), true);
  EXPECT_TRUE(contains(read_file(dir / "r.svg"), "real spacing"));

  r = run(dir.path(), {"plan", "r.json", "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const json plan = json::parse(r.out);
  EXPECT_EQ(plan.at("status"), "found");
  ASSERT_FALSE(plan.at("moves").empty()) << r.out;
  for (const json& m : plan.at("moves"))
    EXPECT_EQ(m.at("kind"), "lion_jump") << r.out;
  EXPECT_GE(plan.at("grip").at("least_margin").get<double>(), 0.04 - 1e-9) << r.out;

  Result again = run(dir.path(), {"piles", "--layout", "competition", "--spacing", "real", "--seed",
                                  "2", "-o", "s.json"});
  ASSERT_EQ(again.code, 0) << describe(again);
  EXPECT_EQ(read_file(dir / "r.json"), read_file(dir / "s.json"));
}

TEST(CliPiles, BadOptionsExit2) {
  TempDir dir;
  Result r = run(dir.path(), {"piles", "--layout", "spiral", "-o", "x.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "spiral")) << describe(r);
  r = run(dir.path(), {"piles", "--count", "-3", "-o", "x.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  r = run(dir.path(), {"piles", "--spacing", "wide", "-o", "x.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "wide")) << describe(r);
  // Real spacing is for competition sets only.
  r = run(dir.path(), {"piles", "--layout", "grid", "--spacing", "real", "-o", "x.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "real spacing")) << describe(r);
  r = run(dir.path(), {"piles", "--layout", "grid"});  // no -o
  EXPECT_EQ(r.code, 2) << describe(r);
  // A count too small for any layout: generate_layout's std::invalid_argument.
  r = run(dir.path(), {"piles", "--layout", "grid", "--count", "1", "-o", "x.json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_FALSE(r.err.empty());
  EXPECT_FALSE(fs::exists(dir / "x.json"));
}

}  // namespace
