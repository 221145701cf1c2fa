// The high stand performed (anim/high_stand.h): a lion's jump, then the head dancer up on the
// tail dancer's thighs, held to the end; every bar of the quality report, the soles resting on
// the thighs, the hands holding on.

#include "anim/high_stand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "anim/performance.h"
#include "anim/quality.h"
#include "planner/high_stand.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::anim {
namespace {

using planner::Configuration;
using planner::Piles;

// Three rows of two plates 0.9 m apart, 1.5 m high: a lion's jump from the first two rows to
// the last two, the tail dancer's feet 0.5 m apart (or both on one plate), then the high stand.
Piles rows(bool shared_tail_plate) {
  Piles piles{{0.0, 0.25, 1.5},   {0.0, -0.25, 1.5}, {-0.9, 0.25, 1.5},
              {-0.9, -0.25, 1.5}, {0.9, 0.25, 1.5},  {0.9, -0.25, 1.5}};
  if (shared_tail_plate) {
    piles[0] = {0.0, 0.0, 1.5};
    piles[1] = {0.0, -5.0, 1.5};  // unused
  }
  return piles;
}

struct Case {
  const char* name;
  bool shared;
};

class HighStandShot : public ::testing::TestWithParam<Case> {};

TEST_P(HighStandShot, MeetsTheBarsWithTheSolesOnTheThighs) {
  const Case c = GetParam();
  const Piles piles = rows(c.shared);
  const Configuration start = c.shared ? Configuration{{0, 0, 2, 3}} : Configuration{{0, 1, 2, 3}};
  const Configuration goal = c.shared ? Configuration{{4, 5, 0, 0}} : Configuration{{4, 5, 0, 1}};
  // The planner's road: the goal admits the high stand, the plan is one lion's jump.
  const planner::Limits limits = shot::shot_limits();
  const planner::HighStandCheck check =
      planner::check_high_stand(piles, limits, planner::Troupe{}, goal);
  ASSERT_TRUE(check.admits()) << planner::describe(check.violations);
  planner::Planner planner(piles, limits);
  const planner::Plan plan = planner.plan(start, goal);
  ASSERT_EQ(plan.status, planner::PlanStatus::kFound) << plan.reason;

  Performance perf(piles, plan.configurations);
  const double plain = perf.duration();
  perf.finish_in_high_stand();
  ASSERT_NE(perf.high_stand(), nullptr);
  const HighStand& hs = *perf.high_stand();
  EXPECT_GT(perf.duration(), plain + 2.0) << "the high stand takes its beats";
  EXPECT_GT(hs.flight.t_land, hs.flight.t_off);

  const QualityReport r = measure_quality(perf);
  std::printf("%s", describe(r).c_str());
  EXPECT_EQ(r.ik_failures, 0);
  EXPECT_EQ(r.limit_violations, 0) << r.worst_limit_dof << " " << r.worst_limit_excess_deg;
  EXPECT_LE(r.planted_slide_mm, 1e-6);
  EXPECT_LE(r.penetration_mm, 1e-6);
  EXPECT_GE(r.min_body_distance_m, 0.0) << r.closest_parts;
  EXPECT_EQ(r.grip_off_fraction, 0.0) << "the hands hold on";
  EXPECT_LE(r.max_grip_gap_mm, 20.0);
  EXPECT_LE(r.max_joint_jerk, QualityReport::kPopJerk);
  EXPECT_GT(r.thigh_samples, 100);
  EXPECT_LE(r.thigh_penetration_mm, 1.0) << "no sole into a thigh";
  EXPECT_LE(r.thigh_gap_mm, 5.0) << "the soles rest on the thighs";

  // Standing: the head dancer's hips about a leg above the tail dancer's, the lion head high.
  const DancerPoses end = perf.pose_at(perf.duration());
  const Skeleton& s = perf.skeleton(kHeadDancer);
  const double rise = end.pose[kHeadDancer].root.z - end.pose[kTailDancer].root.z;
  std::printf("head dancer's pelvis %.3f m above the tail dancer's (leg %.3f, thigh %.3f)\n", rise,
              s.leg(), s.thigh());
  EXPECT_NEAR(rise, s.leg() + s.ankle_height(), 0.15);
  const double plates = 0.5 * (piles[goal[2]].height + piles[goal[3]].height);
  EXPECT_NEAR(end.pose[kHeadDancer].root.z - plates, check.pose.head_hip_height, 0.05)
      << "the planner's model of the pose";
  EXPECT_GT(end.anchors.lion_head.translation.z, end.pose[kHeadDancer].root.z + 0.9);
  // The soles where the planner's model put them, within a few centimetres.
  for (int side = 0; side < 2; ++side) {
    const planner::Point3 m = check.pose.head_sole[side];
    EXPECT_NEAR(hs.sole_on_thigh[side].x, m.x, 0.05);
    EXPECT_NEAR(hs.sole_on_thigh[side].y, m.y, 0.05);
    EXPECT_NEAR(hs.sole_on_thigh[side].z, m.z, 0.05);
  }
  // A pure function of t.
  const double t = 0.5 * (hs.flight.t_land + hs.t_stood);
  EXPECT_EQ(perf.pose_at(t).pose[kHeadDancer].root, perf.pose_at(t).pose[kHeadDancer].root);
}

INSTANTIATE_TEST_SUITE_P(Stances, HighStandShot,
                         ::testing::Values(Case{"two_plates", false}, Case{"one_plate", true}),
                         [](const auto& p) { return std::string(p.param.name); });

// scenes/high-stand.json: the default competition set, ten lion's jumps, then the high stand.
TEST(HighStand, TheSceneEndsInItWithEveryBar) {
  const shot::Shot shot = shot::load_shot(LIONDANCE_SOURCE_DIR "/scenes/high-stand.json");
  ASSERT_EQ(shot.planner.finish, planner::Finish::kHighStand);
  const shot::PlannerInput& in = shot.planner;
  ASSERT_TRUE(planner::check_high_stand(in.piles, in.limits, planner::Troupe{}, in.goal).admits());
  planner::Planner planner(in.piles, in.limits, in.costs);
  const planner::Plan plan = planner.plan(in.start, in.goal);
  ASSERT_EQ(plan.status, planner::PlanStatus::kFound) << plan.reason;
  Performance perf(in.piles, plan.configurations, shot.animation.rhythm);
  perf.finish_in_high_stand();
  const QualityReport r = measure_quality(perf);
  EXPECT_EQ(r.ik_failures, 0);
  EXPECT_EQ(r.limit_violations, 0) << r.worst_limit_dof;
  EXPECT_GE(r.min_body_distance_m, 0.0) << r.closest_parts;
  EXPECT_EQ(r.grip_off_fraction, 0.0);
  EXPECT_LE(r.max_grip_gap_mm, 20.0);
  EXPECT_LE(r.thigh_penetration_mm, 1.0);
  EXPECT_LE(r.thigh_gap_mm, 5.0);
  EXPECT_LE(r.max_joint_jerk, QualityReport::kPopJerk);
}

TEST(HighStand, RefusedWhereTheLastConfigurationDoesNotAdmitIt) {
  Piles piles = rows(false);
  piles[0].y = 0.6;  // the tail dancer's feet 0.85 m apart: its head in the way
  Performance perf(piles, {{{4, 5, 0, 1}}});
  try {
    perf.finish_in_high_stand();
    FAIL() << "no high stand from a wide horse stance";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("H4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liondance::anim
