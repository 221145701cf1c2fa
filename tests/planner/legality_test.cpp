// Each legality condition on both sides of its boundary, from a stance known to be legal.

#include "planner/legality.h"

#include <gtest/gtest.h>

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
