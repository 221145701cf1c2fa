// The quality bars over plans the planner produces for generated layouts, and that the
// measures do see bad motion.

#include "anim/quality.h"

#include <gtest/gtest.h>

#include <iostream>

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
  }
}

// The tail dancer's hands reach the head dancer's waist (grip gap 0) wherever the grip is
// reachable with this skeleton: a straight lion on level plates up to 1.0 m between the
// feet midpoints, and up to 0.9 m with the head dancer up to 0.3 m higher (docs/anim.md,
// "Tail posture"; with the head dancer lower the hands stop a few mm short). Beyond, the gap
// grows (about 0.1 m at 1.2 m).
TEST(Quality, GripReachesTheWaist) {
  for (double dz : {0.0, 0.15, 0.3})
    for (double s = 0.7; s <= (dz == 0.0 ? 1.0 : 0.9) + 1e-9; s += 0.05) {
      const planner::Piles piles{{0.5 * s, 0.25, 1.5 + dz},
                                 {0.5 * s, -0.25, 1.5 + dz},
                                 {-0.5 * s, 0.25, 1.5},
                                 {-0.5 * s, -0.25, 1.5}};
      const Performance perf(piles, {{{0, 1, 2, 3}}});
      const QualityReport r = measure_quality(perf);
      EXPECT_LE(r.max_grip_gap_mm, 1.0) << "separation " << s << " height " << dz;
      EXPECT_EQ(r.grip_off_fraction, 0.0) << "separation " << s << " height " << dz;
      EXPECT_EQ(r.limit_violations, 0) << "separation " << s << " height " << dz;
      EXPECT_EQ(r.ik_failures, 0) << "separation " << s << " height " << dz;
      EXPECT_GE(r.min_body_distance_m, 0.0) << "separation " << s << " height " << dz;
    }
  // Beyond the reach the gap is reported.
  const planner::Piles far{
      {0.8, 0.25, 1.5}, {0.8, -0.25, 1.5}, {-0.8, 0.25, 1.5}, {-0.8, -0.25, 1.5}};
  const QualityReport apart = measure_quality(Performance(far, {{{0, 1, 2, 3}}}));
  EXPECT_GT(apart.max_grip_gap_mm, 100.0);
  EXPECT_DOUBLE_EQ(apart.grip_off_fraction, 1.0) << "hands off in every sample";
}

// A step far beyond a leg's reach: the measures must see it.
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
