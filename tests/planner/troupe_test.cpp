// The performers' grip model: the planner's table and the animator's posing function agree.

#include "planner/troupe.h"

#include "planner/legality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace lp = liondance::planner;

namespace {

// Whether the tail dancer holds the belt of a head dancer whose hips stand `head_hip` above its
// plates, the feet midpoints `separation` apart and the head dancer's plates dz higher, the head
// dancer sitting back as the table says.
bool holds(const lp::Troupe& t, double separation, double dz, double head_hip) {
  const double sit_back = lp::GripReach(t).sit_back(separation, dz);
  const double ahead = separation - t.grip_back * t.head.scale() - sit_back;
  const double up = dz + head_hip + t.grip_up * t.head.scale();
  const lp::GripPose p = lp::hold_grip(t, ahead, up, lp::hip_low(t, 1), lp::hip_high(t, 1), 0.8);
  return p.gap == 0.0;
}

}  // namespace

TEST(Troupe, ADisabledGripAllowsAnySeparation) {
  const lp::GripReach off;
  EXPECT_FALSE(off.enabled());
  EXPECT_TRUE(std::isinf(off.max_separation(0.0)));
  EXPECT_GT(off.max_separation(0.0), 0.0);
}

// Below the table's separation the tail dancer holds the belt whatever the head dancer's hip
// height in its band; a little beyond it, at some height in the band it cannot.
TEST(Troupe, TheTableAgreesWithThePosingFunction) {
  const lp::Troupe t;
  const lp::GripReach grip(t);
  ASSERT_TRUE(grip.enabled());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dz_of(-1.2, 1.2), share(0.0, 1.0);
  int held = 0, missed = 0;
  for (int i = 0; i < 400; ++i) {
    const double dz = dz_of(rng);
    const double limit = grip.max_separation(dz);
    const double nearest = grip.min_separation(dz);
    if (!(nearest <= limit)) continue;
    const double lo = lp::hip_low(t, 0), hi = lp::hip_high(t, 0);
    const double inside = nearest + (limit - nearest) * share(rng);
    for (int k = 0; k <= 8; ++k)
      EXPECT_TRUE(holds(t, inside, dz, lo + (hi - lo) * k / 8))
          << "dz " << dz << " separation " << inside << " in [" << nearest << ", " << limit << "]";
    ++held;
    // The table is exact at its samples and takes the narrower neighbour between them.
    const double step = lp::GripReach::kDzStep;
    const double widest = std::max(grip.max_separation(dz - step), grip.max_separation(dz + step));
    bool any_miss = false;
    for (int k = 0; k <= 24; ++k)
      any_miss = any_miss || !holds(t, widest + 0.03, dz, lo + (hi - lo) * k / 24);
    EXPECT_TRUE(any_miss) << "dz " << dz << ": 3 cm beyond the table still held everywhere";
    missed += any_miss;
  }
  EXPECT_GT(held, 200);
  EXPECT_EQ(missed, held);
}

// The shape the performers give it: widest near level plates, shrinking as either dancer stands
// higher, and nowhere beyond a straight-armed reach from a full bow.
TEST(Troupe, TheReachIsWidestOnLevelPlates) {
  const lp::Troupe t;
  const lp::GripReach grip(t);
  const double level = grip.max_separation(0.0);
  const double longest = t.grip_back + t.head_sit_back + t.tail.trunk() + t.tail.arm();
  EXPECT_GT(level, 1.0);
  EXPECT_LT(level, longest);
  EXPECT_LT(grip.max_separation(0.6), level);
  EXPECT_LT(grip.max_separation(-0.6), level);
  EXPECT_EQ(grip.max_separation(2.5), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(grip.max_separation(-2.5), -std::numeric_limits<double>::infinity());
}

// A taller tail dancer reaches further: the model reads the performers, not constants.
TEST(Troupe, ATallerTailDancerReachesFurther) {
  lp::Troupe t;
  const double base = lp::GripReach(t).max_separation(0.0);
  t.tail.height = 1.9;
  EXPECT_GT(lp::GripReach(t).max_separation(0.0), base + 0.05);
}

// The head dancer sits back only once the tail dancer cannot hold the belt without it, and then
// by what the separation asks, never beyond its limit.
TEST(Troupe, TheHeadDancerSitsBackOnlyAsFarAsTheGripNeeds) {
  const lp::Troupe t;
  const lp::GripReach grip(t);
  const double widest = grip.max_separation(0.0);
  EXPECT_EQ(grip.sit_back(0.8, 0.0), 0.0);
  EXPECT_EQ(grip.sit_back(widest - t.head_sit_back, 0.0), 0.0);
  EXPECT_NEAR(grip.sit_back(widest - 0.05, 0.0), t.head_sit_back - 0.05, 1e-9);
  EXPECT_NEAR(grip.sit_back(widest, 0.0), t.head_sit_back, 1e-9);
  EXPECT_NEAR(grip.sit_back(widest + 1.0, 0.0), t.head_sit_back, 1e-9);
}

TEST(Troupe, HoldGripLeansOnlyAsFarAsItMust) {
  const lp::Troupe t;
  const double lo = lp::hip_low(t, 1), hi = lp::hip_high(t, 1);
  const lp::GripPose near = lp::hold_grip(t, 0.4, 0.95, lo, hi, 0.8);
  const lp::GripPose far = lp::hold_grip(t, 0.9, 0.95, lo, hi, 0.8);
  EXPECT_EQ(near.gap, 0.0);
  EXPECT_EQ(far.gap, 0.0);
  EXPECT_LT(near.lean, far.lean);
  const lp::GripPose beyond = lp::hold_grip(t, 2.0, 0.95, lo, hi, 0.8);
  EXPECT_GT(beyond.gap, 0.5);
}

// The legs' reach (L4 with the performers' model), from the knee's range and the stand.
TEST(Troupe, TheLegsSpanWhatTheKneeAndTheStandAllow) {
  const lp::Troupe troupe;
  const lp::LegReach legs(troupe);
  ASSERT_TRUE(legs.enabled());
  EXPECT_FALSE(lp::LegReach().enabled());
  EXPECT_EQ(lp::LegReach().max_gap(0, 0.5), std::numeric_limits<double>::infinity());
  const lp::Performer& p = troupe.tail;
  const double thigh = (lp::Proportions::kHip - lp::Proportions::kKnee) * p.height;
  const double shank = (lp::Proportions::kKnee - lp::Proportions::kAnkle) * p.height;
  // Feet together: from the knee folded to its range to standing.
  EXPECT_NEAR(legs.longest(1), troupe.stand * p.leg(), 1e-12);
  EXPECT_NEAR(legs.shortest(1),
              std::hypot(thigh - shank * std::cos(lp::kRadiansPerDegree * 30.0),
                         shank * std::sin(lp::kRadiansPerDegree * 30.0)),
              1e-9);  // 150 degrees of flexion leave 30 between thigh and shank
  EXPECT_NEAR(legs.max_gap(1, 0.0), legs.longest(1) - legs.shortest(1), 1e-12);
  // Wider feet span less height, and beyond twice the leg nothing.
  EXPECT_LT(legs.max_gap(1, 1.0), legs.max_gap(1, 0.5));
  EXPECT_EQ(legs.max_gap(1, 2.0 * legs.longest(1) + 0.01),
            -std::numeric_limits<double>::infinity());
  // A folded knee reaching further: a wider range spans more.
  lp::Troupe supple = troupe;
  supple.knee_flexion_max = lp::kRadiansPerDegree * 160.0;
  EXPECT_GT(lp::LegReach(supple).max_gap(1, 0.3), legs.max_gap(1, 0.3));
  // Shorter dancers on the paper's default limits: a 1.5 m dancer cannot stand with its feet
  // 1 m apart and 0.6 m (max_height_gap) apart in height.
  lp::Troupe small = troupe;
  small.tail.height = 1.5;
  EXPECT_LT(lp::LegReach(small).max_gap(1, 1.0), lp::Limits{}.max_height_gap);
  EXPECT_GT(legs.max_gap(1, 1.0), lp::Limits{}.max_height_gap);
}

TEST(Troupe, TheLegsReachIsACondition) {
  lp::Limits limits;
  lp::Troupe small;
  small.head.height = 1.5;
  small.tail.height = 1.5;
  limits.legs = lp::LegReach(small);
  // The head dancer on plates 0.95 m apart, one 0.55 m higher: within max_height_gap 0.6 but
  // beyond a 1.5 m dancer's legs.
  const lp::Piles piles{{1.5, 0.475, 1.0, 0.19},
                        {1.5, -0.475, 1.55, 0.19},
                        {0.5, 0.3, 1.0, 0.19},
                        {0.5, -0.3, 1.0, 0.19}};
  const lp::Configuration q{{0, 1, 2, 3}};
  EXPECT_TRUE(lp::is_legal(piles, lp::Limits{}, q));
  EXPECT_FALSE(lp::is_legal(piles, limits, q));
  const auto v = lp::check_configuration(piles, limits, q);
  ASSERT_EQ(v.size(), 1u) << lp::describe(v);
  EXPECT_EQ(v[0].condition, lp::Condition::kFeet);
  EXPECT_NE(v[0].detail.find("its legs span at most"), std::string::npos) << v[0].detail;
}
