// The default shot (scenes/default.json), the one a new user renders first: planned with its own
// limits (the grip a legal condition, L7) and nothing repairing the plan after, its animation
// meets every bar with the tail dancer's hands on the head dancer's belt throughout
// (docs/anim.md, "Status").

#include <gtest/gtest.h>

#include <iostream>

#include "anim/performance.h"
#include "anim/quality.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::anim {
namespace {

TEST(DefaultShot, MeetsTheBarsWithTheHandsOnTheWaist) {
  const shot::Shot shot = shot::load_shot(LIONDANCE_SOURCE_DIR "/scenes/default.json");
  const shot::PlannerInput& in = shot.planner;
  // As `plan`, `animate` and `render` plan it (pipeline/planning.cpp): the planner's own plan.
  planner::Planner planner(in.piles, in.limits, in.costs);
  const planner::Plan plan = planner.plan(in.start, in.goal);
  ASSERT_EQ(plan.status, planner::PlanStatus::kFound) << plan.reason;
  const Performance perf(in.piles, plan.configurations, shot.animation.rhythm);
  QualityOptions options;
  options.fps = shot.animation.fps;
  const QualityReport r = measure_quality(perf, options);
  std::cout << perf.steps() << " moves, " << perf.flights().size() << " flights\n"
            << describe(r) << "\n";
  EXPECT_LE(r.planted_slide_mm, 1.0);
  EXPECT_LE(r.penetration_mm, 1.0);
  EXPECT_EQ(r.ik_failures, 0);
  EXPECT_EQ(r.limit_violations, 0) << r.worst_limit_dof;
  EXPECT_GE(r.min_body_distance_m, 0.0) << r.closest_parts;
  EXPECT_LE(r.max_joint_jerk, QualityReport::kPopJerk);
  EXPECT_EQ(r.grip_off_fraction, 0.0);
  EXPECT_LE(r.max_grip_gap_mm, 50.0);
}

}  // namespace
}  // namespace liondance::anim
