// The quality bars over plans the planner produces for generated layouts, and that the
// measures do see bad motion.

#include "anim/quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "planner/troupe.h"
#include "tests/anim/anim_cases.h"

namespace liondance::anim {
namespace {

// One performance and its report per generated layout, built once for the tests below.
struct Measured {
  const testing::PlanCase* plan;
  QualityReport report;
};
const std::vector<Measured>& measured() {
  static const std::vector<Measured> all = [] {
    std::vector<Measured> v;
    for (const auto& c : testing::all_cases()) {
      const Performance perf(c.layout.piles, c.plan.configurations);
      v.push_back({&c, measure_quality(perf)});
    }
    return v;
  }();
  return all;
}

TEST(Quality, FeetAndBodiesOnGeneratedLayouts) {
  for (const Measured& m : measured()) {
    const auto& c = *m.plan;
    const QualityReport& r = m.report;
    ASSERT_EQ(c.plan.status, planner::PlanStatus::kFound) << c.name;
    std::cout << "-- " << c.name << ": " << c.plan.configurations.size() - 1 << " steps\n"
              << describe(r);
    EXPECT_LE(r.penetration_mm, 1.0) << c.name;
    EXPECT_GE(r.min_body_distance_m, 0.0) << c.name << " " << r.closest_parts;
    EXPECT_EQ(r.sole_outside_plate, 0) << c.name;
    EXPECT_GE(r.min_swing_clearance_m, Performance::kClearance - 1e-9) << c.name;
  }
}

// The full bars of issue 3 on the plans the planner makes for every generated layout kind,
// seeds 1-6 (docs/anim.md, "Status"). The grip gap is measured (printed above), not barred
// here: the planner's separations go beyond the grip's reach (see GripReachesTheWaist).
TEST(Quality, AllBarsOnGeneratedLayouts) {
  ASSERT_EQ(measured().size(), 24u);
  for (const Measured& m : measured()) {
    const auto& c = *m.plan;
    const QualityReport& r = m.report;
    EXPECT_LE(r.planted_slide_mm, 1.0) << c.name;
    EXPECT_LE(r.penetration_mm, 1.0) << c.name;
    EXPECT_EQ(r.ik_failures, 0) << c.name;
    EXPECT_EQ(r.limit_violations, 0) << c.name << " worst " << r.worst_limit_dof;
    EXPECT_GE(r.min_body_distance_m, 0.0) << c.name;
    // No pop: the tail posture's fit once jumped 38.6 degrees between two minima of its reach
    // from one sample to the next (852,417 m/s^3 on random seed 5; now at most 76,521).
    EXPECT_LE(r.max_joint_jerk, QualityReport::kPopJerk) << c.name;
  }
}

// The grip by construction (docs/anim.md, "The grip"): wherever the planner's grip model
// (planner::GripReach, the performers of planner/troupe.h) says the tail dancer holds the belt, a
// lion standing so holds it (the hands within 5 mm of the belt) within every joint's range, no
// limb out of reach, the bodies apart: over its whole table, dz from -1 to 1 m every 0.1 m, five
// separations from its least (or 0.55 m) to its most, each dancer's feet on one plate or on two
// plates 0.5 m apart. Far beyond its reach (2.6 m apart; the dancers hold on to about 2 m, past
// the model's 1.42) the gap is reported.
TEST(Quality, TheGripHoldsWhereverThePlannerSaysItDoes) {
  const planner::GripReach grip{planner::Troupe{}};
  int stances = 0;
  for (int row = -10; row <= 10; ++row) {
    const double dz = 0.1 * row;
    const double lo = std::max(grip.min_separation(dz), 0.55), hi = grip.max_separation(dz);
    if (!(lo <= hi)) continue;
    for (int k = 0; k <= 4; ++k)
      for (const bool shared : {true, false}) {
        const double s = lo + (hi - lo) * k / 4.0;
        SCOPED_TRACE(::testing::Message() << "dz " << dz << " separation " << s
                                          << (shared ? " on one plate each" : " on two plates"));
        const planner::Piles piles =
            shared
                ? planner::Piles{{s, 0.0, 1.5 + dz}, {0.0, 0.0, 1.5}}
                : planner::Piles{
                      {s, 0.25, 1.5 + dz}, {s, -0.25, 1.5 + dz}, {0, 0.25, 1.5}, {0, -0.25, 1.5}};
        const planner::Configuration q =
            shared ? planner::Configuration{{0, 0, 1, 1}} : planner::Configuration{{0, 1, 2, 3}};
        const QualityReport r = measure_quality(Performance(piles, {q}));
        EXPECT_LE(r.max_grip_gap_mm, 5.0);
        EXPECT_EQ(r.limit_violations, 0) << r.worst_limit_dof;
        EXPECT_EQ(r.ik_failures, 0);
        EXPECT_GE(r.min_body_distance_m, 0.0) << r.closest_parts;
        ++stances;
      }
  }
  EXPECT_GT(stances, 150);
  const planner::Piles far{
      {1.3, 0.25, 1.5}, {1.3, -0.25, 1.5}, {-1.3, 0.25, 1.5}, {-1.3, -0.25, 1.5}};
  ASSERT_FALSE(grip.holds(2.6, 0.0));
  const QualityReport apart = measure_quality(Performance(far, {{{0, 1, 2, 3}}}));
  EXPECT_GT(apart.max_grip_gap_mm, 150.0);
  EXPECT_DOUBLE_EQ(apart.grip_off_fraction, 1.0) << "hands off in every sample";
}

// What users get: the plans of a shot file's limits and costs (the grip, L7, a legal condition;
// jumps), not rehearsed, per layout kind, seeds 1-6: every bar, no pop, and the tail dancer's
// hands on the head dancer's belt in every sample (docs/anim.md, "Status"). Layouts the planner
// finds no path across are listed, not measured.
class ShotPlans : public ::testing::TestWithParam<planner::LayoutKind> {};

TEST_P(ShotPlans, MeetTheBarsWithTheHandsOnTheWaist) {
  int measured = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const testing::PlanCase c = testing::shot_case(GetParam(), seed);
    if (c.plan.status != planner::PlanStatus::kFound) {
      std::cout << "-- " << c.name << ": no plan (" << c.plan.reason << ")\n";
      continue;
    }
    ++measured;
    const Performance perf(c.layout.piles, c.plan.configurations);
    const QualityReport r = measure_quality(perf);
    std::cout << "-- " << c.name << ": " << perf.steps() << " moves, " << perf.flights().size()
              << " flights; hands off the waist " << 100.0 * r.grip_off_fraction << " %, worst gap "
              << r.max_grip_gap_mm << " mm, max joint jerk " << r.max_joint_jerk << "\n";
    EXPECT_LE(r.planted_slide_mm, 1.0) << c.name;
    EXPECT_LE(r.penetration_mm, 1.0) << c.name;
    EXPECT_EQ(r.ik_failures, 0) << c.name;
    EXPECT_EQ(r.limit_violations, 0) << c.name << " worst " << r.worst_limit_dof;
    EXPECT_GE(r.min_body_distance_m, 0.0) << c.name << " " << r.closest_parts;
    EXPECT_EQ(r.sole_outside_plate, 0) << c.name;
    EXPECT_EQ(r.soles_overlapping, 0) << c.name;
    EXPECT_GE(r.min_swing_clearance_m, Performance::kClearance - 1e-9) << c.name;
    EXPECT_LE(r.max_joint_jerk, QualityReport::kPopJerk) << c.name;
    EXPECT_EQ(r.grip_off_fraction, 0.0) << c.name;
  }
  std::cout << measured << " of 6 layouts planned\n";
}

INSTANTIATE_TEST_SUITE_P(
    GeneratedLayouts, ShotPlans,
    ::testing::Values(planner::LayoutKind::kCompetition, planner::LayoutKind::kGrid,
                      planner::LayoutKind::kQuincunx, planner::LayoutKind::kRandom),
    [](const auto& kind) { return std::string(planner::layout_name(kind.param)); });

// foot_penetration: a planted sole lowered 5 mm is 5 mm into its plate. A foot pitched 60
// degrees toe-down beside a plate, its toes 5 cm below the plate's top, is not in it (seen from
// above a pitched sole covers a parallelogram, not its whole length), and is 2 cm in once its toe
// edge is 2 cm over the rim.
TEST(Quality, FootPenetrationSeesSolesInPlates) {
  const auto c = testing::plan_case(planner::LayoutKind::kCompetition, 1);
  const Performance perf(c.layout.piles, c.plan.configurations);
  DancerPoses p = perf.pose_at(0.0);
  EXPECT_LE(foot_penetration(perf, p), 1e-6);
  Transform& ankle = p.world[kHeadDancer][kLAnkle];
  ankle.translation.z -= 0.005;
  EXPECT_NEAR(foot_penetration(perf, p), 0.005, 1e-6);

  // The pile with the emptiest side, approached from there.
  const planner::Piles& piles = perf.piles();
  const planner::Pile* pile = nullptr;
  double best = -1.0, away = 0.0;
  for (const planner::Pile& candidate : piles)
    for (int i = 0; i < 36; ++i) {
      const double a = i * 10.0 * kDegree;
      double nearest = 1e9;
      for (const planner::Pile& o : piles)
        if (&o != &candidate)
          nearest = std::min(nearest, std::hypot(o.x - candidate.x - 0.5 * std::cos(a),
                                                 o.y - candidate.y - 0.5 * std::sin(a)) -
                                          o.radius);
      if (nearest > best) best = nearest, away = a, pile = &candidate;
    }
  ASSERT_GT(best, 0.3);
  const Skeleton& s = perf.skeleton(kHeadDancer);
  ankle.rotation = rot_z(away + kPi) * rot_y(60.0 * kDegree);  // toes towards the pile, down
  auto toe_at = [&](double from_axis) {
    const Vec3 toe{pile->x + from_axis * std::cos(away), pile->y + from_axis * std::sin(away),
                   pile->height - 0.05};
    ankle.translation = toe - rotate(ankle.rotation, toe_offset(s));
    return foot_penetration(perf, p);
  };
  EXPECT_LE(toe_at(pile->radius + 0.10), 1e-6);
  EXPECT_NEAR(toe_at(pile->radius - 0.02), 0.02, 1e-6);
}

// A step far beyond a leg's reach: the measures must see it.
// The jerk tracker (the quality report's pop test): steady motion has none;
// one joint 10 cm out of place for one sample is a pop, 3 x 0.1 m / dt^3 = 265,421 m/s^3 at 96 Hz
// in the third differences of the two samples after it (88,474 in the first and the last).
TEST(Quality, JerkTrackerSeesAPop) {
  JerkTracker steady, popped;
  const double dt = 1.0 / 96.0;
  for (int i = 0; i < 12; ++i) {
    DancerPoses p;
    for (int d = 0; d < 2; ++d)
      for (int j = 0; j < kJointCount; ++j)
        p.world[d][j].translation = {0.5 * i * dt, 0.1 * j, 1.0 + 0.2 * (i * dt) * (i * dt)};
    EXPECT_LT(steady.add(p, dt), 1e-6) << i;
    if (i == 6) p.world[1][kRKnee].translation.z += 0.1;
    const double jerk = popped.add(p, dt);
    if (i == 7 || i == 8) {
      EXPECT_GT(jerk, QualityReport::kPopJerk) << i;
    }
  }
  EXPECT_LT(steady.max(), 1e-6);
  EXPECT_NEAR(popped.max(), 3.0 * 0.1 / (dt * dt * dt), 1.0);
}

// The standing after the last step repeats every beat, and a slow tempo is the same steps done
// slower: the report samples a long hold for its first beats and a beat below 60 bpm as at 60
// (check_span, check_rate), with the same measures. A hold of 10^6 beats took 2.9e7 samples.
TEST(Quality, ALongHoldOrASlowTempoIsMeasuredForItsMoves) {
  const testing::PlanCase c = testing::plan_case(planner::LayoutKind::kGrid, 1);
  ASSERT_EQ(c.plan.status, planner::PlanStatus::kFound);
  Rhythm held;
  held.bpm = Performance::kCheckedBpm;
  held.hold_beats = Performance::kHeldBeatsChecked;
  const Performance searched(c.layout.piles, c.plan.configurations, held);
  const QualityReport brief = measure_quality(searched);
  EXPECT_EQ(brief.sampled_seconds, brief.seconds);
  EXPECT_EQ(brief.samples, frame_count(searched.duration(), 96.0));
  Rhythm longer = held;
  longer.hold_beats = 1e6;
  longer.bpm = 0.1;
  const Performance perf(c.layout.piles, c.plan.configurations, longer, searched.search());
  const QualityReport r = measure_quality(perf);
  EXPECT_EQ(r.seconds, perf.duration());
  EXPECT_NEAR(r.sampled_seconds, 600.0 * brief.seconds, 1e-3);
  EXPECT_DOUBLE_EQ(r.rate, 96.0 * 0.1 / 60.0);
  EXPECT_NEAR(r.samples, brief.samples, 1);
  EXPECT_NEAR(r.max_grip_gap_mm, brief.max_grip_gap_mm, 1e-6);
  EXPECT_NEAR(r.min_body_distance_m, brief.min_body_distance_m, 1e-9);
  EXPECT_NEAR(r.worst_limit_excess_deg, brief.worst_limit_excess_deg, 1e-6);
  EXPECT_NEAR(r.planted_slide_mm, brief.planted_slide_mm, 1e-6);
  // Jerk goes with the cube of the tempo.
  EXPECT_NEAR(r.max_joint_jerk, brief.max_joint_jerk * std::pow(0.1 / 60.0, 3.0),
              1e-6 * brief.max_joint_jerk);
  const std::string text = describe(r);
  EXPECT_NE(text.find("a beat is sampled as at 60 bpm"), std::string::npos) << text;
  EXPECT_NE(text.find("repeats every beat"), std::string::npos) << text;
}

TEST(Quality, MeasuresSeeBadMotion) {
  const planner::Piles piles{
      {1.1, 0.25, 1.0}, {1.1, -0.25, 1.0}, {0.0, 0.25, 1.0}, {0.0, -0.25, 1.0}, {3.5, 0.25, 1.0}};
  const Performance perf(piles, {{{0, 1, 2, 3}}, {{4, 1, 2, 3}}});
  const QualityReport r = measure_quality(perf);
  EXPECT_GT(r.ik_failures, 0);
  EXPECT_GT(r.planted_slide_mm, 1.0);
  EXPECT_NE(describe(r).find("IK reach failures"), std::string::npos);
}

}  // namespace
}  // namespace liondance::anim
