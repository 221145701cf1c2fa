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
// turns about nearby pivots (short lever arms) rather than about the dancers' hips; and the
// head's moving parts, each hinged on the head prop (lion_head.h places the pivots).
enum Anchor : int {
  kAnchorLionHead = 0,   // "lion_head": the head prop (origin at its centre, x forward)
  kAnchorLionTail,       // "lion_tail": the tail point, with tail.back's heading
  kAnchorHeadShoulders,  // "head.shoulders": between the head dancer's shoulders, his heading
  kAnchorTailBack,       // "tail.back": the tail dancer's back, his heading
  kAnchorJaw,            // "lion_jaw": the lower jaw, hinged at the back of the mouth
  kAnchorEyelidL,        // "lion_eyelid_l": the left upper eyelid, turning about the eye's centre
  kAnchorEyelidR,        // "lion_eyelid_r"
  kAnchorEarL,           // "lion_ear_l": the left ear, swinging about its base
  kAnchorEarR,           // "lion_ear_r"
  kAnchorBrow,           // "lion_brow": both brows, tipping about a pivot behind them
};
inline constexpr int kAnchorCount = 10;
inline constexpr int kFirstHeadPart = kAnchorJaw;  // anchors from here on are parts of the head
const char* anchor_name(int anchor);
// The anchor a head part hangs from (kAnchorLionHead), -1 for the others (world frames).
int anchor_parent(int anchor);

// The head's acting channels: what choreography drives (default_head_acting in lion_head.h
// gives a procedural performance of them). Zero is the rest pose the costume is modelled in.
struct HeadActing {
  double jaw_open = 0.0;  // radians the lower jaw turns down about its hinge, [0, kMaxJawOpen]
  double blink_l = 0.0;   // left upper eyelid: 0 open, 1 closed over the eye
  double blink_r = 0.0;
  double ear_l = 0.0;  // radians the left ear swings out and down (negative: pricked up)
  double ear_r = 0.0;
  double brow = 0.0;  // -1 knitted down .. 1 raised
};
inline constexpr double kMaxJawOpen = 0.55;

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

// The rig of a performance's frame, the head acting as `acting` says.
LionRig lion_rig(const anim::DancerPoses& poses, const HeadActing& acting = {});
// The rig at time t with the head's procedural acting (default_head_acting): what a shot's
// frames and its glTF export use.
LionRig lion_rig_at(const anim::Performance& performance, double t);

// The costume's bind pose: the performance's own standing posture (both dancers in the ready
// stance on four level plates at ground height, the head dancer's feet at x = +separation / 2,
// the tail dancer's at -separation / 2, facing +x), so the cloth is modelled over the bent
// tail dancer as he dances.
LionRig costume_bind_rig(const anim::Skeleton& head, const anim::Skeleton& tail,
                         double separation = 1.1);
// A dancer's bind pose: its rest pose at the origin (for either dancer's joints).
LionRig dancer_rest_rig(const anim::Skeleton& skeleton);

}  // namespace liondance::cast
