// The default shot (scenes/default.json), the one a new user renders first: its plan keeps the
// dancers connected (L5 in [0.6, 1.2] m, the start and goal one row apart), and its animation
// meets every bar with the tail dancer's hands on the head dancer's waist throughout
// (docs/anim.md, "Status").

#include <gtest/gtest.h>

#include <iostream>

#include "anim/performance.h"
#include "anim/quality.h"
#include "anim/rehearsal.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::anim {
namespace {

TEST(DefaultShot, MeetsTheBarsWithTheHandsOnTheWaist) {
  const shot::Shot shot = shot::load_shot(LIONDANCE_SOURCE_DIR "/scenes/default.json");
  const shot::PlannerInput& in = shot.planner;
  // Rehearsed, as `render` and `animate` plan it (pipeline/plan_cache.cpp).
  planner::Planner planner(in.piles, in.limits, in.costs);
  const Rehearsal rehearsal = rehearse(planner, in.start, in.goal, {}, shot.animation.rhythm);
  const planner::Plan& plan = rehearsal.plan;
  ASSERT_EQ(plan.status, planner::PlanStatus::kFound) << plan.reason;
  std::cout << plan.configurations.size() - 1 << " steps, " << rehearsal.rounds
            << " replan rounds, " << rehearsal.first_faulty_samples
            << " faulty samples in the planner's own plan\n";
  // The rehearsal's own searches rebuild the performance it measured (as the plan cache does).
  const Performance perf(in.piles, plan.configurations, shot.animation.rhythm, rehearsal.search);
  QualityOptions options;
  options.fps = shot.animation.fps;
  const QualityReport r = measure_quality(perf, options);
  std::cout << describe(r) << "\n";
  EXPECT_LE(r.planted_slide_mm, 1.0);
  EXPECT_LE(r.penetration_mm, 1.0);
  EXPECT_EQ(r.ik_failures, 0);
  EXPECT_EQ(r.limit_violations, 0) << r.worst_limit_dof;
  EXPECT_GE(r.min_body_distance_m, 0.0) << r.closest_parts;
  // Measured: the hands on the waist throughout, worst gap 31 mm, 26 steps (the first grip
  // round's plan). Before the ankle's roll guard: 13 samples off (0.4 %), the planner's own
  // plan kept. Earlier: 2.2 % and 81 mm (the planner's own 25 steps), 8.3 % and 98 mm with the
  // trunk bending at most 80 degrees, 19.9 % and 0.20 m with the grips on the flanks, 77 % with
  // the old [0.7, 1.6] m and a start two rows apart.
  EXPECT_EQ(rehearsal.off_waist_samples, 0);
  EXPECT_EQ(r.grip_off_fraction, 0.0);
  EXPECT_LE(r.max_grip_gap_mm, 50.0);
}

}  // namespace
}  // namespace liondance::anim
