// Each legality condition on both sides of its boundary, from a stance known to be legal.

#include "planner/legality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/field.h"

namespace lp = liondance::planner;

namespace {

// A lion facing +x: head feet at x = 1.0, tail feet at x = 0.0, left feet at y = +0.25.
// Spreads 0.5 m, separation 1.0 m, all plates at 1.5 m.
struct Stance {
  lp::Piles piles{{1.0, 0.25, 1.5, 0.1},
                  {1.0, -0.25, 1.5, 0.1},
                  {0.0, 0.25, 1.5, 0.1},
                  {0.0, -0.25, 1.5, 0.1},
                  {5.0, 5.0, 1.5, 0.1}};
  lp::Configuration q{{0, 1, 2, 3}};
  lp::Limits limits;

  std::vector<lp::Condition> failures() const {
    std::vector<lp::Condition> out;
    for (const auto& v : lp::check_configuration(piles, limits, q))
      out.push_back(v.condition);
    return out;
  }
  bool legal() const {
    bool fast = lp::is_legal(piles, limits, q);
    EXPECT_EQ(fast, failures().empty()) << "is_legal and check_configuration disagree";
    return fast;
  }
};

bool fails(const Stance& s, lp::Condition c) {
  for (auto f : s.failures())
    if (f == c) return true;
  return false;
}

}  // namespace

TEST(Legality, ReferenceStanceIsLegal) {
  Stance s;
  EXPECT_TRUE(s.legal());
  EXPECT_TRUE(s.failures().empty());
}

TEST(Legality, L1DistinctPiles) {
  Stance s;
  s.q = {{0, 1, 2, 2}};
  EXPECT_FALSE(s.legal());
  EXPECT_TRUE(fails(s, lp::Condition::kDistinct));
}

TEST(Legality, L2TailBehindHead) {
  // Keep H = (1, 0) and T = (0, 0) (so d = +x) while the tail feet slide apart along x:
  // tail-left at (b, 0.25), tail-right at (-b, -0.25). Tail-left passes the head feet at b = 1.
  Stance s;
  s.limits.max_spread = 5.0;
  for (double b : {0.99, 1.01}) {
    s.piles[2] = {b, 0.25, 1.5, 0.1};
    s.piles[3] = {-b, -0.25, 1.5, 0.1};
    EXPECT_EQ(fails(s, lp::Condition::kTailBehind), b > 1.0) << b;
    EXPECT_EQ(s.legal(), b < 1.0) << b;
  }
}

TEST(Legality, L4SpreadBounds) {
  Stance s;
  for (double half : {0.126, 0.124, 0.499, 0.501}) {  // spreads 0.252, 0.248, 0.998, 1.002
    s.piles[0].y = half;
    s.piles[1].y = -half;
    bool inside = 2 * half >= s.limits.min_spread && 2 * half <= s.limits.max_spread;
    EXPECT_EQ(fails(s, lp::Condition::kFeet), !inside) << "spread " << 2 * half;
    EXPECT_EQ(s.legal(), inside);
  }
}

TEST(Legality, L4HeightGap) {
  Stance s;
  s.piles[3].height = 1.5 + 0.599;
  EXPECT_TRUE(s.legal());
  s.piles[3].height = 1.5 + 0.601;
  EXPECT_TRUE(fails(s, lp::Condition::kFeet));
  EXPECT_FALSE(s.legal());
}

TEST(Legality, L5SeparationBounds) {
  Stance s;
  for (double x : {0.701, 0.699, 1.599, 1.601}) {
    s.piles[0].x = s.piles[1].x = x;
    bool inside = x >= s.limits.min_separation && x <= s.limits.max_separation;
    EXPECT_EQ(fails(s, lp::Condition::kSeparation), !inside) << "separation " << x;
    EXPECT_EQ(s.legal(), inside);
  }
}

TEST(Legality, L6LegsNotCrossed) {
  Stance s;
  s.q = {{1, 0, 2, 3}};  // head dancer's feet swapped
  EXPECT_TRUE(fails(s, lp::Condition::kUncrossed));
  EXPECT_FALSE(s.legal());
  // Head feet at (1 + 0.2, e) and (1 - 0.2, -e): H and d stay put, cross(d, Pl - Pr) = 2e.
  for (double e : {0.001, -0.001}) {
    s.q = {{0, 1, 2, 3}};
    s.piles[0] = {1.2, e, 1.5, 0.1};
    s.piles[1] = {0.8, -e, 1.5, 0.1};
    EXPECT_EQ(fails(s, lp::Condition::kUncrossed), e < 0) << e;
    EXPECT_EQ(s.legal(), e > 0) << e;
  }
}

TEST(Legality, L3TransitionLimits) {
  lp::Limits limits;
  lp::Piles piles{{1.0, 0.25, 1.5, 0.1},
                  {1.0, -0.25, 1.5, 0.1},
                  {0.0, 0.25, 1.5, 0.1},
                  {0.0, -0.25, 1.5, 0.1},
                  {1.0, 0.25, 1.5, 0.1}};
  const lp::Configuration from{{0, 1, 2, 3}}, to{{4, 1, 2, 3}};
  auto step_fails = [&] {
    for (const auto& v : lp::check_transition(piles, limits, from, to))
      if (v.condition == lp::Condition::kStep) return true;
    return false;
  };
  auto graph_has_step = [&] {
    lp::Field field(piles, limits);
    for (auto b : field.steps_from(0))
      if (b == 4) return true;
    return false;
  };
  // Reach: the head-left foot steps forward by 0.999 then 1.001 m (head spread stays legal).
  for (double reach : {0.999, 1.001}) {
    piles[4] = {1.0 + reach, 0.25, 1.5, 0.1};
    limits.max_separation = 3.0;
    EXPECT_EQ(step_fails(), reach > limits.max_step) << reach;
    EXPECT_EQ(graph_has_step(), reach <= limits.max_step) << reach;
  }
  piles[4] = {1.3, 0.25, 1.5, 0.1};
  for (double dz : {0.499, 0.501, -0.599, -0.601}) {
    limits.max_height_gap = 2.0;
    piles[4].height = 1.5 + dz;
    if (dz < 0) limits.max_step_down = 0.6;
    bool ok = dz <= limits.max_step_up && -dz <= limits.max_step_down;
    EXPECT_EQ(step_fails(), !ok) << dz;
    EXPECT_EQ(graph_has_step(), ok) << dz;
  }
  // Two legs at once, or none, is not one step.
  EXPECT_FALSE(lp::check_transition(piles, limits, from, {{4, 1, 2, 3}}).empty() &&
               lp::check_transition(piles, limits, from, from).empty());
  EXPECT_FALSE(lp::check_transition(piles, limits, from, from).empty());
}

TEST(Legality, SwingClearanceIsOffByDefaultAndBlocksTallPilesWhenSet) {
  // Foot steps from pile 0 to pile 1 over a pile 0.8 m taller standing between them.
  lp::Piles piles{{0.0, 0.0, 1.0, 0.1}, {0.9, 0.0, 1.0, 0.1}, {0.45, 0.0, 1.8, 0.1}};
  lp::Limits limits;
  auto steps = [&] {
    lp::Field field(piles, limits);
    auto s = field.steps_from(0);
    return std::vector<lp::PileIndex>(s.begin(), s.end());
  };
  EXPECT_EQ(steps(), (std::vector<lp::PileIndex>{1}));
  limits.max_swing_lift = 0.9;
  EXPECT_EQ(steps(), (std::vector<lp::PileIndex>{1}));
  limits.max_swing_lift = 0.7;
  EXPECT_TRUE(steps().empty());
}

TEST(Legality, PostureCostIsZeroForAnEasyStanceAndGrowsWithSpread) {
  Stance s;
  lp::Limits& l = s.limits;
  double easy_spread = l.min_spread + (l.max_spread - l.min_spread) / 3;
  double easy_sep = (l.min_separation + l.max_separation) / 2;
  for (int i : {0, 2})
    s.piles[i].y = easy_spread / 2;
  for (int i : {1, 3})
    s.piles[i].y = -easy_spread / 2;
  s.piles[0].x = s.piles[1].x = easy_sep;
  EXPECT_NEAR(lp::posture_cost(s.piles, l, s.q), 0.0, 1e-12);
  double previous = 0.0;
  for (double half : {0.3, 0.4, 0.5}) {
    s.piles[0].y = half;
    s.piles[1].y = -half;
    double c = lp::posture_cost(s.piles, l, s.q);
    EXPECT_GT(c, previous);
    EXPECT_LE(c, 4.0);
    previous = c;
  }
}

// Pile order: x, y, height, radius. The head dancer's feet move ahead (the separation grows)
// and up or down; a head dancer standing lower costs as much reach as separation.
TEST(Legality, ConnectionCostGrowsWithSeparationAndAHeadDancerStandingLower) {
  Stance s;
  EXPECT_NEAR(lp::connection_cost(s.piles, s.q), 1.0 / 9.0, 1e-12);  // 1.0 m apart, level
  auto cost = [&s](double separation, double head_up) {
    lp::Piles piles = s.piles;
    for (int i : {0, 1}) {
      piles[i].x = separation;
      piles[i].height = 1.5 + head_up;
    }
    return lp::connection_cost(piles, s.q);
  };
  EXPECT_EQ(cost(0.9, 0.0), 0.0);
  EXPECT_NEAR(cost(1.2, 0.0), 1.0, 1e-12);  // ((1.2 - 0.9) / 0.3)^2
  EXPECT_NEAR(cost(1.5, 0.0), 4.0, 1e-12);
  EXPECT_NEAR(cost(0.9, -0.3), cost(1.2, 0.0), 1e-12);          // 0.3 m lower = 0.3 m further
  EXPECT_NEAR(cost(0.9, 0.3), std::pow(0.06 / 0.3, 2), 1e-12);  // higher costs a fifth
  double previous = 0.0;
  for (double separation : {1.0, 1.1, 1.3, 1.6}) {
    EXPECT_GT(cost(separation, 0.0), previous);
    previous = cost(separation, 0.0);
  }
}

// Leg by leg, horizontal only: heights do not count, and the order of the two does not either.
TEST(Legality, GroundDistanceSumsTheLegsHorizontally) {
  const lp::Piles piles{{0.0, 0.0, 1.0}, {3.0, 4.0, 2.5}, {1.0, 0.0, 0.5}, {1.0, 2.0, 1.0}};
  const lp::Configuration a{{0, 0, 2, 2}}, b{{1, 0, 3, 2}};
  EXPECT_EQ(lp::ground_distance(piles, a, a), 0.0);
  EXPECT_DOUBLE_EQ(lp::ground_distance(piles, a, b), 5.0 + 2.0);
  EXPECT_EQ(lp::ground_distance(piles, b, a), lp::ground_distance(piles, a, b));
}

TEST(Legality, MessagesNameTheConditionAndTheNumbers) {
  Stance s;
  s.piles[0].y = 0.7;  // head spread 0.95 -> fine; make it 1.2
  s.piles[1].y = -0.5;
  std::string text = lp::describe(lp::check_configuration(s.piles, s.limits, s.q));
  EXPECT_NE(text.find("L4"), std::string::npos) << text;
  EXPECT_NE(text.find("1.200"), std::string::npos) << text;
  EXPECT_NE(text.find("max_spread 1"), std::string::npos) << text;
}

// L1 with plates that hold both feet: one dancer may share a plate of at least
// shared_plate_radius (its spread and left-right tests waived), never the two dancers.
TEST(Legality, L1OneDancerSharesOnlyABigPlateAndNeverWithTheOther) {
  Stance s;
  s.q = {{0, 1, 2, 2}};  // tail dancer's feet together on pile 2 (radius 0.1)
  for (double radius : {0.179, 0.18, 0.19}) {
    s.piles[2].radius = radius;
    EXPECT_EQ(s.legal(), radius >= s.limits.shared_plate_radius) << radius;
    EXPECT_EQ(fails(s, lp::Condition::kDistinct), radius < s.limits.shared_plate_radius);
    EXPECT_FALSE(fails(s, lp::Condition::kFeet)) << "no spread on one plate";
    EXPECT_FALSE(fails(s, lp::Condition::kUncrossed));
  }
  s.piles[2].radius = 0.3;
  s.q = {{2, 1, 2, 3}};  // head-left on the tail dancer's plate: never, whatever its size
  EXPECT_FALSE(s.legal());
  EXPECT_TRUE(fails(s, lp::Condition::kDistinct));
  // Both dancers each on one plate: L2, L5 and L7 use the plate centres.
  s.piles[0].radius = 0.3;
  s.q = {{0, 0, 2, 2}};
  EXPECT_TRUE(s.legal());
  s.limits.shared_plate_radius = 0.5;
  EXPECT_FALSE(s.legal());
  // A dancer on one plate costs no spread in the posture.
  s.limits.shared_plate_radius = 0.18;
  const lp::Configuration apart{{0, 1, 2, 3}}, together{{0, 1, 2, 2}};
  EXPECT_LT(lp::posture_cost(s.piles, s.limits, together),
            lp::posture_cost(s.piles, s.limits, apart) + 1e-12);
}

// L7: the separation against the grip table's interval for the plates' dz, on both sides of
// its maximum, level and with the head dancer higher; nothing when the grip is off.
TEST(Legality, L7GripHoldsWithinTheTablesReach) {
  Stance s;
  s.limits.grip = lp::GripReach(lp::Troupe{});
  for (double up : {0.0, 0.4, -0.3}) {
    const double reach = s.limits.grip.max_separation(up);
    ASSERT_GT(reach, s.limits.min_separation);
    ASSERT_LT(reach, s.limits.max_separation);
    for (double x : {reach - 0.002, reach + 0.002}) {
      s.piles[0] = {x, 0.25, 1.5 + up, 0.1};
      s.piles[1] = {x, -0.25, 1.5 + up, 0.1};
      const bool inside = x <= reach;
      EXPECT_EQ(fails(s, lp::Condition::kGrip), !inside) << "dz " << up << " separation " << x;
      // The margin is what is left to the table's edge: negative beyond it.
      EXPECT_NEAR(lp::grip_margin(s.piles, s.limits, s.q), reach - x, 1e-9);
      EXPECT_EQ(s.legal(), inside);
      lp::Limits off = s.limits;
      off.grip = {};
      EXPECT_TRUE(lp::is_legal(s.piles, off, s.q));
      EXPECT_TRUE(std::isinf(lp::grip_margin(s.piles, off, s.q)));
    }
  }
  // Where no separation holds (a head dancer 1.2 m higher), the message says so.
  s.piles[0] = {1.0, 0.25, 2.7, 0.1};
  s.piles[1] = {1.0, -0.25, 2.7, 0.1};
  s.limits.max_height_gap = 2.0;
  const std::string text = lp::describe(lp::check_configuration(s.piles, s.limits, s.q));
  EXPECT_NE(text.find("L7 (grip)"), std::string::npos) << text;
  EXPECT_NE(text.find("at no separation"), std::string::npos) << text;
  EXPECT_NE(text.find("plates 1.200 m higher"), std::string::npos) << text;
}

// L3 for jumps: each foot within max_jump, max_jump_up and max_jump_down of its take-off
// plate; jumps off makes any two-foot move illegal; a move of one foot of each dancer, or
// three feet, is no move.
TEST(Legality, L3JumpLimitsPerFoot) {
  lp::Limits limits;
  lp::Piles piles{{1.0, 0.25, 1.5, 0.19},  {1.0, -0.25, 1.5, 0.19}, {0.0, 0.25, 1.5, 0.19},
                  {0.0, -0.25, 1.5, 0.19}, {0.0, 0.0, 1.5, 0.19},   {0.0, 0.0, 1.5, 0.19}};
  const lp::Configuration from{{0, 1, 2, 3}}, to{{4, 5, 2, 3}};
  auto step_fails = [&] {
    for (const auto& v : lp::check_transition(piles, limits, from, to))
      if (v.condition == lp::Condition::kStep) return true;
    return false;
  };
  limits.max_separation = 3.0;
  for (double reach : {1.899, 1.901}) {  // the head dancer's jump ahead, both feet
    piles[4] = {1.0 + reach, 0.25, 1.5, 0.19};
    piles[5] = {1.0 + reach, -0.25, 1.5, 0.19};
    EXPECT_EQ(step_fails(), reach > limits.max_jump) << reach;
    lp::Field field(piles, limits);
    auto jumps = field.jumps_from(0);
    EXPECT_EQ(std::count(jumps.begin(), jumps.end(), 4) == 1, reach <= limits.max_jump);
  }
  limits.max_height_gap = 2.0;
  for (double dz : {0.599, 0.601, -1.199, -1.201}) {
    piles[4] = {1.5, 0.25, 1.5 + dz, 0.19};
    piles[5] = {1.5, -0.25, 1.5, 0.19};
    const bool ok = dz <= limits.max_jump_up && -dz <= limits.max_jump_down;
    EXPECT_EQ(step_fails(), !ok) << dz;
  }
  piles[4] = {1.5, 0.25, 1.5, 0.19};
  EXPECT_FALSE(step_fails());
  limits.max_jump = 0.0;
  EXPECT_TRUE(step_fails()) << "jumps off";
  limits.max_jump = 1.9;
  for (const lp::Configuration& none :
       {lp::Configuration{{4, 1, 5, 3}}, lp::Configuration{{4, 5, 2, 0}}}) {
    const std::string text = lp::describe(lp::check_transition(piles, limits, from, none));
    EXPECT_NE(text.find("L3 (one move within reach): "), std::string::npos) << text;
    EXPECT_NE(text.find("a move is one leg, both feet of one dancer, or all four feet"),
              std::string::npos)
        << text;
  }
}

// The lion's jump in flight: the dancers swapping ends passes the tail dancer through the head
// dancer at mid-flight (L2); a jump 1.2 m ahead with the tail dancer on the plates the head
// dancer left holds the belt throughout when the tail dancer leaves a moment after (lag 0),
// not when it waits for the head dancer to land (lag 1: 2.4 m apart).
TEST(Legality, LionJumpFlightKeepsTheTailBehindAndTheGrip) {
  lp::Limits limits;
  limits.grip = lp::GripReach(lp::Troupe{});
  lp::Piles piles;
  for (double x : {0.0, 1.2, 2.4})
    piles.push_back({x, 0.0, 1.5, 0.19});
  const lp::Configuration q{{1, 1, 0, 0}}, ahead{{2, 2, 1, 1}}, swapped{{0, 0, 1, 1}};
  ASSERT_TRUE(lp::is_legal(piles, limits, q));
  ASSERT_TRUE(lp::is_legal(piles, limits, ahead));
  EXPECT_TRUE(lp::flight_is_legal(piles, limits, q, ahead));
  EXPECT_TRUE(lp::check_transition(piles, limits, q, ahead).empty());
  EXPECT_FALSE(lp::flight_is_legal(piles, limits, q, swapped));
  const auto swap = lp::check_flight(piles, limits, q, swapped);
  ASSERT_FALSE(swap.empty());
  EXPECT_EQ(swap.front().condition, lp::Condition::kTailBehind);
  EXPECT_NE(swap.front().detail.find("mid-flight"), std::string::npos);

  // The tail dancer leaving only as the head dancer lands: the middle of the span, reported
  // first, is that moment.
  limits.lion_jump_lag = 1.0;
  EXPECT_FALSE(lp::flight_is_legal(piles, limits, q, ahead));
  const std::string text = lp::describe(lp::check_transition(piles, limits, q, ahead));
  EXPECT_NE(text.find("as the head dancer lands"), std::string::npos) << text;
  EXPECT_NE(text.find("L7"), std::string::npos) << text;
  EXPECT_NE(text.find("L5"), std::string::npos) << text;
  // A short lag keeps the dancers within the grip of each other here; a long one does not.
  limits.lion_jump_lag = 0.05;
  EXPECT_TRUE(lp::flight_is_legal(piles, limits, q, ahead));
  limits.lion_jump_lag = 0.5;
  EXPECT_FALSE(lp::flight_is_legal(piles, limits, q, ahead));
}
