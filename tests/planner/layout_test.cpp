// Generated layouts: solvable, crossable without the dancers letting go, legal at both ends, within
// the ranges docs/layouts.md gives, deterministic, and --tall raises real obstacles that the plan
// then walks around.

#include "planner/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <tuple>

#include "planner/connection_bound.h"
#include "planner/field.h"
#include "planner/legality.h"
#include "planner/search.h"

namespace lp = liondance::planner;

namespace {

using Case = std::tuple<lp::LayoutKind, std::uint64_t>;

class EveryLayout : public ::testing::TestWithParam<Case> {};

double nearest_neighbour(const lp::Piles& piles, std::size_t i) {
  double best = INFINITY;
  for (std::size_t j = 0; j < piles.size(); ++j)
    if (j != i) best = std::min(best, std::hypot(piles[i].x - piles[j].x, piles[i].y - piles[j].y));
  return best;
}

// Some legal path keeps the tail dancer's reach of the head dancer's waist within 1.5 m
// (docs/layouts.md, Always solvable).
void expect_crossable_connected(const lp::Layout& layout) {
  const lp::Field field(layout.piles, lp::Limits{});
  const lp::ConnectionBound bound = lp::connection_bound(field, layout.start, layout.goal);
  ASSERT_EQ(bound.status, lp::PlanStatus::kFound);
  EXPECT_LE(bound.reach, 1.5);
}

TEST_P(EveryLayout, IsSolvableLegalAndWithinItsDocumentedRanges) {
  const auto [kind, seed] = GetParam();
  const lp::LayoutSpec spec = lp::layout_spec(kind);
  const lp::Layout layout = lp::generate_layout({kind, 0, seed, 0});
  const lp::Limits limits;

  ASSERT_EQ(int(layout.piles.size()), spec.default_count);
  EXPECT_TRUE(layout.raised.empty());
  for (std::size_t i = 0; i < layout.piles.size(); ++i) {
    const lp::Pile& p = layout.piles[i];
    EXPECT_GE(p.height, spec.min_height) << "pile " << i;
    EXPECT_LE(p.height, spec.max_height) << "pile " << i;
    EXPECT_DOUBLE_EQ(p.radius, 0.19);
    // Plates never touch, and every pole has a neighbour within a step (no stranded pole).
    const double nn = nearest_neighbour(layout.piles, i);
    EXPECT_GE(nn, 0.48) << "pile " << i;
    EXPECT_LE(nn, limits.max_step) << "pile " << i;
  }

  EXPECT_TRUE(lp::is_legal(layout.piles, limits, layout.start));
  EXPECT_TRUE(lp::is_legal(layout.piles, limits, layout.goal));
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      EXPECT_NE(layout.start[a], layout.goal[b]) << "the goal shares no pile with the start";

  const lp::Plan plan = lp::Planner(layout.piles, limits).plan(layout.start, layout.goal);
  ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << plan.reason;
  // "Meaningful": the lion travels, it does not shuffle in place.
  EXPECT_GE(plan.configurations.size(), 9u);
  for (std::size_t i = 0; i + 1 < plan.configurations.size(); ++i)
    EXPECT_TRUE(lp::check_transition(layout.piles, limits, plan.configurations[i],
                                     plan.configurations[i + 1])
                    .empty());
  expect_crossable_connected(layout);
}

TEST_P(EveryLayout, SameSeedGivesBitwiseTheSameField) {
  const auto [kind, seed] = GetParam();
  const lp::Layout a = lp::generate_layout({kind, 0, seed, 0});
  const lp::Layout b = lp::generate_layout({kind, 0, seed, 0});
  ASSERT_EQ(a.piles.size(), b.piles.size());
  EXPECT_EQ(0, std::memcmp(a.piles.data(), b.piles.data(), a.piles.size() * sizeof(lp::Pile)));
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  const lp::Layout other = lp::generate_layout({kind, 0, seed + 100, 0});
  EXPECT_FALSE(other.piles.size() == a.piles.size() &&
               std::memcmp(a.piles.data(), other.piles.data(), a.piles.size() * sizeof(lp::Pile)) ==
                   0)
      << "another seed gives another field";
}

TEST_P(EveryLayout, TallPolesAreObstaclesThePlanWalksAround) {
  const auto [kind, seed] = GetParam();
  const lp::Limits limits;
  const lp::Layout base = lp::generate_layout({kind, 0, seed, 0});
  const lp::Layout tall = lp::generate_layout({kind, 0, seed, 2});
  ASSERT_EQ(tall.piles.size(), base.piles.size());
  ASSERT_FALSE(tall.raised.empty()) << "at least one pole on the way can be raised";
  EXPECT_LE(tall.raised.size(), 2u);

  const lp::Plan plan = lp::Planner(tall.piles, limits).plan(tall.start, tall.goal);
  ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << plan.reason;
  for (lp::PileIndex r : tall.raised) {
    EXPECT_GT(tall.piles[r].height, base.piles[r].height + limits.max_step_up);
    EXPECT_LE(tall.piles[r].height, 3.5);
    for (const lp::Configuration& q : plan.configurations)
      for (int k = 0; k < 4; ++k)
        EXPECT_NE(q[k], r) << "no leg stands on raised pole " << r;
  }
  expect_crossable_connected(tall);
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(lp::layout_name(std::get<0>(info.param))) + "_seed" +
         std::to_string(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(
    Layouts, EveryLayout,
    ::testing::Combine(::testing::Values(lp::LayoutKind::kCompetition, lp::LayoutKind::kGrid,
                                         lp::LayoutKind::kQuincunx, lp::LayoutKind::kRandom),
                       ::testing::Values(1u, 2u, 3u, 4u)),
    case_name);

TEST(Layout, CountsOutsideTheRangeAreRefused) {
  EXPECT_THROW(lp::generate_layout({lp::LayoutKind::kCompetition, 5, 1, 0}), std::invalid_argument);
  EXPECT_THROW(lp::generate_layout({lp::LayoutKind::kCompetition, 401, 1, 0}),
               std::invalid_argument);
  EXPECT_THROW(lp::generate_layout({lp::LayoutKind::kGrid, 1, 1, -1}), std::invalid_argument);
}

// A field no path crosses within the grip's reach is drawn again; when every attempt is such a
// field the error says so, with the least reach the last one forced (dancers made to stand at
// least 1.1 m apart: quincunx seed 3's fields then force about 1.76 m).
TEST(Layout, AFieldBeyondTheGripsReachIsRefusedSayingHowFar) {
  lp::Limits apart;
  apart.min_separation = 1.1;
  try {
    lp::generate_layout({lp::LayoutKind::kQuincunx, 0, 3, 0}, apart);
    FAIL() << "generated a field beyond reach";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    const std::string lead =
        "layout quincunx seed 3: no solvable layout in 16 attempts; last: every path makes the "
        "tail dancer reach more than 1.50 m for the head dancer's waist (at least ";
    ASSERT_EQ(what.substr(0, lead.size()), lead) << what;
    // To the millimetre, so that a reach just over 1.50 m does not read "at least 1.50 m".
    const std::string rest = what.substr(lead.size());
    ASSERT_EQ(rest.size(), std::string("1.765 m)").size()) << what;
    EXPECT_EQ(rest[1], '.') << what;
    EXPECT_EQ(rest.substr(5), " m)") << what;
    EXPECT_GT(std::stod(rest), 1.5) << what;
  }
}

TEST(Layout, ExplicitCountsAreExact) {
  for (lp::LayoutKind kind : {lp::LayoutKind::kCompetition, lp::LayoutKind::kGrid,
                              lp::LayoutKind::kQuincunx, lp::LayoutKind::kRandom})
    for (int n : {12, 37, 40}) {
      const lp::Layout layout = lp::generate_layout({kind, n, 7, 0});
      EXPECT_EQ(int(layout.piles.size()), n) << lp::layout_name(kind);
      expect_crossable_connected(layout);
    }
}

TEST(Layout, ALargeRandomFieldIsGeneratedAndSolvable) {
  const lp::Layout layout = lp::generate_layout({lp::LayoutKind::kRandom, 2000, 3, 0});
  ASSERT_EQ(layout.piles.size(), 2000u);
  const lp::Plan plan = lp::Planner(layout.piles, {}).plan(layout.start, layout.goal);
  EXPECT_EQ(plan.status, lp::PlanStatus::kFound) << plan.reason;
  expect_crossable_connected(layout);
}

TEST(Layout, NamesRoundTrip) {
  for (lp::LayoutKind kind : {lp::LayoutKind::kCompetition, lp::LayoutKind::kGrid,
                              lp::LayoutKind::kQuincunx, lp::LayoutKind::kRandom})
    EXPECT_EQ(lp::layout_from_name(lp::layout_name(kind)), kind);
  EXPECT_FALSE(lp::layout_from_name("spiral").has_value());
}

}  // namespace
