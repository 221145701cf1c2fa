// Binding characters to the rig: joint maps, unmapped joints, user characters from a file.

#include "cast/character.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "cast/asset_generator.h"
#include "cast/gltf_io.h"
#include "cast/skinning.h"

namespace liondance::cast {

using anim::kJointCount;
using anim::kLHand;
using anim::kLKnee;
using anim::make_skeleton;
using anim::Skeleton;
namespace {

// A "user" character: the dancer with its joints renamed as a foreign rig names them, an extra
// finger joint under the left hand, and the whole thing 0.2 m to the side of the origin.
CharacterAsset user_asset(JointMap& map) {
  CharacterAsset a = default_dancer_asset();
  a.name = "user";
  for (SkinJoint& j : a.joints) {
    const std::string ours = j.name;
    j.name = "rig:" + ours;
    map[j.name] = ours;
  }
  SkinJoint finger;
  finger.name = "rig:l_finger";
  finger.parent = kLHand;
  finger.rest_local = translation4f(0, 0, -0.08f);
  const Mat4f hand_world = a.bind_world()[kLHand];
  finger.inverse_bind = inverse_affine(multiply(hand_world, finger.rest_local));
  a.joints.push_back(finger);
  // Move the fingertip vertices of the left hand onto the finger.
  for (SkinPrimitive& p : a.primitives)
    for (std::size_t v = 0; v < p.vertex_count(); ++v)
      if (p.joints[4 * v] == kLHand && p.weights[4 * v] == 1.0f)
        p.joints[4 * v] = static_cast<std::uint16_t>(a.joints.size() - 1);
  // Offset everything: the joints' bind and the mesh.
  for (SkinJoint& j : a.joints) {
    if (j.parent < 0) j.rest_local[13] += 0.2f;
    j.inverse_bind = multiply(j.inverse_bind, translation4f(0, -0.2f, 0));
  }
  for (SkinPrimitive& p : a.primitives)
    for (std::size_t v = 0; v < p.vertex_count(); ++v)
      p.positions[3 * v + 1] += 0.2f;
  return a;
}

TEST(Character, UserCharacterWithJointMapLoadsFromAFileAndRetargets) {
  JointMap map;
  const CharacterAsset asset = user_asset(map);
  const auto path = std::filesystem::temp_directory_path() / "liondance_user_character.glb";
  write_character_glb(asset, path);
  const Skeleton s = make_skeleton();
  const LionRig rest = dancer_rest_rig(s);
  const Character c = load_character(path, RigTarget::kTailDancer, map, rest);
  std::filesystem::remove(path);

  ASSERT_EQ(c.targets().size(), std::size_t(kJointCount + 1));
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_TRUE(c.mapped()[j]);
    EXPECT_EQ(c.targets()[j], (RigTarget{RigTarget::kTailDancer, j}));
  }
  EXPECT_FALSE(c.mapped()[kJointCount]);  // the finger follows its hand
  EXPECT_EQ(c.targets()[kJointCount], (RigTarget{RigTarget::kTailDancer, kLHand}));

  // At the rig's rest pose the mesh lands on the rig: moved back by the 0.2 m offset.
  const std::vector<SkinnedMesh> meshes = skin(c, rest);
  const CharacterAsset plain = default_dancer_asset();
  for (std::size_t k = 0; k < meshes.size(); ++k)
    for (std::size_t i = 0; i < meshes[k].positions.size(); ++i)
      ASSERT_NEAR(meshes[k].positions[i], plain.primitives[k].positions[i], 2e-5)
          << meshes[k].name << " " << i;
}

TEST(Character, BadJointMapsNameTheJoint) {
  const Skeleton s = make_skeleton();
  const LionRig rest = dancer_rest_rig(s);
  try {
    Character(default_dancer_asset(), RigTarget::kHeadDancer, {{"pelvis", "tail.nose"}}, rest);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tail.nose"), std::string::npos) << e.what();
  }
  try {
    Character(default_dancer_asset(), RigTarget::kHeadDancer, {{"Hips", "pelvis"}}, rest);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Hips"), std::string::npos) << e.what();
  }
  // No name resolves and nothing is mapped.
  CharacterAsset foreign = default_dancer_asset();
  for (SkinJoint& j : foreign.joints)
    j.name = "x_" + j.name;
  EXPECT_THROW(Character(foreign, RigTarget::kHeadDancer, {}, rest), std::invalid_argument);
}

TEST(Character, RigTargetNamesRoundTrip) {
  for (int j = 0; j < kJointCount; ++j)
    for (RigTarget::Part part : {RigTarget::kHeadDancer, RigTarget::kTailDancer}) {
      const RigTarget t{part, j};
      EXPECT_EQ(parse_rig_target(rig_target_name(t)), t);
    }
  for (int a = 0; a < kAnchorCount; ++a) {
    const RigTarget t{RigTarget::kAnchor, a};
    EXPECT_EQ(parse_rig_target(rig_target_name(t)), t);
  }
  EXPECT_EQ(parse_rig_target("l_knee", RigTarget::kTailDancer),
            (RigTarget{RigTarget::kTailDancer, kLKnee}));
  EXPECT_FALSE(parse_rig_target("head.tail"));
  EXPECT_FALSE(parse_rig_target(""));
}

}  // namespace
}  // namespace liondance::cast
