#pragma once
// A character ready to skin: a rigged asset whose every skin joint is bound to an element of
// the lion rig (a dancer's joint or a costume anchor) through a joint-name map.
//
// Binding: each asset joint j is mapped to a rig target (lion_rig.h). Its skin matrix for a
// posed rig is
//   S_j = T(w_j) Rot(W_j) Rot(R_j)^-1 T(-b_j)
// with W_j the target's posed world transform (translation w_j), R_j its transform in the
// rest rig the character was bound against, and b_j the joint's bind position from the asset's
// inverse bind matrix. For the generated assets b_j is R_j's translation and S_j reduces to
// the usual W_j * inverseBind_j; a user's character whose bind pose differs gets each joint
// moved onto the rig's joint and turned by the rig's rotation since rest (retargeting by
// position). Joints the map leaves out follow their nearest mapped ancestor.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cast/character_asset.h"
#include "cast/lion_rig.h"

namespace liondance::cast {

// Asset joint name -> rig target name ("pelvis", "l_knee", "head.chest", "lion_head", ...).
// Joints not in the map are looked up under their own name first.
using JointMap = std::map<std::string, std::string>;

// A 3x4 affine matrix in float, column-major (x, y, z axes then translation): the skinning
// inner loop's type.
struct Affine3f {
  float m[12];
};

class Character {
 public:
  // Throws std::invalid_argument naming the joint when a map entry names an unknown target or
  // no joint of the asset can be bound.
  Character(CharacterAsset asset, RigTarget::Part own, const JointMap& map, const LionRig& rest);

  const CharacterAsset& asset() const { return asset_; }
  const std::string& name() const { return asset_.name; }
  RigTarget::Part own() const { return own_; }
  // Per asset joint: what it follows (for an unmapped joint, its mapped ancestor's target).
  const std::vector<RigTarget>& targets() const { return targets_; }
  // Per asset joint: whether the map (or its own name) bound it directly.
  const std::vector<bool>& mapped() const { return mapped_; }

  // S_j for every asset joint.
  void skin_matrices(const LionRig& posed, std::vector<Affine3f>& out) const;

 private:
  CharacterAsset asset_;
  RigTarget::Part own_;
  std::vector<RigTarget> targets_;
  std::vector<bool> mapped_;
  std::vector<anim::Transform> rest_;  // R_j
  std::vector<anim::Vec3> bind_;       // b_j
};

Character load_character(const std::filesystem::path& path, RigTarget::Part own,
                         const JointMap& map, const LionRig& rest);

}  // namespace liondance::cast
