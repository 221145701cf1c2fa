// Two-bone IK: exact on reachable targets, reports unreachable ones, bends toward the pole.

#include "anim/ik.h"

#include <gtest/gtest.h>

namespace liondance::anim {
namespace {

TEST(TwoBoneIk, ReachesReachableTargetsExactly) {
  const double a = 0.43, b = 0.43;
  const Vec3 hip{0.1, -0.2, 1.0};
  int n = 0;
  for (double dx : {-0.3, 0.0, 0.25})
    for (double dy : {-0.2, 0.0, 0.3})
      for (double dz : {-0.8, -0.5, -0.1}) {
        const Vec3 target = hip + Vec3{dx, dy, dz};
        const auto s = solve_two_bone(hip, target, a, b, {1, 0, 0}, 1.0);
        if (distance(hip, target) > a + b) {
          EXPECT_FALSE(s.reached);
          continue;
        }
        ASSERT_TRUE(s.reached);
        ++n;
        // The segments keep their lengths and the chain ends on the target.
        EXPECT_NEAR(distance(s.middle, hip), a, 1e-12);
        EXPECT_NEAR(distance(s.end, target), 0.0, 1e-12);
        // The frames carry the rest-pose segments (along -z) onto the solution.
        EXPECT_NEAR(distance(hip + rotate(s.upper, {0, 0, -a}), s.middle), 0.0, 1e-12);
        EXPECT_NEAR(distance(s.middle + rotate(s.lower, {0, 0, -b}), target), 0.0, 1e-12);
        // Knee forward (towards the pole), and the lower segment is a pure hinge turn.
        EXPECT_GE(dot(s.middle - 0.5 * (hip + target), {1, 0, 0}), -1e-12);
        const Quat rel = conjugate(s.upper) * s.lower;
        EXPECT_NEAR(rel.x, 0.0, 1e-12);
        EXPECT_NEAR(rel.z, 0.0, 1e-12);
        EXPECT_GE(rel.y * rel.w, -1e-12) << "knee bends with +y";
      }
  EXPECT_GE(n, 20);
}

TEST(TwoBoneIk, ElbowBendsTheOtherWay) {
  const Vec3 shoulder{0, 0, 1.4};
  const auto s = solve_two_bone(shoulder, {0.3, 0, 1.3}, 0.33, 0.25, {-1, 0, -1}, -1.0);
  ASSERT_TRUE(s.reached);
  const Quat rel = conjugate(s.upper) * s.lower;
  EXPECT_LT(rel.y * rel.w, 0.0);
  EXPECT_LT(s.middle.x, 0.15);
}

TEST(TwoBoneIk, ReportsUnreachableTargets) {
  const Vec3 hip{0, 0, 1};
  const auto far = solve_two_bone(hip, {0, 0, -0.2}, 0.43, 0.43, {1, 0, 0}, 1.0);
  EXPECT_FALSE(far.reached);
  // Points straight at it, as far as it goes.
  EXPECT_NEAR(far.end.z, 1.0 - 0.86, 1e-12);
  EXPECT_NEAR(far.bend, 0.0, 1e-6);
  const auto near = solve_two_bone(hip, {0, 0, 0.95}, 0.5, 0.3, {1, 0, 0}, 1.0);
  EXPECT_FALSE(near.reached);
  const auto edge = solve_two_bone(hip, {0, 0, 1.0 - 0.86}, 0.43, 0.43, {1, 0, 0}, 1.0);
  EXPECT_TRUE(edge.reached);
}

}  // namespace
}  // namespace liondance::anim
