// Jumps: a dancer's jump and the lion's jump fly ballistic arcs over the plates, both feet of a
// jumping dancer leaving and landing together, on plates shared by both feet.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "anim/flight.h"
#include "anim/performance.h"
#include "anim/quality.h"

namespace liondance::anim {
namespace {

using planner::Configuration;
using planner::MoveKind;
using planner::Piles;

// When each of a dancer's feet leaves its plate and lands again, sampled every millisecond.
struct Contact {
  std::array<double, 2> off{-1.0, -1.0};
  std::array<double, 2> on{-1.0, -1.0};
};
Contact contact(const Performance& perf, int dancer) {
  Contact c;
  bool was[2] = {true, true};
  for (double t = 0.0; t <= perf.duration(); t += 1e-3)
    for (int side = 0; side < 2; ++side) {
      const bool planted = perf.foot_at(2 * dancer + side, t).planted;
      if (was[side] && !planted && c.off[side] < 0.0) c.off[side] = t;
      if (!was[side] && planted && c.on[side] < 0.0) c.on[side] = t;
      was[side] = planted;
    }
  return c;
}

void expect_clean(const QualityReport& r, const char* what) {
  EXPECT_LE(r.planted_slide_mm, 1e-6) << what;
  EXPECT_LE(r.penetration_mm, 1e-6) << what;
  EXPECT_EQ(r.ik_failures, 0) << what;
  EXPECT_EQ(r.limit_violations, 0) << what << " worst " << r.worst_limit_dof;
  EXPECT_EQ(r.sole_outside_plate, 0) << what;
  EXPECT_EQ(r.soles_overlapping, 0) << what;
  EXPECT_LE(r.plate_offset_mm, 1e-6 + 40.0) << what;  // a raised heel moves the sole centre
  EXPECT_GE(r.min_body_distance_m, 0.0) << what;
  EXPECT_LE(r.max_joint_jerk, QualityReport::kPopJerk) << what;
}

// The airtime of a standing long jump (a 45-degree launch) between plates `distance` apart,
// the landing plate `rise` higher.
double standing_long_jump(double distance, double rise) {
  return std::sqrt(2.0 * (distance - rise) / kGravity);
}

// The head dancer jumps 1.5 m sideways from one plate to another, both feet on each, its
// partner standing: both feet leave and land together, the airtime is a standing long jump's,
// the pelvis falls at g in the air, and the tail dancer's hands stay on the belt.
TEST(Jump, ADancersJumpIsABallisticFlight) {
  const Piles piles{{0.0, 0.0, 1.0}, {0.9, 0.75, 1.0}, {0.9, -0.75, 1.0}};
  const Performance perf(piles, {{{1, 1, 0, 0}}, {{2, 2, 0, 0}}});
  ASSERT_EQ(perf.transitions().size(), 1u);
  EXPECT_EQ(perf.transitions()[0].kind, MoveKind::kJump);
  ASSERT_EQ(perf.flights().size(), 1u);
  const Flight& f = perf.flights()[0];
  EXPECT_EQ(f.dancer, kHeadDancer);

  const Contact c = contact(perf, kHeadDancer);
  EXPECT_NEAR(c.off[0], c.off[1], 1.5e-3) << "the feet leave together";
  EXPECT_NEAR(c.on[0], c.on[1], 1.5e-3) << "and land together";
  const double airtime = c.on[0] - c.off[0];
  EXPECT_NEAR(airtime, standing_long_jump(1.5, 0.0), 2e-3);
  EXPECT_GT(airtime, 0.45);
  // The tail dancer's feet never leave.
  EXPECT_LT(contact(perf, kTailDancer).off[0], 0.0);

  // In the air the pelvis falls at g and moves at a steady speed across.
  const double h = 1e-3;
  for (double u : {0.3, 0.5, 0.7}) {
    const double t = c.off[0] + u * airtime;
    const Vec3 a = perf.pose_at(t - h).pose[kHeadDancer].root;
    const Vec3 b = perf.pose_at(t).pose[kHeadDancer].root;
    const Vec3 d = perf.pose_at(t + h).pose[kHeadDancer].root;
    EXPECT_NEAR((a.z - 2.0 * b.z + d.z) / (h * h), -kGravity, 0.05) << "u " << u;
    EXPECT_NEAR((a.y - 2.0 * b.y + d.y) / (h * h), 0.0, 0.05) << "u " << u;
  }
  // The feet come down on the plate they fly to and stay there.
  const DancerPoses end = perf.pose_at(perf.duration());
  EXPECT_EQ(perf.plants()[end.feet[0].plant].pile, 2u);
  EXPECT_EQ(perf.plants()[end.feet[1].plant].pile, 2u);

  const QualityReport r = measure_quality(perf);
  expect_clean(r, "head dancer's jump");
  EXPECT_LE(r.max_grip_gap_mm, 5.0);
  EXPECT_EQ(r.grip_off_fraction, 0.0);
}

// A pile rising between the plates: the flight goes over it by the clearance.
TEST(Jump, AFlightClearsThePlatesUnderItsPath) {
  const Piles piles{{0.0, 0.0, 1.0}, {0.9, 0.75, 1.0}, {0.9, -0.75, 1.0}, {0.9, 0.0, 1.5}};
  const Performance perf(piles, {{{1, 1, 0, 0}}, {{2, 2, 0, 0}}});
  ASSERT_EQ(perf.flights().size(), 1u);
  const Flight& f = perf.flights()[0];
  ASSERT_EQ(f.corridor.size(), 1u);
  EXPECT_EQ(f.corridor[0], 3u);
  EXPECT_GT(f.airtime(), std::sqrt(2.0 * 1.5 / kGravity) + 0.05) << "a higher arc";
  const QualityReport r = measure_quality(perf);
  EXPECT_GE(r.min_swing_clearance_m, Performance::kClearance);
  EXPECT_LT(r.min_swing_clearance_m, 1.0) << "the feet did pass over the pile";
  expect_clean(r, "jump over a pile");
}

// Jumping up onto a higher plate and down from it: the feet come down onto the plate from above
// and never into a plate's side.
TEST(Jump, JumpsUpAndDownLandFromAbove) {
  for (const double rise : {0.4, -0.6}) {
    SCOPED_TRACE(rise);
    const Piles piles{{0.0, 0.0, 1.0}, {0.9, 0.75, 1.0}, {0.9, -0.75, 1.0 + rise}};
    const Performance perf(piles, {{{1, 1, 0, 0}}, {{2, 2, 0, 0}}});
    ASSERT_EQ(perf.flights().size(), 1u);
    const Flight& f = perf.flights()[0];
    EXPECT_LT(f.landing_velocity().z, 0.0) << "descending as it lands";
    EXPECT_GE(f.airtime(), standing_long_jump(1.5, rise) - 1e-9);
    const QualityReport r = measure_quality(perf);
    expect_clean(r, rise > 0.0 ? "jump up" : "jump down");
  }
}

// The lion's jump along a line of poles 1.2 m apart: the head dancer leaps to the next pole and
// the tail dancer, a moment after, onto the pole the head dancer has just left.
TEST(Jump, TheTailDancerLeapsAMomentAfterTheHeadDancer) {
  const Piles piles{{0.0, 0.0, 1.0}, {1.2, 0.0, 1.0}, {2.4, 0.0, 1.0}};
  Rhythm rhythm;
  rhythm.lion_jump_lag = 0.15;
  const Performance perf(piles, {{{1, 1, 0, 0}}, {{2, 2, 1, 1}}}, rhythm);
  ASSERT_EQ(perf.transitions().size(), 1u);
  EXPECT_EQ(perf.transitions()[0].kind, MoveKind::kLionJump);
  ASSERT_EQ(perf.flights().size(), 2u);
  const Flight& head = perf.flights()[perf.transitions()[0].flight[kHeadDancer]];
  const Flight& tail = perf.flights()[perf.transitions()[0].flight[kTailDancer]];
  EXPECT_NEAR(tail.t_off - head.t_off, rhythm.lion_jump_lag * head.airtime(), 1e-9);
  const Contact h = contact(perf, kHeadDancer), t = contact(perf, kTailDancer);
  for (const Contact* c : {&h, &t}) {
    EXPECT_NEAR(c->off[0], c->off[1], 1.5e-3);
    EXPECT_NEAR(c->on[0], c->on[1], 1.5e-3);
  }
  EXPECT_GT(t.off[0], h.off[0]) << "the tail dancer leaves after the head dancer";
  EXPECT_GT(t.on[0], h.off[0]) << "and lands on its plate once it has left";
  EXPECT_NEAR(h.on[0] - h.off[0], standing_long_jump(1.2, 0.0), 2e-3);
  EXPECT_NEAR(t.on[0] - t.off[0], standing_long_jump(1.2, 0.0), 2e-3);
  // The grip is not barred here: the planner checks the flight with its own lag (none by
  // default), and this one leaves the tail dancer a tenth of the jump behind mid-flight.
  const QualityReport r = measure_quality(perf);
  expect_clean(r, "lion's jump");
}

// With the planner's lag (none by default) the dancers fly together, the tail dancer's hands on
// the head dancer's belt from the crouch to the landing.
TEST(Jump, TheHandsStayOnTheBeltThroughTheLionsJump) {
  const Piles piles{{0.0, 0.0, 1.0}, {1.2, 0.0, 1.0}, {2.4, 0.0, 1.0}};
  const Performance perf(piles, {{{1, 1, 0, 0}}, {{2, 2, 1, 1}}});
  ASSERT_EQ(perf.flights().size(), 2u);
  const Flight& head = perf.flights()[perf.transitions()[0].flight[kHeadDancer]];
  double widest = 0.0;
  int in_air = 0;
  for (double t = head.t_begin; t <= head.t_end; t += 1.0 / 480.0) {
    const DancerPoses p = perf.pose_at(t);
    widest = std::max(widest, p.grip_gap);
    in_air += !p.feet[0].planted && !p.feet[2].planted;
  }
  EXPECT_GT(in_air, 100);
  EXPECT_LE(widest, 0.005);
  const QualityReport r = measure_quality(perf);
  expect_clean(r, "lion's jump");
  EXPECT_EQ(r.grip_off_fraction, 0.0);
}

// The lion turns round its tail dancer, whose feet stay on their plates: they pivot on their
// balls as the lion turns 60 degrees, the toe-edge locks never moving, the soles on the plates.
TEST(Pivot, PlantedFeetTurnWithTheLion) {
  Piles piles{{0.0, 0.25, 1.0}, {0.0, -0.25, 1.0}};  // the tail dancer's plates
  for (int k = 0; k <= 4; ++k) {
    const double a = 20.0 * k * kDegree;
    piles.push_back({1.1 * std::cos(a), 1.1 * std::sin(a), 1.0});  // 2 + k
  }
  std::vector<Configuration> plan{{{3, 2, 0, 1}}};
  for (int k = 1; k <= 3; ++k) {
    Configuration q = plan.back();
    q[0] = planner::PileIndex(3 + k);  // the leading (left) foot on
    plan.push_back(q);
    q[1] = planner::PileIndex(2 + k);  // the trailing one after it
    plan.push_back(q);
  }
  const Performance perf(piles, plan);
  const Plant& left = perf.plants()[2];
  ASSERT_EQ(left.leg, planner::kTailLeft);
  ASSERT_EQ(left.t_lift, std::numeric_limits<double>::infinity()) << "never lifts";
  double lo = 1e9, hi = -1e9;
  const Skeleton& s = perf.skeleton(kTailDancer);
  for (double t = 0.0; t <= perf.duration(); t += 1.0 / 96.0) {
    const DancerPoses p = perf.pose_at(t);
    const FootState& f = p.feet[planner::kTailLeft];
    ASSERT_TRUE(f.planted);
    lo = std::min(lo, f.yaw);
    hi = std::max(hi, f.yaw);
    EXPECT_LT(distance(p.world[kTailDancer][kLAnkle].apply(toe_offset(s)), left.toe), 1e-9)
        << "t " << t;
  }
  // The lion turns 60 degrees; the foot follows beyond 20 degrees either side of its heading.
  EXPECT_GT(hi - lo, 15.0 * kDegree);
  const QualityReport r = measure_quality(perf);
  expect_clean(r, "turn round the tail dancer");
  EXPECT_EQ(r.grip_off_fraction, 0.0);
}

}  // namespace
}  // namespace liondance::anim
