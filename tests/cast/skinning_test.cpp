// Skinning: the bind pose reproduces the bind mesh, rigid motions move meshes rigidly, one
// joint's rotation moves exactly its vertices, shutter steps share topology.

#include "cast/skinning.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cast/asset_generator.h"

namespace liondance::cast {

using anim::axis_angle;
using anim::forward_kinematics;
using anim::kChest;
using anim::kLElbow;
using anim::kLHand;
using anim::kPi;
using anim::make_skeleton;
using anim::normalize;
using anim::Pose;
using anim::Quat;
using anim::rest_pose;
using anim::rot_y;
using anim::rot_z;
using anim::rotate;
using anim::Skeleton;
using anim::Transform;
using anim::Vec3;
namespace {

Character dancer() {
  const Skeleton s = make_skeleton();
  return Character(default_dancer_asset(), RigTarget::kHeadDancer, {}, dancer_rest_rig(s));
}

Character costume() {
  return Character(default_costume_asset(), RigTarget::kHeadDancer, {}, default_costume_bind_rig());
}

// Every element of the rig moved by the same rigid transform.
LionRig moved(LionRig rig, const Transform& t) {
  for (Transform& x : rig.head)
    x = t * x;
  for (Transform& x : rig.tail)
    x = t * x;
  for (Transform& x : rig.anchors)
    x = t * x;
  return rig;
}

TEST(Skinning, BindPoseReproducesTheBindMesh) {
  const struct {
    Character character;
    LionRig bind;
  } cases[] = {{dancer(), dancer_rest_rig(make_skeleton())},
               {costume(), default_costume_bind_rig()}};
  for (const auto& c : cases)
    for (SkinMethod method : {SkinMethod::kLinear, SkinMethod::kDualQuaternion}) {
      const std::vector<SkinnedMesh> meshes = skin(c.character, c.bind, method);
      const CharacterAsset& asset = c.character.asset();
      ASSERT_EQ(meshes.size(), asset.primitives.size());
      for (std::size_t k = 0; k < meshes.size(); ++k) {
        SCOPED_TRACE(meshes[k].name);
        const SkinPrimitive& p = asset.primitives[k];
        EXPECT_EQ(meshes[k].name, asset.name + "/" + p.name);
        EXPECT_EQ(meshes[k].material, asset.materials[p.material].name);
        EXPECT_EQ(meshes[k].indices, p.indices);
        EXPECT_EQ(meshes[k].uvs, p.uvs);
        ASSERT_EQ(meshes[k].positions.size(), p.positions.size());
        for (std::size_t i = 0; i < p.positions.size(); ++i) {
          ASSERT_NEAR(meshes[k].positions[i], p.positions[i], 2e-5) << i;
          ASSERT_NEAR(meshes[k].normals[i], p.normals[i], 2e-5) << i;
        }
      }
    }
}

TEST(Skinning, RigidMotionOfTheWholeRigMovesTheMeshRigidly) {
  const Transform t{{1.5, -2.0, 0.75}, normalize(axis_angle(normalize(Vec3{1, 2, 3}), 1.1))};
  for (SkinMethod method : {SkinMethod::kLinear, SkinMethod::kDualQuaternion}) {
    const Character c = costume();
    const std::vector<SkinnedMesh> meshes = skin(c, moved(default_costume_bind_rig(), t), method);
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const SkinPrimitive& p = c.asset().primitives[k];
      for (std::size_t v = 0; v < p.vertex_count(); ++v) {
        const Vec3 expect =
            t.apply({p.positions[3 * v], p.positions[3 * v + 1], p.positions[3 * v + 2]});
        const Vec3 n =
            rotate(t.rotation, {p.normals[3 * v], p.normals[3 * v + 1], p.normals[3 * v + 2]});
        ASSERT_NEAR(meshes[k].positions[3 * v], expect.x, 5e-5);
        ASSERT_NEAR(meshes[k].positions[3 * v + 1], expect.y, 5e-5);
        ASSERT_NEAR(meshes[k].positions[3 * v + 2], expect.z, 5e-5);
        ASSERT_NEAR(meshes[k].normals[3 * v], n.x, 5e-5);
        ASSERT_NEAR(meshes[k].normals[3 * v + 1], n.y, 5e-5);
        ASSERT_NEAR(meshes[k].normals[3 * v + 2], n.z, 5e-5);
      }
    }
  }
}

// LBS of one rotated joint: p' = sum_i w_i S_i p, so a vertex moves by w (R - I)(p - c) when
// only the elbow (centre c) turns by R and its children turn with it.
TEST(Skinning, LinearBlendOfOneRigidRotation) {
  const Skeleton s = make_skeleton();
  const LionRig rest = dancer_rest_rig(s);
  Pose pose = rest_pose(s);
  const Quat r = rot_y(-kPi / 2);  // flex the left elbow 90 degrees
  pose.rotation[kLElbow] = r;
  LionRig bent = rest;
  bent.head = forward_kinematics(s, pose);
  const Character c = dancer();
  const std::vector<SkinnedMesh> meshes = skin(c, bent, SkinMethod::kLinear);
  const Vec3 centre = rest.head[kLElbow].translation;
  int moved_vertices = 0;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const SkinPrimitive& p = c.asset().primitives[k];
    for (std::size_t v = 0; v < p.vertex_count(); ++v) {
      double w = 0;  // the weight of the joints that turn: the elbow and the hand below it
      for (int sl = 0; sl < 4; ++sl)
        if (p.joints[4 * v + sl] == kLElbow || p.joints[4 * v + sl] == kLHand)
          w += p.weights[4 * v + sl];
      const Vec3 q{p.positions[3 * v], p.positions[3 * v + 1], p.positions[3 * v + 2]};
      const Vec3 expect = q + w * (rotate(r, q - centre) + centre - q);
      ASSERT_NEAR(meshes[k].positions[3 * v], expect.x, 5e-5) << meshes[k].name << " " << v;
      ASSERT_NEAR(meshes[k].positions[3 * v + 1], expect.y, 5e-5);
      ASSERT_NEAR(meshes[k].positions[3 * v + 2], expect.z, 5e-5);
      moved_vertices += w > 0;
    }
  }
  EXPECT_GT(moved_vertices, 100);  // the forearm, hand and part of the sleeve
}

// Dual quaternion blending keeps a half-and-half vertex at its distance from the joint under a
// large twist, where linear blending pulls it towards the axis.
TEST(Skinning, DualQuaternionsDoNotCollapseUnderTwist) {
  CharacterAsset a;
  a.name = "twist";
  a.joints = {{"pelvis", -1, identity4f(), identity4f()}, {"chest", 0, identity4f(), identity4f()}};
  a.materials = {Material{"m"}};
  SkinPrimitive p;
  p.name = "ring";
  p.positions = {0.1f, 0.0f, 0.0f, 0.0f, 0.1f, 0.0f, -0.1f, 0.0f, 0.0f};
  p.normals = {1, 0, 0, 0, 1, 0, -1, 0, 0};
  p.uvs = {0, 0, 0, 0, 0, 0};
  p.joints = {0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0};
  p.weights = {0.5f, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0};
  p.indices = {0, 1, 2};
  a.primitives = {p};
  LionRig rest;  // everything at the identity
  const Character c(a, RigTarget::kHeadDancer, {}, rest);
  LionRig twisted = rest;
  twisted.head[kChest].rotation = rot_z(0.9 * kPi);
  const SkinnedMesh lbs = skin(c, twisted, SkinMethod::kLinear)[0];
  const SkinnedMesh dqs = skin(c, twisted, SkinMethod::kDualQuaternion)[0];
  const double r_lbs = std::hypot(lbs.positions[0], lbs.positions[1]);
  const double r_dqs = std::hypot(dqs.positions[0], dqs.positions[1]);
  EXPECT_LT(r_lbs, 0.02);         // cos(0.45 pi) * 0.1 ~ 0.016: the candy wrapper
  EXPECT_NEAR(r_dqs, 0.1, 1e-5);  // stays on its circle
}

TEST(Skinning, ShutterStepsShareTopologyAndTimes) {
  const Character d = dancer();
  const LionRig rest = dancer_rest_rig(make_skeleton());
  auto rig_at = [&](double t) { return moved(rest, {{t, 0, 0}, {}}); };
  const FrameMeshes f = skin_frame({{&d, "dancer"}}, rig_at, 1.0, 1.5, 3);
  ASSERT_EQ(f.times, (std::vector<double>{1.0, 1.25, 1.5}));
  ASSERT_EQ(f.steps.size(), 3u);
  for (std::size_t m = 0; m < f.steps[0].size(); ++m) {
    EXPECT_EQ(f.steps[0][m].name, f.steps[2][m].name);
    EXPECT_EQ(f.steps[0][m].indices, f.steps[2][m].indices);
    // Moved by the rig's 0.5 m along x between open and close.
    EXPECT_NEAR(f.steps[2][m].positions[0] - f.steps[0][m].positions[0], 0.5, 1e-5);
  }
  EXPECT_EQ(skin_frame({{&d, "dancer"}}, rig_at, 2.0, 3.0, 1).times, (std::vector<double>{2.0}));
  EXPECT_THROW(skin_frame({{&d, "dancer"}}, rig_at, 0, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace liondance::cast
