// liondance performers: the grip's reach as the planner checks it, as text, JSON and a picture.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

using namespace liondance::cli_test;
using nlohmann::json;

TEST(CliPerformers, JsonGivesTheGripIntervalByHeight) {
  TempDir dir;
  const Result r = run(dir.path(), {"performers", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["grip"].is_array());
  double level = -1.0, high = -1.0;
  int unreachable = 0;
  for (const json& row : j["grip"]) {
    const double dz = row["dz"];
    if (row["max_separation"].is_null()) {
      ++unreachable;
      EXPECT_GT(std::abs(dz), 0.5) << "no grip on nearly level plates";
      continue;
    }
    EXPECT_LE(row["min_separation"].get<double>(), row["max_separation"].get<double>());
    if (std::abs(dz) < 1e-9) level = row["max_separation"];
    if (std::abs(dz - 0.6) < 1e-9) high = row["max_separation"];
  }
  EXPECT_GT(level, 1.0);
  EXPECT_LT(high, level);  // a head dancer standing higher is harder to hold
  EXPECT_GT(unreachable, 0);
  EXPECT_LE(j["tail_hips"][0].get<double>(), j["tail_hips"][1].get<double>());
  EXPECT_GT(j["costume_separation"].get<double>(), level);
  // The legs' span from the knee's range: the ranges the animator's joint table reads, and a
  // height difference that shrinks as the feet spread beyond half a metre.
  EXPECT_EQ(j["knee_flexion_max_deg"].get<double>(), 150.0);
  EXPECT_EQ(j["ankle_deg"]["dorsiflexion"].get<double>(), 45.0);
  ASSERT_EQ(j["legs"].size(), 5u);
  const double at_half = j["legs"][2]["tail_max_gap"].get<double>();
  const double at_one = j["legs"][4]["tail_max_gap"].get<double>();
  EXPECT_GT(at_half, at_one);
  EXPECT_GT(at_one, 0.5);
}

TEST(CliPerformers, SvgDrawsTheRegionAndTheLimits) {
  TempDir dir;
  const Result r = run(dir.path(), {"performers", "--svg", "reach.svg"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "grip (L7)"));
  const std::string svg = read_file(dir / "reach.svg");
  EXPECT_TRUE(contains(svg, "<g class=\"grip\""));
  EXPECT_TRUE(contains(svg, "<polygon points=\""));
  EXPECT_TRUE(contains(svg, "class=\"l5-max\""));
  EXPECT_TRUE(contains(svg, "class=\"costume\""));
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

}  // namespace
