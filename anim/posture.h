#pragma once
// The posture rules a Performance poses its dancers with, shared by its files (internal to
// anim/): the soft limits, the per-frame pelvis constraint and hip guard, the tail dancer's
// trunk and arms towards the grips, the lion head, and the legs by IK with their guards.
// docs/anim.md, "Posture rules" and "Inverse kinematics".

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "anim/body.h"
#include "anim/math.h"
#include "anim/performance.h"
#include "anim/skeleton.h"

namespace liondance::anim::posture {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kSwivelProbe = 1e-3;  // radians: the knee and elbow guards' rates

inline Vec3 flat(Vec3 v) {
  return {v.x, v.y, 0.0};
}
inline Vec3 heading(double yaw) {
  return {det_cos(yaw), det_sin(yaw), 0.0};
}
inline double wrap_near(double a, double reference) {
  while (a - reference > kPi)
    a -= 2.0 * kPi;
  while (a - reference < -kPi)
    a += 2.0 * kPi;
  return a;
}
// The ankle for a level foot whose sole centre is at `sole`, heading `yaw`.
inline Vec3 ankle_for(const Skeleton& s, Vec3 sole, double yaw) {
  return sole - rotate(rot_z(yaw), s.sole_centre_offset());
}
inline Quat pelvis_rotation(const KeyPosture& k) {
  return rot_z(k.yaw) * rot_y(k.pelvis_pitch) * rot_x(k.pelvis_roll);
}
// Component-wise blend of two trunks (the stance switches half way).
KeyPosture mix(const KeyPosture& a, const KeyPosture& b, double s);

// C1 smooth minimum / maximum: equal to min / max when a and b differ by more than w, a
// quadratic blend (never above the min, never below the max) within w.
inline double smooth_min(double a, double b, double w) {
  const double g = w - std::fabs(a - b);
  return g <= 0.0 ? std::min(a, b) : std::min(a, b) - g * g / (4.0 * w);
}
inline double smooth_max(double a, double b, double w) {
  return -smooth_min(-a, -b, w);
}
// x kept inside the middle 90% of [r.min, r.max]: unchanged up to 80% of that half-width,
// then approaching its edge asymptotically (C1). A locked range [m, m] gives m. With `slope`,
// also d soft_limit / dx there: 1 inside, falling towards 0 far outside (continuous).
double soft_limit(double x, DofRange r, double* slope = nullptr);
// x >= 0 kept below cap: unchanged up to 0.8 cap, then approaching cap asymptotically (C1 in x,
// and 0 at 0 whatever the cap; 0 for a cap <= 0).
double soft_cap(double x, double cap);
// How far x lies beyond [inside.min, inside.max] (negative below), C1 over width w: 0 inside.
inline double soft_excess(double x, DofRange inside, double w) {
  return smooth_max(x - inside.max, 0.0, w) - smooth_max(inside.min - x, 0.0, w);
}

// What one dancer's limbs reach for in a frame.
struct Targets {
  std::array<Vec3, 2> sole;  // left, right
  std::array<double, 2> foot_yaw{};
  std::array<double, 2> relax{};
  bool arms = false;
  std::array<Vec3, 2> hand;
  std::array<Vec3, 2> elbow_pole;
};

// Legs (legs.cpp) ------------------------------------------------------------------------------

// The knee's pole for a leg from `hip` to `ankle` (segments a, b), the foot heading `yaw`.
Vec3 knee_pole(Vec3 hip, Vec3 ankle, double a, double b, double yaw);
// Poses one dancer: trunk from the key, legs and arms by two-bone IK (the legs with their twist
// and roll guards and the heel raise). Returns the number of limbs whose target was out of
// reach; `heel` gets each foot's heel raise.
int pose_dancer(const Skeleton& s, const KeyPosture& k, const Targets& t, Pose& pose,
                std::array<Transform, kJointCount>& world, std::array<double, 2>& heel);

// Trunk and arms (posture.cpp) -----------------------------------------------------------------

// The pelvis heights the legs allow: from the lowest it may still sink to, to the highest.
struct PelvisBounds {
  double low = -kInf;
  double high = kInf;
};
// Moves the pelvis so that every leg's hip-ankle distance stays inside its bounds (relax: each
// foot's swing relax, drop: its swing's drop), and returns those bounds.
PelvisBounds constrain_pelvis(const Skeleton& s, KeyPosture& k, const std::array<Vec3, 2>& sole,
                              const std::array<double, 2>& yaw, const std::array<double, 2>& relax,
                              const std::array<double, 2>& drop);
// The world transform of the chest for a trunk posture (no limbs needed).
Transform chest_world(const Skeleton& s, const KeyPosture& k);
// Pitches and rolls the pelvis back where a hip would flex or spread too far, the chest taking
// the trunk's lean over.
void guard_hips(const Skeleton& s, KeyPosture& k, const std::array<Vec3, 2>& sole,
                const std::array<double, 2>& yaw);
// Grip points on the head dancer's waist, for its pelvis transform.
std::array<Vec3, 2> grip_points(const Skeleton& head, const Skeleton& tail,
                                const Transform& head_pelvis);
// The wrist to the middle of the closed hand that holds the belt (the performers' proportion).
double grip_hand(const Skeleton& tail);
// How much further the pelvis may pitch forward before a hip flexes past its comfort, radians.
double hip_room(const Skeleton& s, const KeyPosture& k, const std::array<Vec3, 2>& sole,
                const std::array<double, 2>& yaw);
// The tail dancer's trunk bent forward by e beyond its key (e < 0 straightens it): the hips take
// up to `hip_room` of it, the spine the rest; the head looks up.
KeyPosture bend_trunk(KeyPosture k, double e, double hip_room);
// The tail dancer bends forward beyond its key's bend where its hands would not reach.
void fit_tail_trunk(const Skeleton& tail, KeyPosture& k, const std::array<Vec3, 2>& grips,
                    double hip_room);

// The tail dancer's wrists a closed hand short of the grips (within reach, clear of the head
// dancer); `gap` gets how far the hands stop short.
void tail_arm_targets(const Skeleton& tail, const KeyPosture& k, const std::array<Vec3, 2>& grips,
                      const Body& head_body, Targets& t, double& gap);
// The grip by construction (grip.cpp): the head dancer's hips inside the band the planner's grip
// model assumes (`low`, `high`: heights over its plates `plates`), and the tail dancer's hips
// lowered (raised) within its band and what its legs allow where its hands would not reach a low
// (high) belt from where its legs put them.
void keep_hips_in_band(KeyPosture& k, double plates, double low, double high);
void hips_to_the_belt(const Skeleton& tail, KeyPosture& k, const std::array<Vec3, 2>& grips,
                      double plates, double low, double high, PelvisBounds legs, double hip_room);

// The points and frames the costume rides on, from both dancers' posed joints.
Anchors costume_anchors(const Skeleton& tail,
                        const std::array<std::array<Transform, kJointCount>, 2>& world,
                        const Transform& lion_head, const std::array<Vec3, 2>& grips);

// The lion-head prop for the head dancer's trunk, `beats` into the shot.
Transform lion_head(const Skeleton& head, const KeyPosture& k, double beats, double exaggeration);
// The head dancer's hands on the lion head's handles.
void head_arm_targets(const Skeleton& head, const KeyPosture& k, const Transform& prop, Targets& t);

}  // namespace liondance::anim::posture
