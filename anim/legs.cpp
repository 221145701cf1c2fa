// The legs by two-bone IK: the knee's direction, the twist and roll guards, the heel raise
// (docs/anim.md, "Inverse kinematics").

#include <algorithm>
#include <cmath>
#include <optional>

#include "anim/ik.h"
#include "anim/posture.h"

namespace liondance::anim::posture {

namespace {

constexpr double kHeelStart = 32.0 * kDegree;  // dorsiflexion where the heel starts to rise
constexpr double kHeelRamp = 10.0 * kDegree;
constexpr double kHeelMax = 75.0 * kDegree;   // on the toes at most (toe extension 70-80)
constexpr double kKneeOpen = 50.0 * kDegree;  // knee direction at most this far from the toes
constexpr double kKneeShare = 0.4;  // share of the shank's sideways lean taken by the knee
constexpr double kAbductionMargin = 4.0 * kDegree;  // the guards act this near the limits
constexpr double kAbductionHeel = 30.0 * kDegree;   // heel raise by which a planted hip is guarded
constexpr double kPlantedMargin = 1.0 * kDegree;    // and how near its limit it is guarded anyway
constexpr double kRollMargin = 2.0 * kDegree;       // the roll guard's turn keeps the twists inside
// The roll guard fades out from 45 to 60 degrees of roll: near 90 the y-x-z angles are singular.
constexpr double kRollGuardTo = 60.0 * kDegree;
constexpr double kRollGuardFade = 15.0 * kDegree;

}  // namespace

double soft_limit(double x, DofRange r, double* slope) {
  const double mid = 0.5 * (r.min + r.max), half = 0.45 * (r.max - r.min);
  if (slope) *slope = 1.0;
  if (!(half > 0.0)) {
    if (slope) *slope = 0.0;
    return mid;
  }
  const double m = 0.2 * half, edge = half - m;
  const double y = x - mid, a = std::fabs(y);
  if (a <= edge) return x;
  const double z = (a - edge) / m;
  if (slope) *slope = 1.0 / ((1.0 + z) * (1.0 + z));
  return mid + (y > 0.0 ? 1.0 : -1.0) * (edge + m * z / (1.0 + z));
}

double soft_cap(double x, double cap) {
  if (!(cap > 0.0)) return 0.0;
  const double edge = 0.8 * cap, m = 0.2 * cap;
  if (x <= edge) return x;
  const double z = (x - edge) / m;
  return edge + m * z / (1.0 + z);
}

// Knee direction: the knee goes where the shank stays in the foot's own vertical plane (no
// sideways lean of the shank over the foot, so the ankle need not roll) for a share
// kKneeShare of the way from "over the toes": in a wide horse stance the knees open out over
// the feet. Solved on the circle of possible knees around the hip-ankle axis, phi measured
// from the toes' direction, kept within +-kKneeOpen by a soft limit and faded back to "over
// the toes" as the leg straightens (where the circle shrinks to a point).
Vec3 knee_pole(Vec3 hip, Vec3 ankle, double a, double b, double yaw) {
  const Vec3 forward = heading(yaw), lateral{-forward.y, forward.x, 0.0};
  const Vec3 axis = normalize(ankle - hip, {0.0, 0.0, -1.0});
  const Vec3 u = normalize(reject(forward, axis), forward);
  const double d = std::clamp(distance(hip, ankle), std::fabs(a - b) + 1e-9, a + b);
  const double x = (a * a - b * b + d * d) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, a * a - x * x));
  const double fade = smooth5((h - 0.02) / 0.08);
  if (fade == 0.0) return u;
  const Vec3 w = cross(axis, u);
  // dot(ankle - (middle + h (cos phi u + sin phi w)), lateral) = 0
  const Vec3 middle = hip + x * axis;
  const double c0 = dot(ankle - middle, lateral);
  const double cu = h * dot(u, lateral), cw = h * dot(w, lateral);
  const double r = std::hypot(cu, cw);
  double phi = 0.0;
  if (r > 1e-9) {
    const double psi = det_atan2(cw, cu);
    const double delta = det_acos(soft_limit(c0 / r, {-1.0, 1.0}));
    // Of the two solutions psi +- delta, psi + delta is the one near the toes: w points to the
    // leg's outside, so psi is near -90 degrees and delta near 90 (one branch: no flips).
    phi = wrap_near(psi + delta, 0.0);
  }
  phi = fade * soft_limit(kKneeShare * phi, {-kKneeOpen, kKneeOpen});
  return det_cos(phi) * u + det_sin(phi) * w;
}

int pose_dancer(const Skeleton& s, const KeyPosture& k, const Targets& t, Pose& pose,
                std::array<Transform, kJointCount>& world, std::array<double, 2>& heel) {
  // Trunk
  pose = Pose{};
  pose.root = k.pelvis;
  pose.rotation[kPelvis] = pelvis_rotation(k);
  pose.rotation[kChest] = from_euler_yxz(k.chest_pitch, k.chest_roll, 0.0);
  pose.rotation[kHead] = from_euler_yxz(k.head_pitch, 0.0, 0.0);
  world = forward_kinematics(s, pose);
  int unreached = 0;

  // Legs: hip -> ankle over the sole target; the knee towards the toes. When the ankle would
  // bend up (dorsiflex) past kHeelStart, the heel rises: the foot pivots about its toe edge,
  // which stays where it is, by a C1 ramp of the excess (docs/anim.md, "Heel raise").
  for (int side = 0; side < 2; ++side) {
    const int hip = side == 0 ? kLHip : kRHip;
    const double yaw = t.foot_yaw[side];
    const Vec3 toe = t.sole[side] + (0.5 * s.foot_length()) * heading(yaw);
    const Vec3 ankle_from_toe{-(0.5 * s.foot_length() + s.sole_centre_offset().x), 0.0,
                              -s.sole_centre_offset().z};
    // Twist guard: the knee turns about the hip-ankle axis by the hip twist's excess over its
    // soft limit (soft_limit: 90% of the range) minus the ankle twist's (turning the knee by
    // +x twists the hip by about +x and the ankle by -x), three fixed rounds.
    const DofRange twist = joint_limits(hip).range[2];
    const DofRange foot_twist = joint_limits(hip + 2).range[2];
    const DofRange abduction = joint_limits(hip).range[1];
    const DofRange foot_roll = joint_limits(hip + 2).range[1];
    const Quat pelvis_inv = conjugate(world[kPelvis].rotation);
    auto solve = [&](double raise) {
      const Vec3 root = world[hip].translation;
      const Vec3 ankle = toe + rotate(rot_z(yaw) * rot_y(raise), ankle_from_toe);
      Vec3 pole = knee_pole(root, ankle, s.thigh(), s.shank(), yaw);
      TwoBoneSolution leg = solve_two_bone(root, ankle, s.thigh(), s.shank(), pole, 1.0);
      const Vec3 up = normalize(root - ankle, {0.0, 0.0, 1.0});
      const Quat foot = rot_z(yaw) * rot_y(raise);
      for (int round = 0; round < 3; ++round) {
        const Vec3 e = euler_yxz(pelvis_inv * leg.upper);
        const double c = e.z;
        const Vec3 ea = euler_yxz(conjugate(leg.lower) * foot);  // the ankle: roll y, twist z
        const double ca = ea.z;
        // A Newton step on the sum of both excesses: a full step for each overshot where both
        // were past their soft limits (docs/anim.md, "Knee direction").
        double c_slope = 1.0, ca_slope = 1.0;
        const double c_soft = soft_limit(c, twist, &c_slope);
        const double ca_soft = soft_limit(ca, foot_twist, &ca_slope);
        const double gain = (1.0 - c_slope) + (1.0 - ca_slope);
        double turn = (c_soft - c + ca - ca_soft) / smooth_max(gain, 1.0, 0.25);
        // Abduction guard, for a swinging leg (faded in with relax): the turn that takes the
        // hip's abduction back towards its soft limit, from its rate of change with the turn
        // (a finite difference; regularised where the turn barely changes it).
        // A planted leg gets it too as its heel rises (the hip guard sees the flat foot only).
        // (And, within kPlantedMargin of its range, a planted leg's with its heel down.)
        const double b_weight =
            t.relax[side] + (1.0 - t.relax[side]) * smooth5(raise / kAbductionHeel);
        const double b_excess =
            b_weight *
                soft_excess(e.y,
                            {abduction.min + kAbductionMargin, abduction.max - kAbductionMargin},
                            kAbductionMargin) +
            (1.0 - b_weight) *
                soft_excess(e.y, {abduction.min + kPlantedMargin, abduction.max - kPlantedMargin},
                            kPlantedMargin);
        // The leg with the knee turned by kSwivelProbe, for the guards' rates (solved once).
        std::optional<TwoBoneSolution> probe;
        auto probed = [&]() -> const TwoBoneSolution& {
          if (!probe)
            probe = solve_two_bone(root, ankle, s.thigh(), s.shank(),
                                   rotate(axis_angle(up, kSwivelProbe), pole), 1.0);
          return *probe;
        };
        if (b_excess != 0.0) {
          const double slope = (euler_yxz(pelvis_inv * probed().upper).y - e.y) / kSwivelProbe;
          turn -= std::clamp(b_excess * slope / (slope * slope + 0.05), -0.5, 0.5);
        }
        // Roll guard, for a planted leg (faded out with relax): likewise the turn that takes the
        // ankle's inversion or eversion back towards its soft limit. The knee's swivel tilts the
        // shank across the foot, so a pelvis leaning across a planted foot rolls the ankle less,
        // but it twists the hip and the ankle: the turn only spends the room both twists have
        // inside their ranges (less kRollMargin, by soft_cap), so it never trades a roll past
        // its range for a twist past its.
        const double r_excess =
            (1.0 - t.relax[side]) * smooth5((kRollGuardTo - std::fabs(ea.y)) / kRollGuardFade) *
            soft_excess(ea.y, {foot_roll.min + kAbductionMargin, foot_roll.max - kAbductionMargin},
                        kAbductionMargin);
        if (r_excess != 0.0) {
          const Vec3 eap = euler_yxz(conjugate(probed().lower) * foot);
          const double slope = (eap.y - ea.y) / kSwivelProbe;
          const double wanted = -std::clamp(r_excess * slope / (slope * slope + 0.05), -0.5, 0.5);
          // Turning by +x moves the hip's twist by about +x and the ankle's by -x.
          const double room_down =
              std::min(c - (twist.min + kRollMargin), (foot_twist.max - kRollMargin) - ca);
          const double room_up =
              std::min((twist.max - kRollMargin) - c, ca - (foot_twist.min + kRollMargin));
          turn += wanted >= 0.0 ? soft_cap(wanted, room_up) : -soft_cap(-wanted, room_down);
        }
        if (turn == 0.0) break;
        pole = rotate(axis_angle(up, turn), pole);
        leg = solve_two_bone(root, ankle, s.thigh(), s.shank(), pole, 1.0);
      }
      return leg;
    };
    // Three fixed-point rounds: raising the heel brings the ankle nearer the hip, which bends
    // the knee and the ankle again.
    TwoBoneSolution leg = solve(0.0);
    double raise = 0.0;
    for (int round = 0; round < 3; ++round) {
      const double flat_flex = euler_yxz(conjugate(leg.lower) * rot_z(yaw)).x;
      const double excess = -flat_flex - kHeelStart;
      raise = excess <= 0.0        ? 0.0
              : excess < kHeelRamp ? excess * excess / (2.0 * kHeelRamp)
                                   : excess - 0.5 * kHeelRamp;
      // On the toes at most: a soft limit keeps the raise under 0.9 kHeelMax.
      raise = soft_limit(raise, {-kHeelMax, kHeelMax});
      if (raise == 0.0) break;
      leg = solve(raise);
    }
    heel[side] = raise;
    if (!leg.reached) ++unreached;
    pose.rotation[hip] = conjugate(world[kPelvis].rotation) * leg.upper;
    pose.rotation[hip + 1] = conjugate(leg.upper) * leg.lower;
    const Quat foot = rot_z(yaw) * rot_y(raise);
    Quat ankle = conjugate(leg.lower) * foot;
    if (t.relax[side] > 0.0) {
      // Swinging: the foot may leave level where the ankle would pass its limits.
      const Vec3 e = euler_yxz(ankle);
      const JointLimits& lim = joint_limits(hip + 2);
      const Quat limited =
          from_euler_yxz(soft_limit(e.x, lim.range[0]), soft_limit(e.y, lim.range[1]),
                         soft_limit(e.z, lim.range[2]));
      ankle = slerp(ankle, limited, t.relax[side]);
    }
    pose.rotation[hip + 2] = ankle;
  }
  // Arms: shoulder -> wrist, the elbow towards the pole.
  if (t.arms) {
    for (int side = 0; side < 2; ++side) {
      const int shoulder = side == 0 ? kLShoulder : kRShoulder;
      const TwoBoneSolution arm =
          solve_two_bone(world[shoulder].translation, t.hand[side], s.upper_arm(), s.forearm(),
                         t.elbow_pole[side], -1.0);
      if (!arm.reached) ++unreached;
      pose.rotation[shoulder] = conjugate(world[kChest].rotation) * arm.upper;
      pose.rotation[shoulder + 1] = conjugate(arm.upper) * arm.lower;
    }
  }
  world = forward_kinematics(s, pose);
  return unreached;
}

}  // namespace liondance::anim::posture
