// The exported shot, read back through tinygltf and skinned the way the glTF specification
// says (node hierarchy, animation keys, skins and inverse bind matrices), is where liondance's
// own skinning puts the meshes at every keyframe. blender_import_* (CTest) checks Blender
// against the same file.

#include "cast/shot_export.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>

#include "cast/cast.h"
#include "cast/gltf_builder.h"
#include "cast/lion_rig.h"
#include "cast/skinning.h"
#include "tests/anim/anim_cases.h"

namespace liondance::cast {

using anim::distance;
using anim::Mat4;
using anim::normalize;
using anim::Performance;
using anim::Quat;
using anim::Rhythm;
using anim::to_mat4;
using anim::Transform;
using anim::Vec3;
namespace {

// Every node's world matrix (glTF axes) at keyframe `key` of the first animation.
std::vector<Mat4> world_at_key(const tinygltf::Model& m, int key) {
  std::vector<Transform> local(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const tinygltf::Node& n = m.nodes[i];
    EXPECT_TRUE(n.scale.empty() || n.mesh >= 0) << n.name << ": a scaled rig node";
    if (n.translation.size() == 3)
      local[i].translation = {n.translation[0], n.translation[1], n.translation[2]};
    if (n.rotation.size() == 4)
      local[i].rotation = {n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]};
  }
  const tinygltf::Animation& anim = m.animations.at(0);
  for (const tinygltf::AnimationChannel& ch : anim.channels) {
    const tinygltf::AnimationSampler& s = anim.samplers[ch.sampler];
    const std::vector<float> out =
        detail::read_floats(m, s.output, ch.target_path == "rotation" ? 4 : 3);
    const int row = s.interpolation == "CUBICSPLINE" ? 3 * key + 1 : key;
    if (ch.target_path == "translation")
      local[ch.target_node].translation = {out[3 * row], out[3 * row + 1], out[3 * row + 2]};
    else if (ch.target_path == "rotation")
      local[ch.target_node].rotation =
          normalize(Quat{out[4 * row + 3], out[4 * row], out[4 * row + 1], out[4 * row + 2]});
    else
      ADD_FAILURE() << "unexpected channel path " << ch.target_path;
  }
  std::vector<int> parent(m.nodes.size(), -1);
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children)
      parent[c] = static_cast<int>(i);
  std::vector<Mat4> world(m.nodes.size());
  std::vector<bool> done(m.nodes.size(), false);
  std::function<const Mat4&(int)> of = [&](int i) -> const Mat4& {
    if (!done[i]) {
      world[i] = parent[i] < 0 ? to_mat4(local[i]) : of(parent[i]) * to_mat4(local[i]);
      done[i] = true;
    }
    return world[i];
  };
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    of(static_cast<int>(i));
  return world;
}

// The node's skinned primitives as the file defines them, back in liondance's z-up axes.
std::vector<std::vector<Vec3>> file_skinned(const tinygltf::Model& m, const tinygltf::Node& node,
                                            const std::vector<Mat4>& world) {
  const tinygltf::Skin& skin = m.skins.at(node.skin);
  const std::vector<float> ibm = detail::read_floats(m, skin.inverseBindMatrices, 16);
  std::vector<Mat4> joint_matrix;
  for (std::size_t k = 0; k < skin.joints.size(); ++k) {
    Mat4 b;
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row)
        b.m[col][row] = ibm[16 * k + 4 * col + row];
    joint_matrix.push_back(world[skin.joints[k]] * b);
  }
  std::vector<std::vector<Vec3>> out;
  for (const tinygltf::Primitive& prim : m.meshes.at(node.mesh).primitives) {
    const auto pos = detail::read_floats(m, prim.attributes.at("POSITION"), 3);
    const auto joints = detail::read_uints(m, prim.attributes.at("JOINTS_0"), 4);
    const auto weights = detail::read_floats(m, prim.attributes.at("WEIGHTS_0"), 4);
    std::vector<Vec3> skinned;
    for (std::size_t v = 0; 3 * v < pos.size(); ++v) {
      const Vec3 p{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]};
      Vec3 q{0, 0, 0};
      for (int s = 0; s < 4; ++s)
        q += weights[4 * v + s] * joint_matrix[joints[4 * v + s]].transform_point(p);
      skinned.push_back({q.x, -q.z, q.y});  // glTF (x, y, z) is liondance's (x, -z, y)
    }
    out.push_back(std::move(skinned));
  }
  return out;
}

TEST(ShotExport, FileSkinsAsLiondanceDoesAtEveryKeyframe) {
  const anim::testing::PlanCase c = anim::testing::plan_case(planner::LayoutKind::kQuincunx, 5);
  ASSERT_EQ(c.plan.status, planner::PlanStatus::kFound);
  const Performance perf(c.layout.piles, c.plan.configurations);
  const Cast cast = make_cast(perf);
  for (Interpolation interpolation : {Interpolation::kLinear, Interpolation::kCubicSpline}) {
    const ExportOptions options{4.0, interpolation};
    const std::string bytes = shot_glb_bytes(perf, cast, options);
    tinygltf::Model m;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn,
                                            reinterpret_cast<const unsigned char*>(bytes.data()),
                                            static_cast<unsigned>(bytes.size())))
        << err;
    // A node is a joint with one inverse bind matrix across all skins (Blender builds one
    // armature with one rest pose per node).
    std::map<int, std::set<std::vector<float>>> ibms_of_node;
    for (const tinygltf::Skin& skin : m.skins) {
      const std::vector<float> ibm = detail::read_floats(m, skin.inverseBindMatrices, 16);
      for (std::size_t k = 0; k < skin.joints.size(); ++k)
        ibms_of_node[skin.joints[k]].insert(
            std::vector<float>(ibm.begin() + 16 * k, ibm.begin() + 16 * (k + 1)));
    }
    for (const auto& [node, ibms] : ibms_of_node)
      EXPECT_EQ(ibms.size(), 1u) << m.nodes[node].name;

    const int frames = perf.frame_count(options.fps);
    ASSERT_GT(frames, 10);
    double worst = 0.0;
    std::size_t compared = 0;
    for (int key = 0; key < frames; ++key) {
      const std::vector<Mat4> world = world_at_key(m, key);
      const LionRig rig = lion_rig_at(perf, std::min(key / options.fps, perf.duration()));
      for (const CastMember& member : cast.members()) {
        const auto node = std::find_if(m.nodes.begin(), m.nodes.end(), [&](const auto& n) {
          return n.name == member.prefix + ".mesh";
        });
        ASSERT_NE(node, m.nodes.end()) << member.prefix;
        const auto file = file_skinned(m, *node, world);
        const auto ours = skin(*member.character, rig, SkinMethod::kLinear, member.prefix);
        ASSERT_EQ(file.size(), ours.size()) << member.prefix;
        for (std::size_t p = 0; p < ours.size(); ++p) {
          ASSERT_EQ(3 * file[p].size(), ours[p].positions.size()) << ours[p].name;
          for (std::size_t v = 0; v < file[p].size(); ++v) {
            const Vec3 q{ours[p].positions[3 * v], ours[p].positions[3 * v + 1],
                         ours[p].positions[3 * v + 2]};
            worst = std::max(worst, distance(q, file[p][v]));
            ++compared;
          }
        }
      }
    }
    // Float keys and matrices against liondance's float skinning: well under a millimetre.
    EXPECT_LT(worst, 1e-4) << "worst vertex of " << compared;
    std::cout << "-- " << (interpolation == Interpolation::kLinear ? "linear" : "cubic") << ": "
              << frames << " keys, " << compared << " vertices, worst " << worst * 1000 << " mm\n";
  }
}

// A .glb's lengths are 32-bit: an animation that cannot fit is refused, saying what it would
// need, before it is sampled (a hold of 10^6 beats at 24 fps is 1.4e7 frames).
TEST(ShotExport, AnAnimationTooLongForAGlbIsRefusedBeforeItIsSampled) {
  const anim::testing::PlanCase c = anim::testing::plan_case(planner::LayoutKind::kGrid, 1);
  const Performance searched(c.layout.piles, c.plan.configurations);
  Rhythm longer;
  longer.hold_beats = 1e6;
  const Performance perf(c.layout.piles, c.plan.configurations, longer, searched.search());
  const Cast cast = make_cast(perf);
  try {
    shot_glb_bytes(perf, cast, {24.0, Interpolation::kLinear});
    ADD_FAILURE() << "wrote " << perf.frame_count(24.0) << " frames";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("would need "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a .glb holds at most 4.29 GB"), std::string::npos);
  }
}

}  // namespace
}  // namespace liondance::cast
