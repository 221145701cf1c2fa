// The humanoid: names and hierarchy, FK of the rest pose, joint limits, Euler decomposition.

#include "anim/skeleton.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace liondance::anim {
namespace {

TEST(Skeleton, FifteenNodesFortyDofs) {
  int dof = 0;
  std::set<std::string> names;
  for (int j = 0; j < kJointCount; ++j) {
    dof += joint_dof(j);
    names.insert(joint_name(j));
    EXPECT_EQ(joint_from_name(joint_name(j)), j);
    if (j > 0) {
      EXPECT_LT(joint_parent(j), j) << "parents precede children";
    }
  }
  EXPECT_EQ(dof, kDofCount);
  EXPECT_EQ(names.size(), std::size_t(kJointCount));
  EXPECT_EQ(joint_parent(kPelvis), -1);
  EXPECT_EQ(std::string(joint_name(kLAnkle)), "l_ankle");
  EXPECT_EQ(joint_from_name("tail"), -1);
}

// The rest pose's world positions are the sums of the offsets along the chain.
TEST(Skeleton, RestPoseFkMatchesOffsets) {
  const Skeleton s = make_skeleton(1.75);
  const auto world = forward_kinematics(s, rest_pose(s));
  for (int j = 0; j < kJointCount; ++j) {
    Vec3 expected = s.offsets[j];
    for (int p = joint_parent(j); p >= 0; p = joint_parent(p))
      expected += s.offsets[p];
    EXPECT_NEAR(world[j].translation.x, expected.x, 1e-12) << joint_name(j);
    EXPECT_NEAR(world[j].translation.y, expected.y, 1e-12) << joint_name(j);
    EXPECT_NEAR(world[j].translation.z, expected.z, 1e-12) << joint_name(j);
    EXPECT_NEAR(rotation_angle(world[j].rotation), 0.0, 1e-12);
  }
  // Anthropometry: ankles just above the floor, hips at about half the height, shoulders
  // wider than hips, left is +y.
  EXPECT_NEAR(world[kLAnkle].translation.z, s.ankle_height(), 1e-12);
  EXPECT_NEAR(world[kLHip].translation.z, 0.53 * 1.75, 1e-12);
  EXPECT_GT(world[kLShoulder].translation.y, world[kLHip].translation.y);
  EXPECT_LT(world[kRShoulder].translation.y, 0.0);
  EXPECT_NEAR(s.leg(), (0.530 - 0.039) * 1.75, 1e-12);
  EXPECT_NEAR(s.arm(), (0.818 - 0.485) * 1.75, 1e-12);
}

TEST(Skeleton, ProportionsScaleWithHeight) {
  const Skeleton a = make_skeleton(1.5), b = make_skeleton(1.8);
  EXPECT_NEAR(a.thigh() / 1.5, b.thigh() / 1.8, 1e-12);
  EXPECT_NEAR(a.forearm() / 1.5, b.forearm() / 1.8, 1e-12);
}

// FK composes: rotating the left hip carries knee and ankle around the hip joint.
TEST(Skeleton, FkRotatesChildrenAboutTheJoint) {
  const Skeleton s = make_skeleton();
  Pose p = rest_pose(s);
  p.rotation[kLHip] = rot_y(-0.5 * kPi);  // flex 90 degrees: the leg points forward
  const auto w = forward_kinematics(s, p);
  const Vec3 hip = w[kLHip].translation;
  EXPECT_NEAR(w[kLKnee].translation.x - hip.x, s.thigh(), 1e-12);
  EXPECT_NEAR(w[kLKnee].translation.z - hip.z, 0.0, 1e-12);
  EXPECT_NEAR(w[kLAnkle].translation.x - hip.x, s.leg(), 1e-12);
}

TEST(Skeleton, EulerRoundTrip) {
  for (double a : {-1.2, -0.3, 0.0, 0.7, 2.5})
    for (double b : {-1.3, 0.0, 0.4})
      for (double c : {-2.0, 0.0, 0.9}) {
        const Vec3 e = euler_yxz(from_euler_yxz(a, b, c));
        EXPECT_NEAR(e.x, a, 1e-9);
        EXPECT_NEAR(e.y, b, 1e-9);
        EXPECT_NEAR(e.z, c, 1e-9);
      }
}

TEST(Skeleton, LimitsFlagOnlyWhatIsOutOfRange) {
  const Skeleton s = make_skeleton();
  Pose p = rest_pose(s);
  EXPECT_TRUE(check_limits(p).empty());
  p.rotation[kLKnee] = rot_y(90.0 * kDegree);  // a bent knee is fine
  p.rotation[kLHip] = rot_y(-100.0 * kDegree);
  EXPECT_TRUE(check_limits(p).empty());

  p.rotation[kLKnee] = rot_y(-10.0 * kDegree);  // hyper-extended
  auto v = check_limits(p);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].joint, kLKnee);
  EXPECT_EQ(v[0].axis, 0);

  p.rotation[kLKnee] = rot_x(5.0 * kDegree);  // a knee has no sideways DOF
  v = check_limits(p);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].axis, 1);

  p.rotation[kLKnee] = Quat{};
  p.rotation[kRHip] = rot_x(45.0 * kDegree);  // right leg swung left, across: too far
  v = check_limits(p);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].joint, kRHip);
  p.rotation[kRHip] = rot_x(-45.0 * kDegree);  // abducted: fine
  EXPECT_TRUE(check_limits(p).empty());
}

}  // namespace
}  // namespace liondance::anim
