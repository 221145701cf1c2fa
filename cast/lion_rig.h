#pragma once
// Everything a character's skin can follow, posed: both dancers' joints and the costume's
// anchors (the lion-head prop, the tail end, the head dancer's shoulders, the tail dancer's
// back). World transforms, z up.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "anim/math.h"
#include "anim/performance.h"
#include "anim/skeleton.h"

namespace liondance::cast {

// Costume anchors: frames that ride on the dancers close to where the cloth lies, so the cloth
// turns about nearby pivots (short lever arms) rather than about the dancers' hips.
enum Anchor : int {
  kAnchorLionHead = 0,   // "lion_head": the head prop (origin at its centre, x forward)
  kAnchorLionTail,       // "lion_tail": the tail point, with tail.back's heading
  kAnchorHeadShoulders,  // "head.shoulders": between the head dancer's shoulders, his heading
  kAnchorTailBack,       // "tail.back": the tail dancer's back, his heading
};
inline constexpr int kAnchorCount = 4;
const char* anchor_name(int anchor);

struct LionRig {
  std::array<anim::Transform, anim::kJointCount> head{};  // head dancer's joints (world)
  std::array<anim::Transform, anim::kJointCount> tail{};  // tail dancer's
  std::array<anim::Transform, kAnchorCount> anchors{};
};

// A rig element, named in text as
//   "head.<joint>" / "tail.<joint>"  a joint of the head / tail dancer (skeleton.h names),
//   "<joint>"                         a joint of the character's own dancer,
//   an anchor name                    "lion_head", "lion_tail", "head.shoulders", "tail.back".
struct RigTarget {
  enum Part { kHeadDancer, kTailDancer, kAnchor };
  Part part = kHeadDancer;
  int index = 0;  // the joint (dancers) or the Anchor

  friend bool operator==(const RigTarget&, const RigTarget&) = default;
};

// nullopt for an unknown name. `own` is the dancer a bare joint name refers to.
std::optional<RigTarget> parse_rig_target(std::string_view name,
                                          RigTarget::Part own = RigTarget::kHeadDancer);
std::string rig_target_name(const RigTarget& target);

const anim::Transform& rig_transform(const LionRig& rig, const RigTarget& target);

// The rig of a performance's frame.
LionRig lion_rig(const anim::DancerPoses& poses);

// The costume's bind pose: the performance's own standing posture (both dancers in the ready
// stance on four level plates at ground height, the head dancer's feet at x = +separation / 2,
// the tail dancer's at -separation / 2, facing +x), so the cloth is modelled over the bent
// tail dancer as he dances.
LionRig costume_bind_rig(const anim::Skeleton& head, const anim::Skeleton& tail,
                         double separation = 1.1);
// A dancer's bind pose: its rest pose at the origin (for either dancer's joints).
LionRig dancer_rest_rig(const anim::Skeleton& skeleton);

}  // namespace liondance::cast
