#pragma once
// Procedural character assets: the dancer (body, skin, trousers, shoes) and the lion costume
// (a head that acts, lion_head.h; a body cloth and tail skinned to both dancers).
// Deterministic: the same skeletons give bitwise the same assets (and .glb bytes).

#include "anim/skeleton.h"
#include "cast/character_asset.h"
#include "cast/costume_pattern.h"
#include "cast/lion_rig.h"

namespace liondance::cast {

// Joints named as in skeleton.h ("pelvis", "l_knee", ...), bound in the skeleton's rest pose at
// the origin. Primitives: "body" (shirt, sleeves), "skin" (head, neck, hands), "trousers",
// "shoes", each with its own material of the same name prefixed "dancer_".
CharacterAsset generate_dancer(const anim::Skeleton& skeleton);

// Joints named as rig targets (lion_rig.h: "lion_head", "head.chest", "tail.pelvis",
// "lion_tail", and the head's parts "lion_jaw", "lion_eyelid_l", ... under lion_head), bound in
// `bind` (costume_bind_rig). Primitives: the head's (add_lion_head, on lion_head and its parts),
// "lion_cloth" (the body cloth from the head's back rim over both dancers to the tail) and
// "lion_tail".
// `scheme` colours the head and patterns the cloth (costume_pattern.h).
CharacterAsset generate_lion_costume(const LionRig& bind);
CharacterAsset generate_lion_costume(const LionRig& bind, const CostumeScheme& scheme);

// The committed defaults (scenes/assets/dancer.glb and lion_costume.glb): both dancers of
// make_skeleton()'s standard height, the costume bound in costume_bind_rig of those.
CharacterAsset default_dancer_asset();
LionRig default_costume_bind_rig();
CharacterAsset default_costume_asset();
inline constexpr const char* kDancerAssetFile = "dancer.glb";
inline constexpr const char* kCostumeAssetFile = "lion_costume.glb";

// The costume's cloth primitives (whose stretch is measured).
inline constexpr const char* kClothPrimitives[] = {"lion_cloth", "lion_tail"};

}  // namespace liondance::cast
