// Generated layouts: solvable, crossable without the dancers letting go, legal at both ends, within
// the ranges docs/layouts.md gives, deterministic, and --tall raises real obstacles that the plan
// then walks around. Competition sets at real spacing: poles 1.2-1.8 m apart, a dancer's feet on
// one plate, crossed in lion's jumps along a route within the performers' grip.

#include "planner/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "planner/connection_bound.h"
#include "planner/field.h"
#include "planner/legality.h"
#include "planner/move.h"
#include "planner/search.h"
#include "planner/troupe.h"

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

// Some legal path of steps keeps the tail dancer's reach of the head dancer's waist within 1.5 m
// (docs/layouts.md, Always solvable).
void expect_crossable_connected(const lp::Layout& layout) {
  lp::Limits steps;
  steps.max_jump = 0.0;
  const lp::Field field(layout.piles, steps);
  const lp::ConnectionBound bound = lp::connection_bound(field, layout.start, layout.goal);
  ASSERT_EQ(bound.status, lp::PlanStatus::kFound);
  EXPECT_LE(bound.reach, 1.5);
}

lp::Vec2 stance_centre(const lp::Piles& piles, const lp::Configuration& q) {
  lp::Vec2 sum;
  for (int k = 0; k < 4; ++k)
    sum = sum + piles[q[k]].ground();
  return 0.25 * sum;
}

// "Meaningful": the lion crosses the middle of the set (along x), from a start before it to a
// goal beyond it, in more than one move; it does not shuffle in place.
void expect_crosses_the_set(const lp::Layout& layout, const lp::Plan& plan) {
  double lo = INFINITY, hi = -INFINITY;
  for (const lp::Pile& p : layout.piles) {
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
  }
  const double middle = 0.5 * (lo + hi);
  EXPECT_LT(stance_centre(layout.piles, layout.start).x, middle);
  EXPECT_GT(stance_centre(layout.piles, layout.goal).x, middle);
  EXPECT_GE(plan.configurations.size(), 3u);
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
  expect_crosses_the_set(layout, plan);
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

// Raised poles stand higher than a foot climbs or jumps from any other pole within a jump's
// reach, at most 3.5 m, and further than a step from each other (obstacles, not a wall).
void expect_raised_out_of_reach(const lp::Layout& tall, const lp::Limits& limits) {
  const double reach = std::max(limits.max_step, limits.max_jump);
  const double climb = std::max(limits.max_step_up, limits.max_jump_up);
  auto raised = [&](std::size_t i) {
    return std::find(tall.raised.begin(), tall.raised.end(), i) != tall.raised.end();
  };
  for (lp::PileIndex r : tall.raised) {
    const lp::Pile& p = tall.piles[r];
    EXPECT_LE(p.height, 3.5);
    for (std::size_t o = 0; o < tall.piles.size(); ++o) {
      const double d = std::hypot(tall.piles[o].x - p.x, tall.piles[o].y - p.y);
      if (o == r || d > reach) continue;
      if (raised(o)) {
        EXPECT_GT(d, limits.max_step) << "raised poles " << r << " and " << o;
      } else {
        EXPECT_GT(p.height, tall.piles[o].height + climb) << r << " beside " << o;
      }
    }
  }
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
  expect_raised_out_of_reach(tall, limits);
  for (lp::PileIndex r : tall.raised) {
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

// A field no path of steps crosses within the grip's reach is drawn again; when every attempt is
// such a field the error says so, with the least reach the last one forced (in the paper's model,
// steps only and a foot to each pole, dancers made to stand at least 1.1 m apart: quincunx seed
// 3's fields then force about 1.76 m).
TEST(Layout, AFieldBeyondTheGripsReachIsRefusedSayingHowFar) {
  lp::Limits apart;
  apart.min_separation = 1.1;
  apart.max_jump = 0.0;
  apart.shared_plate_radius = 1.0;
  try {
    lp::generate_layout({lp::LayoutKind::kQuincunx, 0, 3, 0}, apart);
    FAIL() << "generated a field beyond reach";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    const std::string lead =
        "layout quincunx seed 3: no solvable layout in 16 attempts; last: every path of steps "
        "makes the tail dancer reach more than 1.50 m for the head dancer's waist (at least ";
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

TEST(Layout, SpacingNamesRoundTripAndCloseIsTheDefault) {
  for (lp::LayoutSpacing spacing : {lp::LayoutSpacing::kClose, lp::LayoutSpacing::kReal})
    EXPECT_EQ(lp::spacing_from_name(lp::spacing_name(spacing)), spacing);
  EXPECT_FALSE(lp::spacing_from_name("wide").has_value());
  EXPECT_EQ(lp::LayoutOptions{}.spacing, lp::LayoutSpacing::kClose);
}

// Real spacing ------------------------------------------------------------------------------

lp::LayoutOptions real_set(std::uint64_t seed, int count = 0, int tall = 0) {
  lp::LayoutOptions options;
  options.kind = lp::LayoutKind::kCompetition;
  options.count = count;
  options.seed = seed;
  options.tall = tall;
  options.spacing = lp::LayoutSpacing::kReal;
  return options;
}

// What shot files plan with (shot/shot.h, which the planner library does not link) and `piles`
// checks with: the performers' grip on, the dancers allowed closer, the costume's length.
lp::Limits shot_like(const lp::Troupe& troupe = {}) {
  lp::Limits l;
  l.min_separation = 0.6;
  l.max_separation = lp::costume_separation(troupe);
  l.grip = lp::GripReach(troupe);
  return l;
}

// The poles as real competition sets have them: nearest neighbours 1.2-1.8 m apart, 0.8-3.0 m
// high, 38 cm plates; heights that rise and fall by `relief` or more (as far as the grip lets
// the route climb), and a tall pole (0.25 m above every pole within 1.8 m) 2.0 m high or more.
void expect_real_geometry(const lp::Layout& layout, int count, double relief = 0.8) {
  const lp::LayoutSpec spec =
      lp::layout_spec(lp::LayoutKind::kCompetition, lp::LayoutSpacing::kReal);
  EXPECT_EQ(spec.min_height, 0.8);
  EXPECT_EQ(spec.max_height, 3.0);
  ASSERT_EQ(int(layout.piles.size()), count);
  int tall_poles = 0;
  double lowest = INFINITY, highest = 0.0;
  for (std::size_t i = 0; i < layout.piles.size(); ++i) {
    const lp::Pile& p = layout.piles[i];
    EXPECT_GE(p.height, 0.8) << "pile " << i;
    EXPECT_LE(p.height, 3.0) << "pile " << i;
    EXPECT_EQ(p.radius, 0.19) << "pile " << i;
    const double nn = nearest_neighbour(layout.piles, i);
    EXPECT_GE(nn, 1.2) << "pile " << i;
    EXPECT_LE(nn, 1.8) << "pile " << i;
    double top = 0.0;
    for (std::size_t j = 0; j < layout.piles.size(); ++j)
      if (j != i && std::hypot(p.x - layout.piles[j].x, p.y - layout.piles[j].y) <= 1.8)
        top = std::max(top, layout.piles[j].height);
    tall_poles += p.height >= top + 0.25;
    lowest = std::min(lowest, p.height);
    highest = std::max(highest, p.height);
  }
  EXPECT_GE(tall_poles, 1) << "a tall pole";
  EXPECT_GE(highest, 2.0);
  EXPECT_GE(highest - lowest, relief) << "heights rise and fall";
}

// Each dancer stands with both feet on one plate, the tail dancer on a plate behind the head
// dancer's, legal under shot limits (shared plates: radius 0.19 >= 0.18; the grip holds).
void expect_one_plate_each(const lp::Layout& layout, const lp::Configuration& q) {
  const lp::Limits limits = shot_like();
  ASSERT_GE(layout.piles[q[0]].radius, limits.shared_plate_radius);
  EXPECT_EQ(q[0], q[1]);
  EXPECT_EQ(q[2], q[3]);
  EXPECT_NE(q[0], q[2]);
  EXPECT_TRUE(lp::is_legal(layout.piles, limits, q))
      << lp::describe(lp::check_configuration(layout.piles, limits, q));
  EXPECT_GT(layout.piles[q[0]].x, layout.piles[q[2]].x) << "facing along the lane (+x)";
}

// The grip's spare reach at one moment: the dancers' feet midpoints at a separation and a dz.
double grip_spare(const lp::Limits& limits, lp::Vec2 head, lp::Vec2 tail, double dz) {
  return limits.grip.max_separation(dz) - lp::length(head - tail);
}

class RealSpacing : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(RealSpacing, PolesStandAsAtCompetitions) {
  const lp::Layout layout = lp::generate_layout(real_set(GetParam()), shot_like());
  expect_real_geometry(layout, 21);
  EXPECT_TRUE(layout.raised.empty());
  EXPECT_EQ(layout.attempt, 0) << "the first field drawn is crossable: by design, not by retries";
}

TEST_P(RealSpacing, EachDancerStandsOnOnePlateAtBothEnds) {
  const lp::Layout layout = lp::generate_layout(real_set(GetParam()), shot_like());
  expect_one_plate_each(layout, layout.start);
  expect_one_plate_each(layout, layout.goal);
  // At the very ends: the tail dancer on the first pole along x, the head dancer on the last.
  auto by_x = [&](lp::PileIndex a, lp::PileIndex b) {
    return layout.piles[a].x < layout.piles[b].x;
  };
  std::vector<lp::PileIndex> order(layout.piles.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = lp::PileIndex(i);
  std::sort(order.begin(), order.end(), by_x);
  EXPECT_EQ(layout.start[2], order.front());
  EXPECT_EQ(layout.goal[0], order.back());
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      EXPECT_NE(layout.start[a], layout.goal[b]) << "the goal shares no pile with the start";
}

// With the grip on, the lion crosses in lion's jumps along the route: the tail dancer lands on
// the plate the head dancer has just left, every jump 1.25-1.38 m, and every stance keeps 0.04 m
// of the grip's reach in hand. No step reaches the next pole.
TEST_P(RealSpacing, IsCrossedInLionsJumpsWithTheGripOn) {
  const lp::Limits limits = shot_like();
  const lp::Layout layout = lp::generate_layout(real_set(GetParam()), limits);
  const lp::Plan plan = lp::Planner(layout.piles, limits).plan(layout.start, layout.goal);
  ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << plan.reason;
  expect_crosses_the_set(layout, plan);
  const lp::Piles& piles = layout.piles;
  for (std::size_t i = 0; i < plan.configurations.size(); ++i) {
    const lp::Configuration& q = plan.configurations[i];
    EXPECT_GE(
        grip_spare(limits, piles[q[0]].ground(), piles[q[2]].ground(), lp::dancers_dz(piles, q)),
        0.04 - 1e-9)
        << "configuration " << i;
    if (i + 1 == plan.configurations.size()) break;
    const lp::Configuration& next = plan.configurations[i + 1];
    EXPECT_TRUE(lp::check_transition(piles, limits, q, next).empty())
        << lp::describe(lp::check_transition(piles, limits, q, next));
    ASSERT_EQ(lp::transition_kind(q, next), lp::MoveKind::kLionJump) << "move " << i;
    EXPECT_EQ(next[2], q[0]) << "the tail dancer lands where the head dancer stood";
    const double jump = lp::length(piles[next[0]].ground() - piles[q[0]].ground());
    EXPECT_GE(jump, 1.25 - 1e-9) << "move " << i;
    EXPECT_LE(jump, 1.38 + 1e-9) << "move " << i;
  }
  lp::Limits steps = limits;
  steps.max_jump = 0.0;
  EXPECT_EQ(lp::Planner(piles, steps).plan(layout.start, layout.goal).status,
            lp::PlanStatus::kNoPath);
}

// The route follows the performers' grip whether or not the limits check it: the library's
// limits (no grip) give bitwise the field shot limits give.
TEST_P(RealSpacing, SameSeedGivesBitwiseTheSameField) {
  const lp::Layout a = lp::generate_layout(real_set(GetParam()), shot_like());
  const lp::Layout b = lp::generate_layout(real_set(GetParam()), shot_like());
  const lp::Layout library = lp::generate_layout(real_set(GetParam()));
  for (const lp::Layout* other : {&b, &library}) {
    ASSERT_EQ(a.piles.size(), other->piles.size());
    EXPECT_EQ(0,
              std::memcmp(a.piles.data(), other->piles.data(), a.piles.size() * sizeof(lp::Pile)));
    EXPECT_EQ(a.start, other->start);
    EXPECT_EQ(a.goal, other->goal);
  }
  const lp::Layout other = lp::generate_layout(real_set(GetParam() + 100), shot_like());
  EXPECT_NE(0, std::memcmp(a.piles.data(), other.piles.data(), a.piles.size() * sizeof(lp::Pile)))
      << "another seed gives another field";
}

TEST_P(RealSpacing, TallPolesAreObstaclesThePlanJumpsAround) {
  const lp::Limits limits;
  const lp::Layout base = lp::generate_layout(real_set(GetParam()));
  const lp::Layout tall = lp::generate_layout(real_set(GetParam(), 0, 2));
  ASSERT_EQ(tall.piles.size(), base.piles.size());
  ASSERT_FALSE(tall.raised.empty()) << "a pole on the way can be raised";
  EXPECT_LE(tall.raised.size(), 2u);
  expect_raised_out_of_reach(tall, limits);
  const lp::Plan plan = lp::Planner(tall.piles, limits).plan(tall.start, tall.goal);
  ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << plan.reason;
  for (lp::PileIndex r : tall.raised)
    for (const lp::Configuration& q : plan.configurations)
      for (int k = 0; k < 4; ++k)
        EXPECT_NE(q[k], r) << "no foot lands on raised pole " << r;
}

INSTANTIATE_TEST_SUITE_P(LayoutsReal, RealSpacing, ::testing::Range<std::uint64_t>(1, 21),
                         [](const ::testing::TestParamInfo<std::uint64_t>& seed) {
                           return "seed" + std::to_string(seed.param);
                         });

TEST(LayoutRealSpacing, ExplicitCountsAreExactAndCrossedWithTheGripOn) {
  const lp::Limits limits = shot_like();
  for (int n : {12, 30, 37, 40, 400}) {
    const lp::Layout layout = lp::generate_layout(real_set(7, n), limits);
    expect_real_geometry(layout, n);
    EXPECT_EQ(layout.attempt, 0) << n << " poles";
    const lp::Plan plan = lp::Planner(layout.piles, limits).plan(layout.start, layout.goal);
    ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << n << " poles: " << plan.reason;
    for (const lp::Move& m : lp::moves_of(layout.piles, plan.configurations))
      EXPECT_EQ(m.kind, lp::MoveKind::kLionJump) << n << " poles";
  }
}

// The route is laid for the grip the limits carry: performers whose head dancer sits back less
// hold the belt less far, and the route's jumps shorten to keep 0.04 m of it in hand; with no
// sit-back the grip holds no jump of 1.25 m between level plates, and real spacing is refused.
TEST(LayoutRealSpacing, TheRouteFollowsTheGripModel) {
  lp::Troupe shorter;
  shorter.head_sit_back = 0.05;
  const lp::Limits limits = shot_like(shorter);
  ASSERT_LT(limits.grip.max_separation(0.0), shot_like().grip.max_separation(0.0));
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const lp::Layout layout = lp::generate_layout(real_set(seed), limits);
    expect_real_geometry(layout, 21, 0.4);
    const lp::Plan plan = lp::Planner(layout.piles, limits).plan(layout.start, layout.goal);
    ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << "seed " << seed << ": " << plan.reason;
    for (const lp::Configuration& q : plan.configurations)
      EXPECT_GE(grip_spare(limits, layout.piles[q[0]].ground(), layout.piles[q[2]].ground(),
                           lp::dancers_dz(layout.piles, q)),
                0.04 - 1e-9)
          << "seed " << seed;
  }
  lp::Troupe upright;
  upright.head_sit_back = 0.0;
  try {
    lp::generate_layout(real_set(1), shot_like(upright));
    FAIL() << "laid a route the grip cannot hold";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("real spacing needs route jumps of 1.25 m"),
              std::string::npos)
        << e.what();
  }
}

TEST(LayoutRealSpacing, IsForCompetitionSetsAndNeedsJumps) {
  lp::LayoutOptions grid = real_set(1);
  grid.kind = lp::LayoutKind::kGrid;
  EXPECT_THROW(lp::generate_layout(grid), std::invalid_argument);
  lp::Limits steps;
  steps.max_jump = 0.0;
  EXPECT_THROW(lp::generate_layout(real_set(1), steps), std::invalid_argument);
  EXPECT_THROW(lp::generate_layout(real_set(1, 11)), std::invalid_argument);
}

}  // namespace
