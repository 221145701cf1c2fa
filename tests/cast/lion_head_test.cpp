// The lion head acts: the jaw hinges open, the eyelids close over the eyes, the ears and brows
// move, each on its own bone; the procedural acting blinks, stays in range and opens the jaw in
// jumps; the shot's glTF carries the bones under lion_head with their animation.

#include "cast/lion_head.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <map>

#include "cast/asset_generator.h"
#include "cast/cast.h"
#include "cast/shot_export.h"
#include "cast/skinning.h"
#include "tests/anim/anim_cases.h"

namespace liondance::cast {

using anim::distance;
using anim::dot;
using anim::inverse;
using anim::Performance;
using anim::rotate;
using anim::Transform;
using anim::Vec3;
namespace {

Character costume() {
  return Character(default_costume_asset(), RigTarget::kHeadDancer, {}, default_costume_bind_rig());
}

// The bind rig with the head acting as `acting` says.
LionRig acting_rig(const HeadActing& acting) {
  LionRig rig = default_costume_bind_rig();
  for (int part = kFirstHeadPart; part < kAnchorCount; ++part)
    rig.anchors[part] = rig.anchors[kAnchorLionHead] * head_part_local(part, acting);
  return rig;
}

const SkinnedMesh& mesh(const std::vector<SkinnedMesh>& meshes, const std::string& primitive) {
  const auto it = std::find_if(meshes.begin(), meshes.end(), [&](const SkinnedMesh& m) {
    return m.name == "lion_costume/" + primitive;
  });
  EXPECT_NE(it, meshes.end()) << primitive;
  return *it;
}

// Vertices in the head's frame.
std::vector<Vec3> local_points(const SkinnedMesh& m, const Transform& head) {
  const Transform to_head = inverse(head);
  std::vector<Vec3> out;
  for (std::size_t v = 0; v + 2 < m.positions.size(); v += 3)
    out.push_back(to_head.apply({m.positions[v], m.positions[v + 1], m.positions[v + 2]}));
  return out;
}

TEST(LionHead, TheJawHingesOpenAndTheShellStaysPut) {
  const Character c = costume();
  const LionRig rest = default_costume_bind_rig();
  const Transform head = rest.anchors[kAnchorLionHead];
  const auto closed = skin(c, acting_rig({}));
  HeadActing open;
  open.jaw_open = 0.4;
  const auto opened = skin(c, acting_rig(open));
  const auto jaw0 = local_points(mesh(closed, "lion_jaw"), head);
  const auto jaw1 = local_points(mesh(opened, "lion_jaw"), head);
  // The chin (front of the jaw) drops by about its distance from the hinge times sin(0.4).
  double front0 = -1e9, drop = 0;
  for (std::size_t v = 0; v < jaw0.size(); ++v)
    if (jaw0[v].x > front0) front0 = jaw0[v].x, drop = jaw0[v].z - jaw1[v].z;
  EXPECT_GT(drop, 0.10);
  // Distances to the hinge are kept (a rigid turn about it).
  const Vec3 hinge = head_part_rest(kAnchorJaw).translation;
  for (std::size_t v = 0; v < jaw0.size(); ++v)
    ASSERT_NEAR(distance(jaw0[v], hinge), distance(jaw1[v], hinge), 1e-5);
  EXPECT_EQ(mesh(closed, "lion_head").positions, mesh(opened, "lion_head").positions);
  EXPECT_EQ(mesh(closed, "lion_eyes").positions, mesh(opened, "lion_eyes").positions);
}

TEST(LionHead, ClosedLidsCoverThePupilsAndOpenOnesDoNot) {
  const Character c = costume();
  const LionRig rest = default_costume_bind_rig();
  for (double blink : {0.0, 1.0}) {
    HeadActing a;
    a.blink_l = a.blink_r = blink;
    const LionRig rig = acting_rig(a);
    const auto meshes = skin(c, rig);
    const auto pupils = local_points(mesh(meshes, "lion_pupils"), rest.anchors[kAnchorLionHead]);
    int covered = 0;
    for (const Vec3& p : pupils) {
      const int lid = p.y > 0 ? kAnchorEyelidL : kAnchorEyelidR;
      const Transform local = head_part_local(lid, a);
      // The lid is the hemisphere about its pole (the frame's z) round the eye's centre.
      const Vec3 pole = rotate(local.rotation, {0, 0, 1});
      if (dot(p - local.translation, pole) > 0 && distance(p, local.translation) < 0.066) ++covered;
    }
    if (blink == 1.0)
      EXPECT_EQ(covered, int(pupils.size()));
    else
      EXPECT_LT(covered, int(pupils.size()) / 4);
  }
}

TEST(LionHead, EarsAndBrowsMoveOnlyTheirOwnParts) {
  const Character c = costume();
  HeadActing a;
  a.ear_l = 0.4;
  a.brow = 1.0;
  const auto rest = skin(c, acting_rig({}));
  const auto moved = skin(c, acting_rig(a));
  for (std::size_t k = 0; k < rest.size(); ++k) {
    const bool changed = rest[k].positions != moved[k].positions;
    const bool should = rest[k].name == "lion_costume/lion_ears" ||
                        rest[k].name == "lion_costume/lion_ear_linings" ||
                        rest[k].name == "lion_costume/lion_brows";
    EXPECT_EQ(changed, should) << rest[k].name;
  }
  // Only the left ear: the right ear's vertices (y < 0) stay.
  const SkinnedMesh &e0 = mesh(rest, "lion_ears"), &e1 = mesh(moved, "lion_ears");
  const Transform head = default_costume_bind_rig().anchors[kAnchorLionHead];
  const auto l0 = local_points(e0, head), l1 = local_points(e1, head);
  for (std::size_t v = 0; v < l0.size(); ++v)
    if (l0[v].y < 0) {
      ASSERT_EQ(l0[v].x, l1[v].x);
    }
}

TEST(LionHead, TheDefaultActingBlinksStaysInRangeAndOpensTheJawInJumps) {
  const anim::testing::PlanCase pc = anim::testing::plan_case(planner::LayoutKind::kGrid, 1);
  const Performance perf(pc.layout.piles, pc.plan.configurations);
  double most_blink = 0, jaw_in_air = 0, jaw_standing = 1;
  int blinks = 0;
  bool was_closed = false;
  for (double t = 0; t < perf.duration(); t += 0.01) {
    const HeadActing a = default_head_acting(perf, t);
    EXPECT_EQ(a.blink_l, default_head_acting(perf, t).blink_l);  // a pure function of t
    EXPECT_GE(a.jaw_open, 0.0);
    EXPECT_LE(a.jaw_open, kMaxJawOpen);
    for (double b : {a.blink_l, a.blink_r}) {
      EXPECT_GE(b, 0.0);
      EXPECT_LE(b, 1.0);
    }
    EXPECT_LE(std::abs(a.brow), 1.0);
    most_blink = std::max(most_blink, a.blink_l);
    const bool closed = a.blink_l > 0.9;
    blinks += closed && !was_closed;
    was_closed = closed;
    bool in_air = false, near_jump = false;
    for (const anim::Flight& f : perf.flights()) {
      in_air = in_air || (f.dancer == 0 && t > f.t_off && t < f.t_land);
      near_jump = near_jump || (t > f.t_crouch - 0.1 && t < f.t_absorbed + 0.1);
    }
    if (in_air) jaw_in_air = std::max(jaw_in_air, a.jaw_open);
    if (!near_jump) jaw_standing = std::min(jaw_standing, a.jaw_open);
  }
  EXPECT_EQ(most_blink, 1.0);
  // About one blink per 3.4 s slot.
  EXPECT_GE(blinks, int(perf.duration() / 3.4) - 1);
  EXPECT_LE(blinks, 2 * int(perf.duration() / 3.4) + 2);
  if (!perf.flights().empty()) {
    EXPECT_GT(jaw_in_air, jaw_standing + 0.3);
  }
}

TEST(LionHead, TheShotGlbHangsTheHeadBonesFromLionHeadAndAnimatesThem) {
  const anim::testing::PlanCase pc = anim::testing::plan_case(planner::LayoutKind::kGrid, 1);
  const Performance perf(pc.layout.piles, pc.plan.configurations);
  const Cast cast = make_cast(perf);
  ExportOptions options;
  options.fps = 12;
  const std::string bytes = shot_glb_bytes(perf, cast, options);
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned>(bytes.size())))
      << err;
  std::map<std::string, int> node;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    node[m.nodes[i].name] = int(i);
  ASSERT_TRUE(node.count("lion_head"));
  const tinygltf::Node& head = m.nodes[node["lion_head"]];
  const tinygltf::Skin& skin = m.skins.at(2);
  EXPECT_EQ(skin.name, "costume");
  for (int part = kFirstHeadPart; part < kAnchorCount; ++part) {
    const std::string name = anchor_name(part);
    ASSERT_TRUE(node.count(name)) << name;
    EXPECT_NE(std::find(head.children.begin(), head.children.end(), node[name]),
              head.children.end())
        << name;
    EXPECT_NE(std::find(skin.joints.begin(), skin.joints.end(), node[name]), skin.joints.end())
        << name;
    // Its rotation is animated.
    const auto channel =
        std::find_if(m.animations[0].channels.begin(), m.animations[0].channels.end(),
                     [&](const tinygltf::AnimationChannel& ch) {
                       return ch.target_node == node[name] && ch.target_path == "rotation";
                     });
    ASSERT_NE(channel, m.animations[0].channels.end()) << name;
  }
}

}  // namespace
}  // namespace liondance::cast
