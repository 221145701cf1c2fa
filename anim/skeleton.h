#pragma once
// The paper's humanoid: 15 nodes, 40 degrees of freedom, joint limits, forward kinematics.
// docs/anim.md has the table (offsets, DOFs, limits) and the anthropometric sources.
//
// Frames: the rest pose stands at the origin facing +x, left is +y, z up, arms hanging at the
// sides; every joint's local frame is then parallel to the world's, so a local rotation of
// identity everywhere is the rest pose. Limbs point along their local -z.

#include <array>
#include <string>
#include <vector>

#include "anim/math.h"

namespace liondance::anim {

// Node order is stable: glTF node names and indices follow it.
enum Joint : int {
  kPelvis = 0,  // root, 6 DOF; at the hip joints' height, between them
  kChest,       // spine (lumbar + thoracic), 3
  kHead,        // neck joint at the base of the skull's column (C7..C1 lumped), 3
  kLShoulder,   // glenohumeral, 3
  kLElbow,      // flexion + forearm pronation, 2
  kLHand,       // wrist, 2 (flexion, deviation)
  kRShoulder,
  kRElbow,
  kRHand,
  kLHip,    // 3
  kLKnee,   // 1 (flexion)
  kLAnkle,  // 3 (talocrural + subtalar lumped: flexion, inversion, abduction)
  kRHip,
  kRKnee,
  kRAnkle,
};
inline constexpr int kJointCount = 15;
inline constexpr int kDofCount = 40;  // 6 (root) + 34 rotational

const char* joint_name(int joint);             // "pelvis", "chest", "head", "l_shoulder", ...
int joint_parent(int joint);                   // -1 for the pelvis
int joint_dof(int joint);                      // 6 for the pelvis, else 1..3
int joint_from_name(const std::string& name);  // -1 when unknown

// Proportions of one dancer (docs/anim.md, "Skeleton"): segment lengths are fixed fractions
// of the standing height (Drillis & Contini 1966, Winter 2009).
struct Skeleton {
  double height = 1.75;
  std::array<Vec3, kJointCount> offsets{};  // in the parent's frame; the pelvis: rest position

  double thigh() const;      // hip to knee
  double shank() const;      // knee to ankle
  double upper_arm() const;  // shoulder to elbow
  double forearm() const;    // elbow to wrist
  double leg() const { return thigh() + shank(); }
  double arm() const { return upper_arm() + forearm(); }

  // The sole: a box under the ankle, level in the foot frame (the ankle's frame).
  double foot_length() const { return 0.152 * height; }
  double foot_width() const { return 0.055 * height; }
  double ankle_height() const { return 0.039 * height; }
  // The sole's centre (the point that lands on a plate centre), in the foot frame.
  Vec3 sole_centre_offset() const { return {0.30 * foot_length(), 0.0, -ankle_height()}; }
  // Width of the body scale: 1 for a 1.75 m dancer (capsule radii scale with it).
  double scale() const { return height / 1.75; }
};

Skeleton make_skeleton(double height = 1.75);

// Root position plus one local rotation per joint (rotation[kPelvis] is the root's world
// rotation). A default Pose is the rest pose at the origin only after `rest_pose`.
struct Pose {
  Vec3 root;
  std::array<Quat, kJointCount> rotation{};

  friend bool operator==(const Pose&, const Pose&) = default;
};

Pose rest_pose(const Skeleton& skeleton);  // root at the pelvis's rest position

// World transform of every joint: world[j] = world[parent] * (offset_j, rotation_j).
std::array<Transform, kJointCount> forward_kinematics(const Skeleton& skeleton, const Pose& pose);

// Joint limits ------------------------------------------------------------------------------
//
// A local rotation is decomposed as R = Ry(a) Rx(b) Rz(c) (intrinsic y, then x, then z):
// a = pitch/flexion about the lateral axis, b = roll/abduction about the forward axis,
// c = twist about the limb (or yaw). Sign conventions (docs/anim.md): for a limb hanging
// along -z, +a swings it backward, +b swings it to +y (left); for the trunk and head +a bends
// forward; for the foot +a points the toes down. A DOF a joint lacks has the range [0, 0].

struct DofRange {
  double min = 0.0;  // radians
  double max = 0.0;
};

struct JointLimits {
  std::array<DofRange, 3> range{};  // a (y), b (x), c (z)
};

const JointLimits& joint_limits(int joint);  // pelvis: unlimited
const char* dof_name(int joint, int axis);   // "l_hip.flexion(-y)", ...

// (a, b, c) of R = Ry(a) Rx(b) Rz(c); b in [-pi/2, pi/2].
Vec3 euler_yxz(Quat q);
Quat from_euler_yxz(double a, double b, double c);

struct LimitViolation {
  int joint;
  int axis;  // 0 = a (y), 1 = b (x), 2 = c (z)
  double value;
  double min;
  double max;
};

// Every DOF outside its range by more than `tolerance` radians (a locked DOF's range is
// [0, 0], so any rotation about it beyond the tolerance is reported).
std::vector<LimitViolation> check_limits(const Pose& pose, double tolerance = 1e-6);

}  // namespace liondance::anim
