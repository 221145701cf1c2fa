#pragma once
// A capsule model of a dancer's body, for contact and interpenetration checks between the two
// dancers (docs/anim.md, "Coordination").

#include <array>

#include "anim/math.h"
#include "anim/skeleton.h"

namespace liondance::anim {

// Segment a-b swept by a sphere of `radius` (a sphere when a == b).
struct Capsule {
  Vec3 a;
  Vec3 b;
  double radius = 0.0;
};

enum BodyPart : int {
  kPartPelvis = 0,  // pelvis -> chest (the waist)
  kPartChest,       // chest -> neck
  kPartHead,        // sphere around the skull
  kPartLUpperArm,
  kPartLForearm,
  kPartLHand,  // sphere at the wrist
  kPartRUpperArm,
  kPartRForearm,
  kPartRHand,
  kPartLThigh,
  kPartLShank,
  kPartRThigh,
  kPartRShank,
};
inline constexpr int kBodyPartCount = 13;
const char* body_part_name(int part);

using Body = std::array<Capsule, kBodyPartCount>;

// Radii (for a 1.75 m dancer, scaled with height): waist 0.14, chest 0.15, head 0.11 (centre
// 0.11 above the neck joint, 0.02 forward), upper arm 0.05, forearm 0.04, hand 0.045, thigh
// 0.08, shank 0.055.
Body body_capsules(const Skeleton& skeleton, const std::array<Transform, kJointCount>& world);
double waist_radius(const Skeleton& skeleton);
double hand_radius(const Skeleton& skeleton);
double upper_arm_radius(const Skeleton& skeleton);
double forearm_radius(const Skeleton& skeleton);

// Distance between the surfaces (negative when they overlap: minus the depth).
double capsule_distance(const Capsule& p, const Capsule& q);
// Closest points of segments p0-p1 and q0-q1 (Ericson, Real-Time Collision Detection 5.1.9).
double segment_distance(Vec3 p0, Vec3 p1, Vec3 q0, Vec3 q1);

struct BodyContact {
  double distance = 1e9;  // smallest surface distance over all part pairs
  int part_a = -1;
  int part_b = -1;
};
BodyContact body_distance(const Body& a, const Body& b);

}  // namespace liondance::anim
