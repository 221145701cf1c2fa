// lion.finish "high_stand" through the real binary: the plan lists the high stand after its last
// move, a goal that cannot finish in it is no path, a bad value is a bad file.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "tests/cli/cli_runner.h"

namespace {

using namespace liondance::cli_test;
using nlohmann::json;

// Three rows of two plates 0.9 m apart: one lion's jump from the first two rows to the last
// two, then the high stand. "finish" is on line 13.
std::string high_stand_shot(const std::string& finish, double head_goal_height = 1.5) {
  const std::string h = std::to_string(head_goal_height);
  return "{\n"
         "  \"piles\": [\n"
         "    {\"x\": 0.0, \"y\": 0.25, \"height\": 1.5},\n"
         "    {\"x\": 0.0, \"y\": -0.25, \"height\": 1.5},\n"
         "    {\"x\": -0.9, \"y\": 0.25, \"height\": 1.5},\n"
         "    {\"x\": -0.9, \"y\": -0.25, \"height\": 1.5},\n"
         "    {\"x\": 0.9, \"y\": 0.25, \"height\": " +
         h +
         "},\n"
         "    {\"x\": 0.9, \"y\": -0.25, \"height\": " +
         h +
         "}\n"
         "  ],\n"
         "  \"lion\": {\n"
         "    \"start\": [0, 1, 2, 3],\n"
         "    \"goal\": [4, 5, 0, 1],\n"
         "    \"finish\": " +
         finish +
         "\n"
         "  }\n"
         "}\n";
}

TEST(CliHighStand, PlanListsTheHighStandAfterTheLastMove) {
  TempDir dir;
  write_file(dir / "shot.json", high_stand_shot("\"high_stand\""));
  Result r = run(dir.path(), {"plan", "shot.json", "--json", "--svg", "plan.svg"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const json plan = json::parse(r.out);
  const json& moves = plan.at("moves");
  ASSERT_GE(moves.size(), 2u);
  EXPECT_EQ(moves[moves.size() - 2].at("kind"), "lion_jump");
  const json& last = moves.back();
  EXPECT_EQ(last.at("kind"), "high_stand");
  EXPECT_EQ(last.at("configuration"), plan.at("configurations").size() - 1);
  ASSERT_EQ(last.at("legs").size(), 2u);
  EXPECT_EQ(last.at("legs")[0].at("from"), 4);
  EXPECT_LE(last.at("legs")[0].at("dz").get<double>(), 0.6);
  EXPECT_GT(last.at("head_hip_height").get<double>(), last.at("tail_hip_height").get<double>());
  EXPECT_TRUE(contains(read_file(dir / "plan.svg"), "high stand"));

  // Without the field (or "none") the plan ends on its goal.
  write_file(dir / "none.json", high_stand_shot("\"none\""));
  r = run(dir.path(), {"plan", "none.json", "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_NE(json::parse(r.out).at("moves").back().at("kind"), "high_stand");

  // The summary says so too.
  r = run(dir.path(), {"plan", "shot.json"});
  EXPECT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "then the high stand")) << describe(r);
}

TEST(CliHighStand, AGoalThatCannotFinishInItIsNoPath) {
  TempDir dir;
  // The head dancer's goal plates 0.1 m below the tail dancer's: 0.68 m up to the thighs.
  write_file(dir / "low.json", high_stand_shot("\"high_stand\"", 1.4));
  Result r = run(dir.path(), {"plan", "low.json", "--json"});
  ASSERT_EQ(r.code, 3) << describe(r);
  const std::string reason = json::parse(r.out).at("reason");
  EXPECT_TRUE(contains(reason, "high stand")) << reason;
  EXPECT_TRUE(contains(reason, "H2 (jump up)")) << reason;
  EXPECT_TRUE(contains(reason, "max_jump_up")) << reason;
  r = run(dir.path(), {"plan", "low.json"});
  EXPECT_EQ(r.code, 3);
  EXPECT_TRUE(contains(r.err, "H2 (jump up)")) << describe(r);
}

TEST(CliHighStand, ABadFinishExits2NamingThePointerAndLine) {
  TempDir dir;
  for (const char* bad : {"\"handstand\"", "true"}) {
    write_file(dir / "bad.json", high_stand_shot(bad));
    Result r = run(dir.path(), {"plan", "bad.json"});
    EXPECT_EQ(r.code, 2) << describe(r);
    EXPECT_TRUE(contains(r.err, "bad.json:13: /lion/finish:")) << describe(r);
  }
}

TEST(CliHighStand, AnimateEndsInIt) {
  TempDir dir;
  write_file(dir / "shot.json", high_stand_shot("\"high_stand\""));
  const Result plain_run = [&] {
    write_file(dir / "none.json", high_stand_shot("\"none\""));
    return run(dir.path(), {"animate", "none.json", "--json"});
  }();
  ASSERT_EQ(plain_run.code, 0) << describe(plain_run);
  const Result r = run(dir.path(), {"animate", "shot.json", "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const json report = json::parse(r.out);
  const json plain = json::parse(plain_run.out);
  EXPECT_GT(report.dump().size(), 0u);
  EXPECT_TRUE(contains(r.out, "\"ik_failures\": 0")) << r.out.substr(0, 400);
  EXPECT_TRUE(contains(r.out, "\"limit_violations\": 0")) << r.out.substr(0, 400);
  EXPECT_NE(report.dump(), plain.dump()) << "the high stand changes the performance";
  const json& stand = report.at("quality").at("high_stand");
  EXPECT_GT(stand.at("samples").get<int>(), 0);
  EXPECT_LE(stand.at("thigh_penetration_mm").get<double>(), 1.0);
  EXPECT_LE(stand.at("thigh_gap_mm").get<double>(), 5.0);
  EXPECT_FALSE(plain.at("quality").contains("high_stand"));
}

}  // namespace
