#include "cast/lion_rig.h"

#include "cast/lion_head.h"

namespace liondance::cast {

using anim::Anchors;
using anim::DancerPoses;
using anim::det_atan2;
using anim::forward_kinematics;
using anim::joint_from_name;
using anim::joint_name;
using anim::kChest;
using anim::kHeadDancer;
using anim::kTailDancer;
using anim::Performance;
using anim::Quat;
using anim::rest_pose;
using anim::Rhythm;
using anim::rot_z;
using anim::rotate;
using anim::Skeleton;
using anim::Transform;
using anim::Vec3;

namespace {

constexpr const char* kAnchorNames[kAnchorCount] = {
    "lion_head",     "lion_tail",     "head.shoulders", "tail.back",  "lion_jaw",
    "lion_eyelid_l", "lion_eyelid_r", "lion_ear_l",     "lion_ear_r", "lion_brow"};

// The heading of a frame alone: a turn about z taking x to the frame's x projected on the
// ground (cloth carriers turn with the dancer's heading but do not tip with his trunk, which
// would swing the cloth above him about a distant pivot).
// Read from the frame's lateral (y) axis, which stays level when the trunk pitches forward
// (the bent tail dancer's forward axis points almost straight down).
Quat heading(const Quat& q) {
  const Vec3 y = rotate(q, {0, 1, 0});
  return rot_z(det_atan2(-y.x, y.y));
}

}  // namespace

const char* anchor_name(int anchor) {
  return anchor >= 0 && anchor < kAnchorCount ? kAnchorNames[anchor] : "unknown";
}

int anchor_parent(int anchor) {
  return anchor >= kFirstHeadPart && anchor < kAnchorCount ? kAnchorLionHead : -1;
}

std::optional<RigTarget> parse_rig_target(std::string_view name, RigTarget::Part own) {
  for (int a = 0; a < kAnchorCount; ++a)
    if (name == kAnchorNames[a]) return RigTarget{RigTarget::kAnchor, a};
  RigTarget::Part part = own;
  if (name.starts_with("head.")) {
    part = RigTarget::kHeadDancer;
    name.remove_prefix(5);
  } else if (name.starts_with("tail.")) {
    part = RigTarget::kTailDancer;
    name.remove_prefix(5);
  }
  const int joint = joint_from_name(std::string(name));
  if (joint < 0 || part == RigTarget::kAnchor) return std::nullopt;
  return RigTarget{part, joint};
}

std::string rig_target_name(const RigTarget& target) {
  switch (target.part) {
    case RigTarget::kHeadDancer:
      return std::string("head.") + joint_name(target.index);
    case RigTarget::kTailDancer:
      return std::string("tail.") + joint_name(target.index);
    case RigTarget::kAnchor:
      break;
  }
  return anchor_name(target.index);
}

const Transform& rig_transform(const LionRig& rig, const RigTarget& target) {
  switch (target.part) {
    case RigTarget::kHeadDancer:
      return rig.head[target.index];
    case RigTarget::kTailDancer:
      return rig.tail[target.index];
    case RigTarget::kAnchor:
      break;
  }
  return rig.anchors[target.index];
}

LionRig lion_rig(const DancerPoses& poses, const HeadActing& acting) {
  LionRig rig;
  rig.head = poses.world[kHeadDancer];
  rig.tail = poses.world[kTailDancer];
  const Anchors& a = poses.anchors;
  rig.anchors[kAnchorLionHead] = a.lion_head;
  rig.anchors[kAnchorLionTail] = {a.tail_point, heading(rig.tail[kChest].rotation)};
  rig.anchors[kAnchorHeadShoulders] = {0.5 * (a.head_left_shoulder + a.head_right_shoulder),
                                       heading(rig.head[kChest].rotation)};
  rig.anchors[kAnchorTailBack] = {a.tail_back, heading(rig.tail[kChest].rotation)};
  for (int part = kFirstHeadPart; part < kAnchorCount; ++part)
    rig.anchors[part] = a.lion_head * head_part_local(part, acting);
  return rig;
}

LionRig lion_rig_at(const Performance& performance, double t) {
  return lion_rig(performance.pose_at(t), default_head_acting(performance, t));
}

LionRig costume_bind_rig(const Skeleton& head, const Skeleton& tail, double separation) {
  const double h = 0.5 * separation, w = 0.2;
  const planner::Piles piles = {{h, w, 0.0}, {h, -w, 0.0}, {-h, w, 0.0}, {-h, -w, 0.0}};
  const Performance standing(piles, {planner::Configuration{{0, 1, 2, 3}}}, Rhythm{}, head, tail);
  return lion_rig(standing.pose_at(0.0));
}

LionRig dancer_rest_rig(const Skeleton& skeleton) {
  LionRig rig;
  rig.head = forward_kinematics(skeleton, rest_pose(skeleton));
  rig.tail = rig.head;
  for (Transform& t : rig.anchors)
    t = rig.head[kChest];
  return rig;
}

}  // namespace liondance::cast
