// The 15-node humanoid: names, hierarchy, proportions, FK, joint limits.

#include "anim/skeleton.h"

#include <cmath>

#include "planner/troupe.h"

namespace liondance::anim {

namespace {

constexpr const char* kNames[kJointCount] = {
    "pelvis", "chest", "head",   "l_shoulder", "l_elbow", "l_hand", "r_shoulder", "r_elbow",
    "r_hand", "l_hip", "l_knee", "l_ankle",    "r_hip",   "r_knee", "r_ankle"};
constexpr int kParents[kJointCount] = {-1, 0, 1, 1, 3, 4, 1, 6, 7, 0, 9, 10, 0, 12, 13};
constexpr int kDofs[kJointCount] = {6, 3, 3, 3, 2, 2, 3, 2, 2, 3, 1, 3, 3, 1, 3};

// Proportions are the performers' (planner/troupe.h): the planner's grip model reads the same.
using P = planner::Proportions;
constexpr double kHipHeight = P::kHip;
constexpr double kChestHeight = P::kChest;
constexpr double kNeckHeight = P::kNeck;
constexpr double kShoulderHeight = P::kShoulder;
constexpr double kElbowHeight = P::kElbow;
constexpr double kWristHeight = P::kWrist;
constexpr double kKneeHeight = P::kKnee;
constexpr double kAnkleHeight = P::kAnkle;
constexpr double kShoulderHalfWidth = P::kShoulderHalfWidth;
constexpr double kHipHalfWidth = P::kHipHalfWidth;

JointLimits make(DofRange a, DofRange b, DofRange c) {
  return {{a, b, c}};
}
DofRange deg(double lo, double hi) {
  return {lo * kDegree, hi * kDegree};
}
constexpr DofRange kLocked{0.0, 0.0};
constexpr double kFree = 1e9;

const std::array<JointLimits, kJointCount>& limits_table() {
  // The knee and the ankle as the planner's leg reach sees them: one description.
  static const planner::Troupe p;
  static const DofRange knee{0.0, p.knee_flexion_max};
  static const DofRange ankle_flexion{-p.ankle_dorsiflexion_max, p.ankle_plantarflexion_max};
  static const std::array<JointLimits, kJointCount> table = {
      make({-kFree, kFree}, {-kFree, kFree}, {-kFree, kFree}),  // pelvis (root)
      make(deg(-30, 85), deg(-35, 35), deg(-45, 45)),           // chest: bend, side, twist
      make(deg(-60, 70), deg(-40, 40), deg(-70, 70)),           // head: nod, tilt, turn
      make(deg(-180, 60), deg(-40, 170), deg(-90, 90)),         // l_shoulder: -a flexion
      make(deg(-150, 0), kLocked, deg(-90, 90)),                // l_elbow: -a flexion, pron.
      make(deg(-80, 70), deg(-25, 35), kLocked),                // l_hand
      make(deg(-180, 60), deg(-170, 40), deg(-90, 90)),         // r_shoulder (mirror b, c)
      make(deg(-150, 0), kLocked, deg(-90, 90)),                // r_elbow
      make(deg(-80, 70), deg(-35, 25), kLocked),                // r_hand
      make(deg(-125, 30), deg(-30, 60), deg(-45, 45)),          // l_hip: -a flexion, +b abd.
      make(knee, kLocked, kLocked),                             // l_knee: +a flexion
      // Ankle: the performers' ranges (planner/troupe.h). For the left foot -b turns the
      // sole to face medially (-y, inversion); the right foot mirrors it.
      make(ankle_flexion, {-p.ankle_inversion_max, p.ankle_eversion_max},
           deg(-30, 30)),                               // l_ankle: -a dorsiflexion
      make(deg(-125, 30), deg(-60, 30), deg(-45, 45)),  // r_hip: -b abduction
      make(knee, kLocked, kLocked),                     // r_knee
      make(ankle_flexion, {-p.ankle_eversion_max, p.ankle_inversion_max},
           deg(-30, 30)),  // r_ankle: +b inversion
  };
  return table;
}

}  // namespace

const char* joint_name(int joint) {
  return joint >= 0 && joint < kJointCount ? kNames[joint] : "unknown";
}
int joint_parent(int joint) {
  return kParents[joint];
}
int joint_dof(int joint) {
  return kDofs[joint];
}
int joint_from_name(const std::string& name) {
  for (int j = 0; j < kJointCount; ++j)
    if (name == kNames[j]) return j;
  return -1;
}

double Skeleton::thigh() const {
  return -offsets[kLKnee].z;
}
double Skeleton::shank() const {
  return -offsets[kLAnkle].z;
}
double Skeleton::upper_arm() const {
  return -offsets[kLElbow].z;
}
double Skeleton::forearm() const {
  return -offsets[kLHand].z;
}

Skeleton make_skeleton(double height) {
  Skeleton s;
  s.height = height;
  const double h = height;
  auto& o = s.offsets;
  o[kPelvis] = {0.0, 0.0, kHipHeight * h};
  o[kChest] = {0.0, 0.0, (kChestHeight - kHipHeight) * h};
  o[kHead] = {0.0, 0.0, (kNeckHeight - kChestHeight) * h};
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 1.0 : -1.0;
    const int shoulder = side == 0 ? kLShoulder : kRShoulder;
    const int hip = side == 0 ? kLHip : kRHip;
    o[shoulder] = {0.0, y * kShoulderHalfWidth * h, (kShoulderHeight - kChestHeight) * h};
    o[shoulder + 1] = {0.0, 0.0, -(kShoulderHeight - kElbowHeight) * h};
    o[shoulder + 2] = {0.0, 0.0, -(kElbowHeight - kWristHeight) * h};
    o[hip] = {0.0, y * kHipHalfWidth * h, 0.0};
    o[hip + 1] = {0.0, 0.0, -(kHipHeight - kKneeHeight) * h};
    o[hip + 2] = {0.0, 0.0, -(kKneeHeight - kAnkleHeight) * h};
  }
  return s;
}

Pose rest_pose(const Skeleton& skeleton) {
  Pose p;
  p.root = skeleton.offsets[kPelvis];
  return p;
}

std::array<Transform, kJointCount> forward_kinematics(const Skeleton& skeleton, const Pose& pose) {
  std::array<Transform, kJointCount> world;
  world[kPelvis] = {pose.root, pose.rotation[kPelvis]};
  // Parents precede children in the node order.
  for (int j = 1; j < kJointCount; ++j)
    world[j] = world[kParents[j]] * Transform{skeleton.offsets[j], pose.rotation[j]};
  return world;
}

const JointLimits& joint_limits(int joint) {
  return limits_table()[joint];
}

const char* dof_name(int joint, int axis) {
  static const char* kAxis[3] = {"a(y)", "b(x)", "c(z)"};
  static std::array<std::array<std::string, 3>, kJointCount> names = [] {
    std::array<std::array<std::string, 3>, kJointCount> n;
    for (int j = 0; j < kJointCount; ++j)
      for (int a = 0; a < 3; ++a)
        n[j][a] = std::string(kNames[j]) + "." + kAxis[a];
    return n;
  }();
  return names[joint][axis].c_str();
}

Vec3 euler_yxz(Quat q) {
  q = normalize(q);
  // Matrix entries of R = Ry(a) Rx(b) Rz(c):
  //   R02 = sin a cos b, R22 = cos a cos b, R12 = -sin b, R10 = cos b sin c, R11 = cos b cos c.
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  const double r02 = 2.0 * (x * z + w * y);
  const double r22 = 1.0 - 2.0 * (x * x + y * y);
  const double r12 = 2.0 * (y * z - w * x);
  const double r10 = 2.0 * (x * y + w * z);
  const double r11 = 1.0 - 2.0 * (x * x + z * z);
  return {det_atan2(r02, r22), det_asin(-r12), det_atan2(r10, r11)};
}

Quat from_euler_yxz(double a, double b, double c) {
  return rot_y(a) * rot_x(b) * rot_z(c);
}

std::vector<LimitViolation> check_limits(const Pose& pose, double tolerance) {
  std::vector<LimitViolation> out;
  for (int j = 1; j < kJointCount; ++j) {
    const Vec3 e = euler_yxz(pose.rotation[j]);
    const double v[3] = {e.x, e.y, e.z};
    const JointLimits& lim = joint_limits(j);
    for (int a = 0; a < 3; ++a) {
      const DofRange r = lim.range[a];
      if (v[a] < r.min - tolerance || v[a] > r.max + tolerance)
        out.push_back({j, a, v[a], r.min, r.max});
    }
  }
  return out;
}

}  // namespace liondance::anim
