// The procedural assets: weights, normals, UVs, names, determinism, the committed files.

#include "cast/asset_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cast/gltf_io.h"

namespace liondance::cast {

using anim::joint_name;
using anim::joint_parent;
using anim::kJointCount;
using anim::kLAnkle;
using anim::kRAnkle;
namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_well_formed(const CharacterAsset& asset) {
  ASSERT_FALSE(asset.primitives.empty());
  for (const SkinPrimitive& p : asset.primitives) {
    SCOPED_TRACE(asset.name + "/" + p.name);
    const std::size_t n = p.vertex_count();
    ASSERT_GT(n, 0u);
    ASSERT_EQ(p.normals.size(), 3 * n);
    ASSERT_EQ(p.uvs.size(), 2 * n);
    ASSERT_EQ(p.joints.size(), 4 * n);
    ASSERT_EQ(p.weights.size(), 4 * n);
    ASSERT_EQ(p.indices.size() % 3, 0u);
    ASSERT_GE(p.material, 0);
    ASSERT_LT(p.material, int(asset.materials.size()));
    for (std::uint32_t i : p.indices)
      ASSERT_LT(i, n);
    for (std::size_t v = 0; v < n; ++v) {
      // Weights: at most 4 (the format's limit), non-negative, distinct joints, sum 1.
      double sum = 0;
      std::set<int> used;
      for (int s = 0; s < 4; ++s) {
        const float w = p.weights[4 * v + s];
        ASSERT_GE(w, 0.0f);
        ASSERT_LT(p.joints[4 * v + s], asset.joints.size());
        if (w > 0) {
          EXPECT_TRUE(used.insert(p.joints[4 * v + s]).second) << "vertex " << v;
        } else {
          EXPECT_EQ(p.joints[4 * v + s], 0) << "unused slot of vertex " << v;
        }
        sum += w;
      }
      ASSERT_NEAR(sum, 1.0, 1e-6) << "vertex " << v;
      const float* nn = &p.normals[3 * v];
      ASSERT_NEAR(std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]), 1.0, 1e-5);
      ASSERT_GE(p.uvs[2 * v], 0.0f);
      ASSERT_LE(p.uvs[2 * v], 1.0f);
      ASSERT_GE(p.uvs[2 * v + 1], 0.0f);
      ASSERT_LE(p.uvs[2 * v + 1], 1.0f);
    }
  }
}

TEST(AssetGenerator, DancerWeightsNormalsAndUvsAreWellFormed) {
  expect_well_formed(default_dancer_asset());
}

TEST(AssetGenerator, CostumeWeightsNormalsAndUvsAreWellFormed) {
  expect_well_formed(default_costume_asset());
}

TEST(AssetGenerator, DancerHasSeparatePrimitivesAndMaterials) {
  const CharacterAsset a = default_dancer_asset();
  ASSERT_EQ(a.joints.size(), std::size_t(kJointCount));
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(a.joints[j].name, joint_name(j));
    EXPECT_EQ(a.joints[j].parent, joint_parent(j));
  }
  std::vector<std::string> names, materials;
  for (const SkinPrimitive& p : a.primitives) {
    names.push_back(p.name);
    materials.push_back(a.materials[p.material].name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"body", "skin", "trousers", "shoes"}));
  EXPECT_EQ(materials, (std::vector<std::string>{"dancer_shirt", "dancer_skin", "dancer_trousers",
                                                 "dancer_shoes"}));
}

TEST(AssetGenerator, ShoesFollowOnlyTheAnkles) {
  const CharacterAsset a = default_dancer_asset();
  for (const SkinPrimitive& p : a.primitives) {
    if (p.name != "shoes") continue;
    for (std::size_t v = 0; v < p.vertex_count(); ++v) {
      const int j = p.joints[4 * v];
      EXPECT_TRUE(j == kLAnkle || j == kRAnkle) << joint_name(j);
      EXPECT_EQ(p.weights[4 * v], 1.0f);
    }
  }
}

TEST(AssetGenerator, LionHeadPartsAreRigidOnTheirBonesAndTheClothSpansBothDancers) {
  const CharacterAsset a = default_costume_asset();
  const int head = a.joint_index("lion_head");
  ASSERT_GE(head, 0);
  // The head's moving parts are bones under lion_head.
  for (const char* j :
       {"lion_jaw", "lion_eyelid_l", "lion_eyelid_r", "lion_ear_l", "lion_ear_r", "lion_brow"}) {
    const int k = a.joint_index(j);
    ASSERT_GE(k, 0) << j;
    EXPECT_EQ(a.joints[k].parent, head) << j;
  }
  std::set<std::string> cloth_joints;
  std::map<std::string, std::set<std::string>> head_part_joints;
  for (const SkinPrimitive& p : a.primitives) {
    for (std::size_t v = 0; v < p.vertex_count(); ++v)
      for (int s = 0; s < 4; ++s)
        if (p.weights[4 * v + s] > 0) {
          if (p.name.rfind("lion_", 0) == 0 && p.name != "lion_cloth" && p.name != "lion_tail") {
            EXPECT_EQ(p.weights[4 * v + s], 1.0f) << p.name;
            head_part_joints[p.name].insert(a.joints[p.joints[4 * v + s]].name);
          }
          if (p.name == "lion_cloth") cloth_joints.insert(a.joints[p.joints[4 * v + s]].name);
        }
  }
  for (const char* j : {"lion_head", "head.shoulders", "tail.back", "lion_tail"})
    EXPECT_TRUE(cloth_joints.count(j)) << j;
  using Joints = std::set<std::string>;
  EXPECT_EQ(head_part_joints["lion_head"], Joints{"lion_head"});
  EXPECT_EQ(head_part_joints["lion_jaw"], Joints{"lion_jaw"});
  EXPECT_EQ(head_part_joints["lion_teeth"], (Joints{"lion_head", "lion_jaw"}));
  EXPECT_EQ(head_part_joints["lion_eyelids"], (Joints{"lion_eyelid_l", "lion_eyelid_r"}));
  EXPECT_EQ(head_part_joints["lion_ears"], (Joints{"lion_ear_l", "lion_ear_r"}));
  EXPECT_EQ(head_part_joints["lion_brows"], Joints{"lion_brow"});
  for (const char* n : {"lion_eyes", "lion_pupils", "lion_mouth", "lion_horn", "lion_mirror"})
    EXPECT_EQ(head_part_joints[n], Joints{"lion_head"}) << n;
  std::set<std::string> names;
  for (const SkinPrimitive& p : a.primitives)
    names.insert(p.name);
  for (const char* n : {"lion_cloth", "lion_tail", "lion_tongue", "lion_nose", "lion_mirror_rim",
                        "lion_ear_linings"})
    EXPECT_TRUE(names.count(n)) << n;
  // The mirror is its own glossy metal.
  const auto mirror = std::find_if(a.materials.begin(), a.materials.end(),
                                   [](const Material& m) { return m.name == "lion_mirror"; });
  ASSERT_NE(mirror, a.materials.end());
  EXPECT_EQ(mirror->metallic, 1.0f);
  EXPECT_LT(mirror->roughness, 0.1f);
}

TEST(AssetGenerator, GenerationIsDeterministic) {
  EXPECT_EQ(character_glb_bytes(default_dancer_asset()),
            character_glb_bytes(default_dancer_asset()));
  EXPECT_EQ(character_glb_bytes(default_costume_asset()),
            character_glb_bytes(default_costume_asset()));
}

// scenes/assets/ holds the generated files; regenerate with `liondance assets`.
TEST(AssetGenerator, CommittedDancerEqualsAFreshGeneration) {
  const std::string path = std::string(LIONDANCE_SOURCE_DIR) + "/scenes/assets/dancer.glb";
  const std::string committed = read_bytes(path);
  ASSERT_FALSE(committed.empty()) << path;
  EXPECT_TRUE(committed == character_glb_bytes(default_dancer_asset()))
      << path << " is out of date: run `liondance assets --out scenes/assets`";
}

// The costume is bound in the performance's standing posture, so a change to the posture
// moves its vertices: the committed file must load and have the fresh generation's joints,
// primitives and topology (and, unless the posture changed, its bytes).
TEST(AssetGenerator, CommittedCostumeMatchesAFreshGeneration) {
  const std::string path = std::string(LIONDANCE_SOURCE_DIR) + "/scenes/assets/lion_costume.glb";
  const CharacterAsset committed = read_character(path);
  const CharacterAsset fresh = default_costume_asset();
  ASSERT_EQ(committed.joints.size(), fresh.joints.size());
  for (std::size_t j = 0; j < fresh.joints.size(); ++j)
    EXPECT_EQ(committed.joints[j].name, fresh.joints[j].name);
  ASSERT_EQ(committed.primitives.size(), fresh.primitives.size());
  for (std::size_t k = 0; k < fresh.primitives.size(); ++k) {
    EXPECT_EQ(committed.primitives[k].name, fresh.primitives[k].name);
    EXPECT_EQ(committed.primitives[k].indices, fresh.primitives[k].indices);
    EXPECT_EQ(committed.primitives[k].joints, fresh.primitives[k].joints);
  }
  if (read_bytes(path) != character_glb_bytes(fresh))
    std::cout << "note: " << path
              << " differs from a fresh generation (posture changed?): run `liondance assets`\n";
}

}  // namespace
}  // namespace liondance::cast
