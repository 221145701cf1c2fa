// Footsteps to motion: plants and swings from the plan, key postures per configuration (pelvis
// first, trunk from the stance, limbs by IK), and pose_at(t) blending them.

#include "anim/performance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "anim/body.h"
#include "anim/ik.h"

namespace liondance::anim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Posture constants (docs/anim.md, "Posture rules").
constexpr double kTurnOut = 15.0 * kDegree;  // toes turned out, each foot
constexpr double kHighSide = 0.25;  // pelvis shift towards the higher foot, per metre of gap
constexpr double kHighSideMax = 0.10;
constexpr double kRollShare = 0.8;  // pelvis roll: this share of the feet's sideways slope
constexpr double kRollMax = 25.0 * kDegree;
constexpr double kExtensionBase = 0.92;    // hip-ankle distance / leg length, feet together
constexpr double kExtensionEx = 0.02;      // less, per unit exaggeration
constexpr double kExtensionSpread = 0.06;  // less at full spread, per unit exaggeration
constexpr double kExtensionMax = 0.96;     // the lower leg when the feet differ in height
constexpr double kTrailFrom = 0.10;        // hip ahead of the ankle where a leg counts as trailing
constexpr double kTrailSpan = 0.25;
constexpr double kSpreadLow = 0.40;  // spread normalisation, metres
constexpr double kSpreadHigh = 1.00;
constexpr double kDip = 0.03;   // pelvis dip during a step, metres per exaggeration
constexpr double kSway = 0.03;  // pelvis shift onto the support foot, per exaggeration
constexpr double kSwayRoll = 3.0 * kDegree;
constexpr double kStepPitch = 3.0 * kDegree;
constexpr double kLiftExtra = 0.04;   // extra swing lift per unit exaggeration, metres
constexpr double kOwnLift = 0.06;     // lift above its own two plates when nothing is between
constexpr double kPelvisLate = 0.65;  // a step's pelvis height change takes this share of it
constexpr double kNod = 4.0 * kDegree;
constexpr double kHeelStart = 32.0 * kDegree;  // dorsiflexion where the heel starts to rise
constexpr double kHeelRamp = 10.0 * kDegree;
constexpr double kHeelMax = 75.0 * kDegree;
constexpr double kKneeOpen = 50.0 * kDegree;  // knee direction at most this far from the toes
constexpr double kKneeShare = 0.4;  // share of the shank's sideways lean taken by the knee
constexpr double kHeelComfort = 20.0 * kDegree;  // search: heel raises above this cost
// Per dancer, what (heel raise - kHeelComfort)^2 costs in the key search. The tail dancer's
// back heel rises as it leans forward to the waist (a bow stance), so its raise costs a tenth:
// the hands then stay on the waist in half as many off samples (docs/anim.md, Search). The head
// dancer keeps the full weight: with a tenth its keys let a leg overstretch mid-step, and the
// per-frame pelvis constraint then dropped its pelvis 0.3 m in 60 ms (grid seed 5).
constexpr std::array<double, 2> kHeelWeight{1e3, 1e2};
// The lion head in the head dancer's chest frame, and its handles in the lion head's frame
// (for a 1.75 m dancer; scaled with height).
constexpr Vec3 kLionHeadAnchor{0.38, 0.0, 0.52};
constexpr Vec3 kHandle{-0.08, 0.15, -0.16};
// Tail dancer's reach is kept inside [0, kGripMax] of its arm's length (soft limit from
// kGripSoft).
constexpr double kGripSoft = 0.88;
constexpr double kGripMax = 0.98;
// The grips: the back of the head dancer's belt, 41 degrees either side of the spine (direction
// (-0.75, +-0.66) round the waist), 0.12 above the hip joints (the waist capsule spans 0-0.21;
// much higher, the chest's capsule would push the hands off). Nearer the tail dancer than the
// flanks by about 0.1 m, and level with its hands when it bends forward: measured on the
// generated layouts, the hands are off the waist in about half as many samples as with grips on
// the flanks at hip height (docs/anim.md, "Posture rules", Arms).
constexpr double kGripHeight = 0.12;  // above the head dancer's pelvis joint, in its frame
constexpr double kGripBack = 0.75;
constexpr double kHandClear = 0.004;       // hand targets kept this far clear of the other body
constexpr double kClearanceSearch = 0.04;  // tail posture search: body distance kept
constexpr int kSearchPasses = 2;
// A key whose best candidate leaves the tail dancer's hands this far short of the waist (at
// any moment scored) tries a wider grid of candidates.
constexpr double kWideSearchGap = 0.001;
// The rate at which the searches check a performance (the key search's check, the foot yaws'
// refinement): the quality report's and the rehearsal's. At 48 Hz an ankle 0.005 degrees past
// its range in one 96 Hz sample went unseen (random seed 2, paper's cost).
constexpr double kCheckRate = 96.0;
// The least spacing (share of a step) between two moments the key search's check adds.
constexpr double kKeyCheckSpacing = 0.05;

Vec3 flat(Vec3 v) {
  return {v.x, v.y, 0.0};
}
Vec3 heading(double yaw) {
  return {det_cos(yaw), det_sin(yaw), 0.0};
}
double wrap_near(double a, double reference) {
  while (a - reference > kPi)
    a -= 2.0 * kPi;
  while (a - reference < -kPi)
    a += 2.0 * kPi;
  return a;
}
double turn_out(int leg) {
  return leg % 2 == 0 ? kTurnOut : -kTurnOut;
}
Vec3 ankle_for(const Skeleton& s, Vec3 sole, double yaw) {
  return sole - rotate(rot_z(yaw), s.sole_centre_offset());
}
Quat pelvis_rotation(const KeyPosture& k) {
  return rot_z(k.yaw) * rot_y(k.pelvis_pitch) * rot_x(k.pelvis_roll);
}
KeyPosture mix(const KeyPosture& a, const KeyPosture& b, double s) {
  KeyPosture k;
  k.pelvis = lerp(a.pelvis, b.pelvis, s);
  auto m = [s](double x, double y) { return x + s * (y - x); };
  k.yaw = m(a.yaw, b.yaw);
  k.pelvis_pitch = m(a.pelvis_pitch, b.pelvis_pitch);
  k.pelvis_roll = m(a.pelvis_roll, b.pelvis_roll);
  k.chest_pitch = m(a.chest_pitch, b.chest_pitch);
  k.chest_roll = m(a.chest_roll, b.chest_roll);
  k.head_pitch = m(a.head_pitch, b.head_pitch);
  k.stance = s < 0.5 ? a.stance : b.stance;
  return k;
}

struct Targets {
  std::array<Vec3, 2> sole;  // left, right
  std::array<double, 2> foot_yaw{};
  std::array<double, 2> relax{};
  bool arms = false;
  std::array<Vec3, 2> hand;
  std::array<Vec3, 2> elbow_pole;
};

constexpr double kRelaxSpan = 0.22;    // swing phase over which the free foot's ankle relaxes
constexpr double kTravelBegin = 0.05;  // swing phase where horizontal travel starts
constexpr double kTravelSpan = 0.9;
constexpr double kRiseMin = 0.12;  // fastest rise / fall, as a fraction of the swing

// u with smooth5(u) = y, y in [0, 1] (bisection: smooth5 is increasing).
double smooth5_inverse(double y) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (smooth5(mid) < y ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

constexpr double kSwivelProbe = 1e-3;               // radians, for the guards' rates
constexpr double kAbductionMargin = 4.0 * kDegree;  // the guards act this near the limits
// The roll guard's turn keeps the hip's and the ankle's twists this far inside their ranges,
constexpr double kRollMargin = 2.0 * kDegree;
// and acts on rolls up to 45 degrees, fading out by 60: near 90 degrees the Euler angles
// (y-x-z) are singular, and legs folded that far (a flat foot's first solve, before the heel
// rises) gave it meaningless rates.
constexpr double kRollGuardTo = 60.0 * kDegree;
constexpr double kRollGuardFade = 15.0 * kDegree;

// x kept inside the middle 90% of [r.min, r.max]: unchanged up to 80% of that half-width,
// then approaching its edge asymptotically (C1). A locked range [m, m] gives m. With `slope`,
// also d soft_limit / dx there: 1 inside, falling towards 0 far outside (continuous).
double soft_limit(double x, DofRange r, double* slope = nullptr) {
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

// C1 smooth minimum / maximum: equal to min / max when a and b differ by more than w, a
// quadratic blend (never above the min, never below the max) within w.
double smooth_min(double a, double b, double w) {
  const double g = w - std::fabs(a - b);
  return g <= 0.0 ? std::min(a, b) : std::min(a, b) - g * g / (4.0 * w);
}
double smooth_max(double a, double b, double w) {
  return -smooth_min(-a, -b, w);
}
// x >= 0 kept below cap: unchanged up to 0.8 cap, then approaching cap asymptotically (C1 in x,
// and 0 at 0 whatever the cap; 0 for a cap <= 0).
double soft_cap(double x, double cap) {
  if (!(cap > 0.0)) return 0.0;
  const double edge = 0.8 * cap, m = 0.2 * cap;
  if (x <= edge) return x;
  const double z = (x - edge) / m;
  return edge + m * z / (1.0 + z);
}
// How far x lies beyond [inside.min, inside.max] (negative below), C1 over width w: 0 inside.
double soft_excess(double x, DofRange inside, double w) {
  return smooth_max(x - inside.max, 0.0, w) - smooth_max(inside.min - x, 0.0, w);
}

// Pelvis constraint, per frame (a pure function of the blended trunk and the foot targets;
// docs/anim.md, "Pelvis constraint"): every leg's hip-ankle distance inside [n_k, kLegFar] x
// leg length L, by moving the pelvis up or down. For leg k with hip offset o_k (in the world,
// from the pelvis rotation), flat-foot ankle target A_k, horizontal hip-ankle distance r_k and
// swing relax rho_k (0 when planted) and its swing's drop d_k (Swing::drop):
//   z_far_k  = A_k.z - o_k.z + sqrt((kLegFar L)^2 - r_k^2)
//   z_near_k = smax(A_k.z - o_k.z + sqrt((n_k L)^2 - r_k^2), A_k.z - o_k.z + d_k rho_k L)
//   n_k = kLegNear + (kLegNearSwing - kLegNear) rho_k      (0 under a root when r_k is larger)
//   z = smin(smax(z, smax_k z_near_k), smin_k z_far_k)   (C1 smooth min / max, width kLegSoft)
// so reach wins over the bent leg's comfort where both cannot hold. A hip horizontally beyond
// kLegFar L - 5 cm of its ankle first moves the pelvis towards that ankle; where the bounds
// conflict the pelvis moves horizontally away from the near-bound ankle (two rounds).
constexpr double kLegFar = 0.97;
constexpr double kLegNear = 0.52;
// A swinging leg, blended in by the swing's relax. With 0.68 (and drops of 0.5 on every swing)
// the stepping tail dancer's pelvis stood up to 9 cm above its key mid-step, pulling its hands
// off the waist (docs/anim.md, "Pelvis constraint").
constexpr double kLegNearSwing = 0.60;
// A swinging foot at least this x L under its hip; more on a step down or over another pile,
// where the foot stays high while the pelvis sinks: with kSwingDrop there, the hip folded to
// 120 degrees and twisted 11 degrees past its range (random seed 1, paper's cost).
constexpr double kSwingDrop = 0.40;
constexpr double kSwingDropHigh = 0.50;
constexpr double kStepDown = 0.10;  // metres down that make a step a step down
constexpr double kLegSoft = 0.03;   // metres
// Where the bounds conflict, the pelvis moves horizontally by this share of the conflict per
// round; reach wins the rest. The whole conflict threw a pelvis up to 0.3 m sideways in one
// step (a pop of up to 119,000 m/s^3) and pulled the waist out of the tail dancer's hands;
// 0.25 keeps the hands on the waist in every rehearsed plan of seeds 1-12 (docs/anim.md,
// "Pelvis constraint").
constexpr double kConflictShare = 0.25;
// Returns the height the pelvis may still sink to (a crouch): min(z_near, z_far - w) - w, so that
// smax(z, it) = z where the constraint left the pelvis.
double constrain_pelvis(const Skeleton& s, KeyPosture& k, const std::array<Vec3, 2>& sole,
                        const std::array<double, 2>& yaw, const std::array<double, 2>& relax,
                        const std::array<double, 2>& drop) {
  const Quat rp = pelvis_rotation(k);
  const double far = kLegFar * s.leg();
  std::array<Vec3, 2> ankle, hip;
  for (int side = 0; side < 2; ++side) {
    ankle[side] = ankle_for(s, sole[side], yaw[side]);
    hip[side] = rotate(rp, s.offsets[side == 0 ? kLHip : kRHip]);
    // Horizontally too far: pull the pelvis towards the ankle (C1: a smooth max of 0).
    const Vec3 dxy = flat(ankle[side] - (k.pelvis + hip[side]));
    const double r = length(dxy), limit = far - 0.05;
    const double excess = smooth_max(r - limit, 0.0, kLegSoft);
    if (excess > 0.0 && r > 1e-9) k.pelvis += (excess / r) * dxy;
  }
  // Where the bounds conflict (a high free foot over a low support foot), the pelvis moves
  // horizontally away from the nearer-bound ankle, towards the other, by kConflictShare of the
  // conflict: two fixed rounds.
  double z_far = kInf, z_near = -kInf;
  for (int round = 0; round < 3; ++round) {
    std::array<double, 2> zf{}, zn{};
    for (int side = 0; side < 2; ++side) {
      const double r = horizontal_distance(k.pelvis + hip[side], ankle[side]);
      const double base = ankle[side].z - hip[side].z;
      zf[side] = base + std::sqrt(std::max(far * far - r * r, 0.0));
      const double near = (kLegNear + (kLegNearSwing - kLegNear) * relax[side]) * s.leg();
      zn[side] = smooth_max(base + std::sqrt(std::max(near * near - r * r, 0.0)),
                            base + drop[side] * relax[side] * s.leg(), kLegSoft);
    }
    z_far = smooth_min(zf[0], zf[1], kLegSoft);
    z_near = smooth_max(zn[0], zn[1], kLegSoft);
    if (round == 2) break;
    for (int side = 0; side < 2; ++side) {
      const double conflict = smooth_max(zn[side] - z_far, 0.0, kLegSoft);
      if (conflict > 0.0)
        k.pelvis += kConflictShare * conflict *
                    normalize(flat(ankle[1 - side] - ankle[side]), {0.0, 0.0, 0.0});
    }
  }
  k.pelvis.z = smooth_min(smooth_max(k.pelvis.z, z_near, kLegSoft), z_far, kLegSoft);
  return std::min(z_near, z_far - kLegSoft) - kLegSoft;
}
// The world transform of the chest for a trunk posture (no limbs needed).
Transform chest_world(const Skeleton& s, const KeyPosture& k) {
  const Transform pelvis{k.pelvis, pelvis_rotation(k)};
  return pelvis * Transform{s.offsets[kChest], from_euler_yxz(k.chest_pitch, k.chest_roll, 0.0)};
}

// Poses one dancer: trunk from the key, legs and arms by two-bone IK. Returns the number of
// limbs whose target was out of reach.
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
        // A Newton step on the sum of both excesses: where the hip and the ankle are both past
        // their soft limits each gains on the turn, and a full step for each overshot (the
        // rounds then swung the knee by +118, -67, +34 degrees, a knee flip between samples).
        double c_slope = 1.0, ca_slope = 1.0;
        const double c_soft = soft_limit(c, twist, &c_slope);
        const double ca_soft = soft_limit(ca, foot_twist, &ca_slope);
        const double gain = (1.0 - c_slope) + (1.0 - ca_slope);
        double turn = (c_soft - c + ca - ca_soft) / smooth_max(gain, 1.0, 0.25);
        // Abduction guard, for a swinging leg (faded in with relax): the turn that takes the
        // hip's abduction back towards its soft limit, from its rate of change with the turn
        // (a finite difference; regularised where the turn barely changes it).
        const double b_excess =
            t.relax[side] *
            soft_excess(e.y, {abduction.min + kAbductionMargin, abduction.max - kAbductionMargin},
                        kAbductionMargin);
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

// Grip points on the head dancer's waist, for its pelvis transform.
std::array<Vec3, 2> grip_points(const Skeleton& head, const Skeleton& tail,
                                const Transform& head_pelvis) {
  // Far enough out that clear_of leaves a hand on its grip alone (its push is 0 from 2
  // kHandClear beyond the contact).
  const double g = waist_radius(head) + hand_radius(tail) + 2.0 * kHandClear;
  const double side = std::sqrt(1.0 - kGripBack * kGripBack);
  std::array<Vec3, 2> out;
  for (int k = 0; k < 2; ++k)
    out[k] = head_pelvis.apply(
        {-kGripBack * g, (k == 0 ? 1.0 : -1.0) * side * g, kGripHeight * head.scale()});
  return out;
}

// Keeps a hand target inside the arm's reach with a soft (C1) limit.
void soft_reach(Vec3 shoulder, double reach, Vec3& target) {
  const Vec3 d = target - shoulder;
  const double r = length(d);
  const double r0 = kGripSoft * reach, w = (kGripMax - kGripSoft) * reach;
  if (r <= r0) return;
  const double x = (r - r0) / w;
  const double r1 = r0 + w * x / (1.0 + x);
  target = shoulder + (r1 / r) * d;
}

// Tail trunk, per frame (docs/anim.md, "Tail posture"): the tail dancer bends forward beyond its
// key's bend where its hands would not reach the grips (how low it sits is the key search's).
//  1. Bend: the extra bend e is shared like the key's (kTailPelvisShare at the hips, the rest in
//     the chest; the head looks up by kTailHeadShare of it). With R(e) = max_side |S_side(e) -
//     G_side| (shoulder to grip) and want = kGripFit x arm: e_m = argmin R on [-bend, kBendMax -
//     bend] (golden section, 40 fixed rounds); e* = the smallest root of R(e) = want in [-bend,
//     e_m] (bisection, 40 rounds) when R(e_m) <= want, else e_m; e = smin(smax(e*, 0),
//     kBendMax - bend) (C1, width kBendSoft).
constexpr double kGripFit = 0.85;
constexpr double kTailPelvisShare = 0.35;
constexpr double kTailHeadShare = -0.55;
constexpr double kBendMax = 90.0 * kDegree;  // trunk pitch, pelvis + chest
constexpr double kBendSoft = 4.0 * kDegree;
constexpr double kArmFlexMax = 150.0 * kDegree;
// Golden section and bisection rounds: resolution ~1e-7 degrees, so that the bend is smooth in t
// to well below what a velocity check at a 1e-5 s step sees (C1 motion).
constexpr int kFitRounds = 40;
constexpr int kFitSteps = 16;  // downhill steps over the bend's range
//  0. Aim (first): the chest bends sideways so that the shoulders' midpoint S takes kAimShare of
//     the grips' midpoint G's sideways offset beyond kAimFrom: with y the component across the
//     heading, d = y_G - y_S, h = |chest -> S| and the aim y* = y_S + kAimShare (smax(d -
//     kAimFrom, 0) - smax(-d - kAimFrom, 0)) (width kAimSoft), sin(roll) -= (y* - y_S) / h (S
//     moves by -h sin(roll) for any bend), kept inside +-0.9 by soft_limit, two fixed rounds. A
//     partner off to one side is reached with the shoulders, not by one arm across the body
//     (docs/anim.md, "Tail posture").
constexpr double kAimShare = 0.8;
constexpr double kAimFrom = 0.10;  // metres of sideways offset left to the arms
constexpr double kAimSoft = 0.03;
void aim_tail_chest(const Skeleton& tail, KeyPosture& k, const std::array<Vec3, 2>& grips) {
  const Vec3 left = rotate(rot_z(k.yaw), {0.0, 1.0, 0.0});
  const Vec3 mid_offset = 0.5 * (tail.offsets[kLShoulder] + tail.offsets[kRShoulder]);
  const double h = length(mid_offset);
  auto y_s = [&] { return dot(chest_world(tail, k).apply(mid_offset), left); };
  const double y0 = y_s();
  const double off = dot(0.5 * (grips[0] + grips[1]), left) - y0;
  const double want = y0 + kAimShare * soft_excess(off, {-kAimFrom, kAimFrom}, kAimSoft);
  for (int round = 0; round < 2; ++round)
    k.chest_roll = det_asin(soft_limit(det_sin(k.chest_roll) - (want - y_s()) / h, {-1.0, 1.0}));
}
void fit_tail_trunk(const Skeleton& tail, KeyPosture& k, const std::array<Vec3, 2>& grips) {
  aim_tail_chest(tail, k, grips);
  const double bend = k.pelvis_pitch + k.chest_pitch;
  auto bent = [&](double e) {
    KeyPosture q = k;
    q.pelvis_pitch += kTailPelvisShare * e;
    q.chest_pitch += (1.0 - kTailPelvisShare) * e;
    q.head_pitch += kTailHeadShare * e;
    return q;
  };
  // Reach, plus a penalty where the arm would have to point up past the head along the bent
  // trunk (shoulder flexion phi = atan2(x, -z) of the shoulder-grip direction in the chest
  // frame beyond kArmFlexMax).
  auto reach = [&](double e) {
    const KeyPosture q = bent(e);
    const Transform chest = chest_world(tail, q);
    double r = 0.0;
    for (int side = 0; side < 2; ++side) {
      const Vec3 sh = chest.apply(tail.offsets[side == 0 ? kLShoulder : kRShoulder]);
      const Vec3 v = rotate(conjugate(chest.rotation), grips[side] - sh);
      const double phi = det_atan2(v.x, -v.z);
      r = std::max(r, length(v) + tail.arm() * std::max(0.0, std::fabs(phi) - kArmFlexMax));
    }
    return r;
  };
  const double want = kGripFit * tail.arm();
  const double e_lo = -bend, e_hi = kBendMax - bend;
  // Reached already kBendSoft before the key's bend: then e* <= -kBendSoft and e = 0 exactly.
  if (reach(-kBendSoft) <= want) return;
  // The minimum of the basin the key's bend lies in: downhill from e = 0 in steps of h, then a
  // golden section over the last two steps. R can have a second basin (a deep bend, past the
  // shoulder flexion penalty); a search over the whole range would jump between the two from
  // one frame to the next (a pop of up to 40 degrees in the trunk).
  const double h = (e_hi - e_lo) / kFitSteps;
  double x = 0.0, fx = reach(0.0);
  for (const double dir : {1.0, -1.0}) {
    bool moved = false;
    for (double next = std::clamp(x + dir * h, e_lo, e_hi); next != x;
         next = std::clamp(x + dir * h, e_lo, e_hi)) {
      const double f_next = reach(next);
      if (f_next >= fx) break;
      x = next, fx = f_next, moved = true;
    }
    if (moved) break;
  }
  double a = std::max(e_lo, x - h), b = std::min(e_hi, x + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = reach(x1), f2 = reach(x2);
  for (int i = 0; i < kFitRounds; ++i) {
    if (f1 <= f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = reach(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = reach(x2);
    }
  }
  double e = 0.5 * (a + b);
  if (const double f_e = reach(e); f_e <= want) {
    // The least bend of this basin that reaches: up from the last step (left of e) where R is
    // still over want, then bisection.
    double lo = e, hi = e, f_lo = f_e;
    while (lo > e_lo && f_lo <= want)
      hi = lo, lo = std::max(e_lo, lo - h), f_lo = reach(lo);
    if (f_lo <= want) {
      e = lo;
    } else {
      for (int i = 0; i < kFitRounds; ++i) {
        const double mid = 0.5 * (lo + hi);
        (reach(mid) > want ? lo : hi) = mid;
      }
      e = hi;
    }
  }
  e = smooth_min(smooth_max(e, 0.0, kBendSoft), e_hi, kBendSoft);
  k = bent(e);
}

// Hip guard, per frame: with each leg solved for its flat-foot ankle, the hip's flexion f_k = -a_k
// and abduction (b_l, -b_r) of R_hip = R_pelvis^-1 R_thigh.
//  - Flexion: the thigh's world direction does not depend on the pelvis pitch (the hip joints
//    lie on the pitch axis), so the pelvis pitches back by delta = smax(max_k f_k -
//    kHipFlexComfort, 0) (C1, width kHipSoft) and the chest takes it over: the trunk keeps its
//    lean.
//  - Abduction: b_k ~ (the thigh's sideways angle) - pelvis roll, so the roll changes by
//    smax(b_l - kHipAbdComfort, 0) - smax(-b_r - kHipAbdComfort, 0) (the hip of the leg spread
//    too far rises), and the chest rolls back by the same.
constexpr double kHipFlexComfort = 105.0 * kDegree;  // the limit is 125
constexpr double kHipAbdComfort = 46.0 * kDegree;    // the limit is 60
constexpr double kHipSoft = 6.0 * kDegree;
void guard_hips(const Skeleton& s, KeyPosture& k, const std::array<Vec3, 2>& sole,
                const std::array<double, 2>& yaw) {
  const Quat rp = pelvis_rotation(k);
  double flex = -kInf;
  std::array<double, 2> abd{};
  for (int side = 0; side < 2; ++side) {
    const Vec3 hip = k.pelvis + rotate(rp, s.offsets[side == 0 ? kLHip : kRHip]);
    const Vec3 ankle = ankle_for(s, sole[side], yaw[side]);
    const Vec3 pole = knee_pole(hip, ankle, s.thigh(), s.shank(), yaw[side]);
    const TwoBoneSolution leg = solve_two_bone(hip, ankle, s.thigh(), s.shank(), pole, 1.0);
    const Vec3 e = euler_yxz(conjugate(rp) * leg.upper);
    flex = std::max(flex, -e.x);
    abd[side] = side == 0 ? e.y : -e.y;
  }
  const double delta = smooth_max(flex - kHipFlexComfort, 0.0, kHipSoft);
  k.pelvis_pitch -= delta;
  k.chest_pitch += delta;
  const double roll = smooth_max(abd[0] - kHipAbdComfort, 0.0, kHipSoft) -
                      smooth_max(abd[1] - kHipAbdComfort, 0.0, kHipSoft);
  k.pelvis_roll += roll;
  k.chest_roll -= roll;
  // The chest stays inside 90% of its ranges (soft_limit, C1).
  const JointLimits& chest = joint_limits(kChest);
  k.chest_pitch = soft_limit(k.chest_pitch, chest.range[0]);
  k.chest_roll = soft_limit(k.chest_roll, chest.range[1]);
}

// Arms of the tail dancer towards the grips; elbows down and out.
// A hand target pushed out of the head dancer's capsules: for each part with the hand's centre
// nearer its segment than need = radius + hand radius + kHandClear, the target moves out along
// the normal by smax(need - distance, 0) (C1, width kHandClear).
Vec3 clear_of(const Body& other, double hand_r, Vec3 p) {
  for (const Capsule& c : other) {
    const Vec3 ab = c.b - c.a;
    const double len2 = dot(ab, ab);
    const double u = len2 > 0.0 ? std::clamp(dot(p - c.a, ab) / len2, 0.0, 1.0) : 0.0;
    const Vec3 q = c.a + u * ab, n = p - q;
    const double dist = length(n), need = c.radius + hand_r + kHandClear;
    const double push = smooth_max(need - dist, 0.0, kHandClear);
    if (push > 0.0 && dist > 1e-9) p += (push / dist) * n;
  }
  return p;
}

// Elbow guard: where the tail's upper arm or forearm (the hand is clear_of's) comes within
// 2 kArmClear of the head dancer's capsules, the elbow turns about the shoulder-hand axis by
// the shortfall (smax(2 kArmClear - d, 0), width kArmClear) over the distance's rate of change
// with the turn (a finite difference, regularised), two fixed rounds: the arm swings round the
// waist instead of through it.
constexpr double kArmClear = 0.004;
Vec3 clear_arm(const Skeleton& tail, const Body& other, Vec3 shoulder, Vec3 hand, Vec3 pole) {
  const Vec3 axis = normalize(hand - shoulder, {0.0, 0.0, -1.0});
  auto clearance = [&](Vec3 p) {
    const TwoBoneSolution arm =
        solve_two_bone(shoulder, hand, tail.upper_arm(), tail.forearm(), p, -1.0);
    const Capsule upper{shoulder, arm.middle, upper_arm_radius(tail)};
    const Capsule fore{arm.middle, arm.end, forearm_radius(tail)};
    double d = kInf;
    for (const Capsule& c : other)
      d = std::min({d, capsule_distance(upper, c), capsule_distance(fore, c)});
    return d;
  };
  for (int round = 0; round < 2; ++round) {
    const double d = clearance(pole);
    const double shortfall = smooth_max(2.0 * kArmClear - d, 0.0, kArmClear);
    if (shortfall == 0.0) break;
    const double slope =
        (clearance(rotate(axis_angle(axis, kSwivelProbe), pole)) - d) / kSwivelProbe;
    const double turn = std::clamp(shortfall * slope / (slope * slope + 1e-4), -0.5, 0.5);
    pole = rotate(axis_angle(axis, turn), pole);
  }
  return pole;
}

// Shoulder flexion guard: the shoulder-hand direction v (chest frame) keeps its flexion f (the
// angle from hanging down, forwards over the head; beyond 180 degrees is past overhead) below
// kHandFlexMax, smin(f, kHandFlexMax, kHandFlexSoft), turning in the sagittal plane with its
// length and sideways part kept: the elbow then stays inside the shoulder's 180 degrees where
// a grip rises above a trunk that is bent far (the gap is reported).
constexpr double kHandFlexMax = 160.0 * kDegree;
constexpr double kHandFlexSoft = 10.0 * kDegree;
Vec3 flex_limited(Vec3 v) {
  double f = det_atan2(v.x, -v.z);
  if (f < -0.5 * kPi) f += 2.0 * kPi;
  const double g = smooth_min(f, kHandFlexMax, kHandFlexSoft);
  if (g == f) return v;
  const double r = std::sqrt(v.x * v.x + v.z * v.z);
  return {r * det_sin(g), v.y, -r * det_cos(g)};
}

// Arms of the tail dancer towards the grips (kept within reach and clear of the head dancer);
// elbows down and out.
void tail_arm_targets(const Skeleton& tail, const KeyPosture& k, const std::array<Vec3, 2>& grips,
                      const Body& head_body, Targets& t, double& gap) {
  const Transform chest = chest_world(tail, k);
  t.arms = true;
  gap = 0.0;
  const Vec3 left = rotate(rot_z(k.yaw), {0.0, 1.0, 0.0});
  const double hand_r = hand_radius(tail);
  for (int side = 0; side < 2; ++side) {
    const Vec3 shoulder = chest.apply(tail.offsets[side == 0 ? kLShoulder : kRShoulder]);
    t.hand[side] = grips[side];
    soft_reach(shoulder, tail.arm(), t.hand[side]);
    t.hand[side] =
        shoulder + rotate(chest.rotation,
                          flex_limited(rotate(conjugate(chest.rotation), t.hand[side] - shoulder)));
    gap = std::max(gap, length(grips[side] - t.hand[side]));
    t.hand[side] = clear_of(head_body, hand_r, t.hand[side]);
    t.elbow_pole[side] = clear_arm(tail, head_body, shoulder, t.hand[side],
                                   Vec3{0.0, 0.0, -1.0} + (side == 0 ? 0.6 : -0.6) * left);
  }
}

// The lion-head prop for the head dancer's trunk at time t.
Transform lion_head(const Skeleton& head, const KeyPosture& k, double beats, double ex) {
  const double frac = beats - std::floor(beats);
  const double nod = kNod * ex * bump3(frac < 0.5 ? frac + 0.5 : frac - 0.5);
  return chest_world(head, k) * Transform{head.scale() * kLionHeadAnchor, rot_y(nod)};
}

void head_arm_targets(const Skeleton& head, const KeyPosture& k, const Transform& prop,
                      Targets& t) {
  t.arms = true;
  const Quat chest = chest_world(head, k).rotation;
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 1.0 : -1.0;
    t.hand[side] = prop.apply(head.scale() * Vec3{kHandle.x, y * kHandle.y, kHandle.z});
    t.elbow_pole[side] = rotate(chest, {-0.2, 0.7 * y, -1.0});
  }
}

}  // namespace

const char* stance_name(Stance s) {
  switch (s) {
    case Stance::kReady:
      return "ready";
    case Stance::kHorse:
      return "horse";
    case Stance::kBowLeft:
      return "bow-left";
    case Stance::kBowRight:
      return "bow-right";
    case Stance::kEmpty:
      return "empty";
  }
  return "unknown";
}

Vec3 toe_offset(const Skeleton& s) {
  return s.sole_centre_offset() + Vec3{0.5 * s.foot_length(), 0.0, 0.0};
}

std::vector<Vec3> sole_points(const Skeleton& s, const Transform& ankle, int nx, int ny) {
  std::vector<Vec3> out;
  const Vec3 c = s.sole_centre_offset();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x = nx > 1 ? (double(i) / (nx - 1) - 0.5) * s.foot_length() : 0.0;
      const double y = ny > 1 ? (double(j) / (ny - 1) - 0.5) * s.foot_width() : 0.0;
      out.push_back(ankle.apply(c + Vec3{x, y, 0.0}));
    }
  return out;
}

Performance::Performance(planner::Piles piles, std::vector<planner::Configuration> configurations,
                         const Rhythm& rhythm, const Skeleton& head, const Skeleton& tail)
    : piles_(std::move(piles)),
      configurations_(std::move(configurations)),
      rhythm_(rhythm),
      skeletons_{head, tail} {
  validate_input();
  build_plants();
  const std::vector<double> rule_yaw = choose_foot_yaws();
  build_swings();
  build_keys();
  build_actions();
  refine_foot_yaws(rule_yaw);
}

Performance::Performance(planner::Piles piles, std::vector<planner::Configuration> configurations,
                         const Rhythm& rhythm, const PerformanceSearch& search,
                         const Skeleton& head, const Skeleton& tail)
    : piles_(std::move(piles)),
      configurations_(std::move(configurations)),
      rhythm_(rhythm),
      skeletons_{head, tail} {
  validate_input();
  build_plants();
  if (search.keys.size() != configurations_.size() || search.plant_yaws.size() != plants_.size())
    throw std::invalid_argument(
        "performance: the search is for another plan (" + std::to_string(search.keys.size()) +
        " keys, " + std::to_string(search.plant_yaws.size()) + " plants; expected " +
        std::to_string(configurations_.size()) + " and " + std::to_string(plants_.size()) + ")");
  // The state the searching constructor ends in: final yaws, swings built from them, keys, and
  // actions (whose times do not depend on the yaws).
  for (std::size_t p = 0; p < plants_.size(); ++p)
    plants_[p].yaw = search.plant_yaws[p];
  build_swings();
  keys_ = search.keys;
  build_actions();
}

PerformanceSearch Performance::search() const {
  PerformanceSearch s;
  s.keys = keys_;
  for (const Plant& p : plants_)
    s.plant_yaws.push_back(p.yaw);
  return s;
}

void Performance::validate_input() const {
  validate(rhythm_);
  if (configurations_.empty()) throw std::invalid_argument("performance: no configurations");
  if (!std::isfinite(duration()))
    throw std::invalid_argument("performance: " + std::to_string(steps()) +
                                " steps would last longer than can be timed");
  for (std::size_t i = 0; i < configurations_.size(); ++i) {
    for (int leg = 0; leg < planner::kLegCount; ++leg)
      if (configurations_[i][leg] >= piles_.size())
        throw std::invalid_argument("performance: configuration " + std::to_string(i) +
                                    " names pile " + std::to_string(configurations_[i][leg]) +
                                    " of " + std::to_string(piles_.size()));
    if (i == 0) continue;
    int moved = 0;
    for (int leg = 0; leg < planner::kLegCount; ++leg)
      moved += configurations_[i][leg] != configurations_[i - 1][leg];
    if (moved != 1)
      throw std::invalid_argument("performance: transition " + std::to_string(i - 1) + " moves " +
                                  std::to_string(moved) + " legs (one expected)");
  }
}

double Performance::step_begin(std::size_t step) const {
  return rhythm_.lead_in_seconds() + double(step) * rhythm_.step_seconds();
}

double Performance::duration() const {
  return rhythm_.shot_seconds(steps());
}

int Performance::frame_count(double fps) const {
  return anim::frame_count(duration(), fps);
}

CheckSpan Performance::check_span() const {
  // Whole beats left out: of the lead-in before its last kHeldBeatsChecked (and up to one more),
  // of the hold after its first.
  auto left_out = [](double beats) {
    return beats > kHeldBeatsChecked ? std::floor(beats - kHeldBeatsChecked) : 0.0;
  };
  const double beat = rhythm_.seconds_per_beat();
  const double before = left_out(rhythm_.lead_in_beats) * beat;
  const double after = left_out(rhythm_.hold_beats) * beat;
  return {before, duration() - (before + after)};
}

double Performance::check_rate(double rate) const {
  const double beat = rhythm_.seconds_per_beat(), checked = 60.0 / kCheckedBpm;
  return beat > checked ? rate * (checked / beat) : rate;
}

DancerPoses Performance::search_pose(double t, bool with_tail) {
  ++search_poses_;
  return evaluate(t, with_tail);
}

// Plants: where each foot stands, from when to when ----------------------------------------
void Performance::build_plants() {
  const std::size_t n = configurations_.size();
  // The lion's heading per configuration: from the tail dancer's feet to the head dancer's.
  facing_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = configurations_[i];
    auto at = [&](int leg) { return piles_[q[leg]].ground(); };
    const planner::Vec2 d = 0.5 * (at(0) + at(1)) - 0.5 * (at(2) + at(3));
    const double yaw = det_atan2(d.y, d.x);
    facing_[i] = i == 0 ? yaw : wrap_near(yaw, facing_[i - 1]);
  }
  plant_of_.assign(n, {});
  plants_.clear();
  for (int leg = 0; leg < 4; ++leg) {
    const planner::Pile& p = piles_[configurations_[0][leg]];
    plants_.push_back({leg,
                       configurations_[0][leg],
                       {p.x, p.y, p.height},
                       facing_[0] + turn_out(leg),
                       -kInf,
                       kInf});
    plant_of_[0][leg] = leg;
  }
  const double T = rhythm_.step_seconds();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    plant_of_[i + 1] = plant_of_[i];
    int leg = 0;
    while (configurations_[i + 1][leg] == configurations_[i][leg])
      ++leg;
    const double t0 = step_begin(i);
    plants_[plant_of_[i][leg]].t_lift = t0 + rhythm_.anticipation * T;
    const planner::Pile& p = piles_[configurations_[i + 1][leg]];
    plants_.push_back({leg,
                       configurations_[i + 1][leg],
                       {p.x, p.y, p.height},
                       facing_[i + 1] + turn_out(leg),
                       t0 + (1.0 - rhythm_.settle) * T,
                       kInf});
    plant_of_[i + 1][leg] = int(plants_.size() - 1);
  }
  // A planted foot points along the lion's mean heading over the configurations it stands in
  // (the whole plan is known), so a turning lion twists hips and ankles least.
  std::vector<double> sum(plants_.size(), 0.0);
  std::vector<int> count(plants_.size(), 0);
  for (std::size_t i = 0; i < n; ++i)
    for (int leg = 0; leg < 4; ++leg) {
      sum[plant_of_[i][leg]] += facing_[i];
      ++count[plant_of_[i][leg]];
    }
  for (std::size_t k = 0; k < plants_.size(); ++k)
    plants_[k].yaw = sum[k] / count[k] + turn_out(plants_[k].leg);
}

// Foot yaw: each plant's heading is chosen once, at landing, for the whole plant interval.
// Candidates: the rule's yaw (mean lion heading + turn-out) turned outwards by delta in
// kYawCandidates. Cost of a candidate: over every configuration the plant stands in, the leg
// posed at the plain rule's key (pelvis constraint applied; the other feet at their current
// yaws), sum over the hip's and ankle's DOFs of (excess beyond 80% of the half range)^2,
// + kYawPreference delta^2. The smallest cost wins (the first on ties: deterministic).
namespace {
constexpr double kYawCandidates[] = {0.0,  5.0,  -5.0, 10.0, -10.0, 15.0, -15.0, 20.0,
                                     25.0, 30.0, 35.0, 40.0, 45.0,  50.0, 55.0,  60.0};
constexpr double kYawPreference = 0.02;  // per rad^2
double range_excess(double v, DofRange r) {
  const double mid = 0.5 * (r.min + r.max), half = 0.5 * (r.max - r.min);
  const double e = std::max(0.0, std::fabs(v - mid) - 0.8 * half);
  return e * e;
}
double leg_cost(const Skeleton& s, const KeyPosture& k, int side, Vec3 sole, double yaw) {
  const Quat rp = pelvis_rotation(k);
  const int hip_joint = side == 0 ? kLHip : kRHip;
  const Vec3 hip = k.pelvis + rotate(rp, s.offsets[hip_joint]);
  const Vec3 ankle = ankle_for(s, sole, yaw);
  const Vec3 pole = knee_pole(hip, ankle, s.thigh(), s.shank(), yaw);
  const TwoBoneSolution leg = solve_two_bone(hip, ankle, s.thigh(), s.shank(), pole, 1.0);
  const Vec3 h = euler_yxz(conjugate(rp) * leg.upper);
  const Vec3 a = euler_yxz(conjugate(leg.lower) * rot_z(yaw));
  const JointLimits& hl = joint_limits(hip_joint);
  const JointLimits& al = joint_limits(hip_joint + 2);
  return range_excess(h.x, hl.range[0]) + range_excess(h.y, hl.range[1]) +
         range_excess(h.z, hl.range[2]) + range_excess(a.x, al.range[0]) +
         range_excess(a.y, al.range[1]) + range_excess(a.z, al.range[2]);
}
}  // namespace

std::vector<double> Performance::choose_foot_yaws() {
  const std::size_t n = configurations_.size();
  std::vector<double> base(plants_.size());
  for (std::size_t p = 0; p < plants_.size(); ++p)
    base[p] = plants_[p].yaw;
  for (std::size_t p = 0; p < plants_.size(); ++p) {
    const int leg = plants_[p].leg, d = dancer_of_leg(leg), side = leg % 2;
    const Skeleton& s = skeletons_[d];
    const double outward = side == 0 ? 1.0 : -1.0;
    double best = kInf, chosen = base[p];
    for (double delta_deg : kYawCandidates) {
      const double delta = delta_deg * kDegree;
      plants_[p].yaw = base[p] + outward * delta;
      double cost = kYawPreference * delta * delta;
      for (std::size_t i = 0; i < n; ++i) {
        if (plant_of_[i][leg] != int(p)) continue;
        KeyPosture k = rule_key(i, d, 40.0 * kDegree, 0.0, 0.0);
        std::array<Vec3, 2> sole;
        std::array<double, 2> yaw{};
        for (int f = 0; f < 2; ++f) {
          const Plant& q = plants_[plant_of_[i][2 * d + f]];
          sole[f] = q.sole;
          yaw[f] = q.yaw;
        }
        constrain_pelvis(s, k, sole, yaw, {0.0, 0.0}, {0.0, 0.0});
        cost += leg_cost(s, k, side, sole[side], yaw[side]);
      }
      if (cost < best) {
        best = cost;
        chosen = plants_[p].yaw;
      }
    }
    plants_[p].yaw = chosen;
  }
  return base;
}

// Second look at the foot yaws, with the keys built: a plant whose leg still leaves its joint
// ranges while it stands (sampled at kCheckRate, check_rate, inside check_span, from
// kRefineMargin before landing to as long after lifting; at a slower check rate the margin
// grows with it) tries every candidate turn again, scored with the real pose_at over that
// interval: 1 per DOF-sample of that dancer out of range + the leg's squared excess beyond 80%
// of its half ranges + kYawPreference delta^2; the swings are rebuilt after each change.
namespace {
constexpr double kRefineMargin = 0.3;
}  // namespace

void Performance::refine_foot_yaws(const std::vector<double>& rule_yaw) {
  const CheckSpan span = check_span();
  const double rate = check_rate(kCheckRate), margin = kRefineMargin * (kCheckRate / rate);
  for (std::size_t p = 0; p < plants_.size(); ++p) {
    const int leg = plants_[p].leg, d = dancer_of_leg(leg), side = leg % 2;
    const int hip = side == 0 ? kLHip : kRHip;
    const double t0 = std::max(plants_[p].t_land - margin, span.begin);
    const double t1 = std::min(plants_[p].t_lift + margin, span.begin + span.seconds);
    auto cost = [&](bool count_only) {
      double c = 0.0;
      for (double t = t0; t <= t1; t += 1.0 / rate) {
        const DancerPoses pose = search_pose(t, d == kTailDancer);
        c += double(check_limits(pose.pose[d]).size());
        if (count_only) continue;
        for (int j = hip; j <= hip + 2; ++j) {
          const Vec3 e = euler_yxz(pose.pose[d].rotation[j]);
          const JointLimits& lim = joint_limits(j);
          c += range_excess(e.x, lim.range[0]) + range_excess(e.y, lim.range[1]) +
               range_excess(e.z, lim.range[2]);
        }
      }
      return c;
    };
    if (cost(true) == 0.0) continue;
    const double outward = side == 0 ? 1.0 : -1.0;
    double best = kInf, chosen = plants_[p].yaw;
    for (double delta_deg : kYawCandidates) {
      const double delta = delta_deg * kDegree;
      plants_[p].yaw = rule_yaw[p] + outward * delta;
      build_swings();
      const double c = cost(false) + kYawPreference * delta * delta;
      if (c < best) {
        best = c;
        chosen = plants_[p].yaw;
      }
    }
    plants_[p].yaw = chosen;
    build_swings();
  }
}

// Swings: the corridor under each step and the height the sole crosses at ------------------
void Performance::build_swings() {
  swings_.clear();
  for (std::size_t i = 0; i + 1 < configurations_.size(); ++i) {
    int leg = 0;
    while (configurations_[i + 1][leg] == configurations_[i][leg])
      ++leg;
    const Plant& a = plants_[plant_of_[i][leg]];
    const Plant& b = plants_[plant_of_[i + 1][leg]];
    const Skeleton& s = skeletons_[dancer_of_leg(leg)];
    Swing w;
    w.step = int(i);
    w.leg = leg;
    w.from = a.pile;
    w.to = b.pile;
    w.t_lift = a.t_lift;
    w.t_land = b.t_land;
    w.sole_from = a.sole;
    w.sole_to = b.sole;
    w.yaw_from = a.yaw;
    w.yaw_to = wrap_near(b.yaw, a.yaw);
    // Corridor: plates within (plate radius + the sole's half diagonal + 5 cm) of the
    // straight line between the two plate centres, seen from above.
    const double half_diag =
        0.5 * std::sqrt(s.foot_length() * s.foot_length() + s.foot_width() * s.foot_width());
    auto under_sole = [&](std::size_t p) { return piles_[p].radius + half_diag + 0.05; };
    const Vec3 ab = flat(b.sole - a.sole);
    const double ab2 = dot(ab, ab);
    w.highest = std::max(a.sole.z, b.sole.z);
    double h_first = 1.0, h_last = 0.0;  // horizontal progress over the first / last corridor plate
    for (std::size_t p = 0; p < piles_.size(); ++p) {
      if (p == a.pile || p == b.pile) continue;
      const Vec3 c{piles_[p].x, piles_[p].y, 0.0};
      const Vec3 ac = c - flat(a.sole);
      const double u = ab2 > 0.0 ? std::clamp(dot(ac, ab) / ab2, 0.0, 1.0) : 0.0;
      const double reach = under_sole(p);
      if (length(ac - u * ab) > reach) continue;
      w.corridor.push_back(planner::PileIndex(p));
      w.highest = std::max(w.highest, piles_[p].height);
      // Where the sole (a disc of its half diagonal) starts and stops overlapping the plate:
      // |ac - h ab| = reach.
      const double m = dot(ac, ab), disc = m * m - ab2 * (dot(ac, ac) - reach * reach);
      const double root = std::sqrt(std::max(disc, 0.0));
      h_first = std::min(h_first, std::clamp((m - root) / ab2, 0.0, 1.0));
      h_last = std::max(h_last, std::clamp((m + root) / ab2, 0.0, 1.0));
    }
    w.drop = w.corridor.empty() && w.sole_to.z >= w.sole_from.z - kStepDown ? kSwingDrop
                                                                            : kSwingDropHigh;
    w.apex = (w.corridor.empty() ? w.highest + kOwnLift : w.highest + kClearance) +
             kLiftExtra * rhythm_.exaggeration;
    auto phase_at = [](double h) { return kTravelBegin + kTravelSpan * smooth5_inverse(h); };
    const double span = std::sqrt(ab2);
    if (w.corridor.empty() && span > 0.0) {
      // Nothing between: the sole is at the apex only while it is over the higher plate. On a
      // step down it starts down once it has left its own plate (the apex held until 0.65
      // lifted the hip over the lower support foot, and the bounds' conflict threw the pelvis
      // 0.39 m sideways: grid seed 6, docs/anim.md, "Swing"); on a step up it is still rising
      // until it comes over the plate it goes to.
      const double leave = under_sole(a.pile) / span, arrive = 1.0 - under_sole(b.pile) / span;
      if (w.sole_to.z < w.sole_from.z - kStepDown && leave < 1.0)
        w.fall_begin = std::clamp(phase_at(leave), 0.5, w.fall_begin);
      if (w.sole_to.z > w.sole_from.z + kStepDown && arrive > 0.0)
        w.rise_end = std::clamp(phase_at(arrive), w.rise_end, 0.5);
    }
    // The sole is up at the apex before it reaches the first corridor plate and stays there
    // until it has left the last one.
    if (!w.corridor.empty()) {
      w.rise_end = std::clamp(phase_at(h_first), kRiseMin, w.rise_end);
      w.fall_begin = std::clamp(phase_at(h_last), w.fall_begin, 1.0 - kRiseMin);
    }
    swings_.push_back(std::move(w));
  }
}

// The trunk of dancer d in configuration i; the tail's bend, forward shift and extra dip
// are free parameters (the head dancer's are fixed).
KeyPosture Performance::rule_key(std::size_t i, int d, double bend, double shift,
                                 double dip) const {
  const double ex = rhythm_.exaggeration;
  const Skeleton& s = skeletons_[d];
  const Plant& pl = plants_[plant_of_[i][2 * d]];
  const Plant& pr = plants_[plant_of_[i][2 * d + 1]];
  KeyPosture k;
  k.yaw = facing_[i];
  const Vec3 f = heading(k.yaw), left{-f.y, f.x, 0.0};
  const Vec3 dv = pl.sole - pr.sole;
  const double spread = length(flat(dv));
  const double fwd = dot(dv, f), lat = dot(dv, left);
  const double bow = smooth5((std::fabs(fwd) / std::max(spread, 1e-9) - 0.35) / 0.4);
  // Stance
  if (std::fabs(dv.z) > 0.30)
    k.stance = Stance::kEmpty;
  else if (spread < 0.45)
    k.stance = Stance::kReady;
  else if (bow >= 0.5)
    k.stance = fwd > 0.0 ? Stance::kBowLeft : Stance::kBowRight;
  else
    k.stance = Stance::kHorse;
  // Trunk orientation
  k.pelvis_roll =
      std::clamp(kRollShare * det_atan2(dv.z, std::max(lat, 0.05)), -kRollMax, kRollMax);
  k.chest_roll = -0.7 * k.pelvis_roll;
  if (d == kHeadDancer) {
    k.pelvis_pitch = (6.0 + 3.0 * ex * bow) * kDegree;
    k.chest_pitch = 4.0 * kDegree;
    k.head_pitch = -0.9 * (k.pelvis_pitch + k.chest_pitch);
  } else {
    k.pelvis_pitch = 0.35 * bend;
    k.chest_pitch = 0.65 * bend;
    k.head_pitch = -0.55 * bend;
  }
  // Pelvis over the feet, weighted onto the front foot in a bow stance
  const double w_left = 0.5 - 0.10 * bow * (fwd > 0.0 ? 1.0 : -1.0);
  Vec3 c =
      flat(w_left * ankle_for(s, pl.sole, pl.yaw) + (1.0 - w_left) * ankle_for(s, pr.sole, pr.yaw));
  c += (d == kHeadDancer ? shift - 0.03 * s.scale() : shift) * f;
  // ... and sideways towards a higher foot (the hip over it rises, the leg under it bends).
  c += std::clamp(kHighSide * dv.z, -kHighSideMax, kHighSideMax) * left;
  // Pelvis height: each leg's hip-ankle distance at e * leg length (lower as the feet
  // spread), raised over a higher foot as far as the lower leg allows (kExtensionMax).
  const Quat rp = pelvis_rotation(k);
  const double sigma = clamp01((spread - kSpreadLow) / (kSpreadHigh - kSpreadLow));
  const double e = kExtensionBase - ex * (kExtensionEx + kExtensionSpread * sigma);
  auto height_for = [&](double ext) {
    double hi = -kInf, lo = kInf;
    for (int side = 0; side < 2; ++side) {
      const Plant& p = side == 0 ? pl : pr;
      const Vec3 a = ankle_for(s, p.sole, p.yaw);
      const Vec3 h = rotate(rp, s.offsets[side == 0 ? kLHip : kRHip]);
      const double dxy = horizontal_distance(c + h, a);
      // A trailing leg (hip ahead of its ankle) is kept straighter, like the rear leg of a
      // bow stance: its extension goes towards kExtensionMax.
      const double behind = dot(flat(c + h - a), f);
      const double trail = smooth5((behind - kTrailFrom) / kTrailSpan);
      const double r = (ext + (kExtensionMax - ext) * trail) * s.leg();
      const double z = a.z - h.z + std::sqrt(std::max(r * r - dxy * dxy, 0.0));
      hi = std::max(hi, z);
      lo = std::min(lo, z);
    }
    return std::pair{hi, lo};
  };
  const double z = std::min(height_for(e).first, height_for(kExtensionMax).second);
  k.pelvis = {c.x, c.y, z - dip};
  return k;
}

// Key postures: pelvis first, trunk from the stance, then the tail dancer fitted to the head
// dancer (reach of its hands, no contact) ---------------------------------------------------
void Performance::build_keys() {
  const std::size_t n = configurations_.size();
  keys_.assign(n, {});

  auto trunk = [&](std::size_t i, int d, double bend, double shift, double dip) {
    return rule_key(i, d, bend, shift, dip);
  };

  // Each key is chosen in order by a deterministic grid search over the free parameters of
  // the trunk, scoring the poses the key makes at its own time and at eight moments of the step
  // that leads into it (in the second pass, of the step that leaves it too), so that the
  // in-betweens are checked: joint limits and reach are hard (1e6 each), then body contact, the
  // tail's grip, and a preference for the plain rule.
  const double T = rhythm_.step_seconds();
  bool both_sides = false;                    // second pass: the step leaving the key is scored too
  std::vector<std::vector<double>> extra(n);  // the check's moments, per key (below)
  auto moments = [&](std::size_t i) {
    std::vector<double> ts{step_begin(i)};
    for (double u : {0.1, 0.25, 0.4, 0.5, 0.55, 0.7, 0.85, 0.95}) {
      if (i > 0) ts.push_back(step_begin(i - 1) + u * T);
      if (both_sides && i + 1 < n) ts.push_back(step_begin(i) + u * T);
    }
    ts.insert(ts.end(), extra[i].begin(), extra[i].end());
    return ts;
  };
  // In the second pass the head dancer's key also answers for the tail dancer's grip and for
  // the contact of the two bodies (the dancers coordinate: a head dancer below its partner
  // stands taller, one above it sits lower), scored against the tail dancer's keys of the
  // first pass. Bodies that touch (hands and forearms excepted) are hard, like joint limits.
  struct Scored {
    double cost = 0.0;
    double gap = 0.0;  // the widest grip gap over the moments
  };
  auto score = [&](std::size_t i, int d) {
    double cost = 0.0, widest_gap = 0.0;
    const bool both = d == kTailDancer || both_sides;
    for (double t : moments(i)) {
      const DancerPoses p = search_pose(t, both);
      widest_gap = std::max(widest_gap, p.grip_gap);
      cost += 1e6 * (p.unreached_by[d] + double(check_limits(p.pose[d]).size()));
      for (int side = 0; side < 2; ++side)
        cost += kHeelWeight[d] *
                std::pow(std::max(0.0, p.heel_raise[2 * d + side] - kHeelComfort), 2.0);
      if (both) {
        // The linear part makes a few millimetres cost more than leaving the preferred bend.
        cost += 1e3 * p.grip_gap * p.grip_gap + 20.0 * p.grip_gap;
        const Body hb = body_capsules(skeletons_[0], p.world[0]);
        const Body tb = body_capsules(skeletons_[1], p.world[1]);
        for (int part = 0; part < kBodyPartCount; ++part) {
          const bool hand = part == kPartLHand || part == kPartRHand || part == kPartLForearm ||
                            part == kPartRForearm;
          const double need = hand ? 0.0 : kClearanceSearch;
          for (int other = 0; other < kBodyPartCount; ++other) {
            const double gap = capsule_distance(tb[part], hb[other]);
            cost += 1e5 * std::pow(std::max(0.0, need - gap), 2.0);
            if (!hand && gap < 0.0) cost += 1e6;
          }
        }
      }
    }
    return Scored{cost, widest_gap};
  };

  // Provisional keys (the plain rules) so that pose_at works during the search.
  for (std::size_t i = 0; i < n; ++i) {
    keys_[i][kHeadDancer] = trunk(i, kHeadDancer, 0.0, 0.0, 0.0);
    keys_[i][kTailDancer] = trunk(i, kTailDancer, 40.0 * kDegree, 0.0, 0.0);
  }
  // Two passes: forward, each key against the step into it; then each key against both of
  // its steps, with all the others set.
  auto search_keys = [&](bool both, const std::vector<char>& which) {
    both_sides = both;
    // Head dancer: pelvis height and fore-aft offset around the rule (-0.2: leaning back
    // towards a partner far behind).
    const double hk = skeletons_[kHeadDancer].scale();
    for (std::size_t i = 0; i < n; ++i) {
      if (!which[i]) continue;
      double best = kInf;
      KeyPosture chosen = keys_[i][kHeadDancer];
      for (double dip : {0.0, -0.04, 0.04, -0.08, 0.08})
        for (double shift : {0.0, -0.06, 0.06, -0.12, 0.12, -0.2}) {
          keys_[i][kHeadDancer] = trunk(i, kHeadDancer, 0.0, shift * hk, dip * hk);
          const double cost = score(i, kHeadDancer).cost + 10.0 * (dip * dip + shift * shift);
          if (cost < best) {
            best = cost;
            chosen = keys_[i][kHeadDancer];
          }
        }
      keys_[i][kHeadDancer] = chosen;
    }
    // Tail dancer: how far it bends forward, how far its pelvis leans ahead of its feet, how much
    // lower it sits; hands within easy reach of the waist, every part clear of the head dancer.
    // Standing taller (dip -0.05) lets it reach a partner standing higher; the bodies, closest
    // mid-step (the stepping dancer's weight shift), are scored at u = 0.5 for it: without that
    // moment the tail dancer's head touched the head dancer's chest there (14.5 mm deep).
    const double tk = skeletons_[kTailDancer].scale();
    for (std::size_t i = 0; i < n; ++i) {
      if (!which[i]) continue;
      double best = kInf, best_gap = 0.0;
      KeyPosture chosen = keys_[i][kTailDancer];
      auto tail_try = [&](double bend, double shift, double dip) {
        keys_[i][kTailDancer] = trunk(i, kTailDancer, bend, shift * tk, dip * tk);
        const double pref = bend - 40.0 * kDegree;
        const Scored scored = score(i, kTailDancer);
        const double cost = scored.cost + 0.5 * pref * pref + 2.0 * shift * shift + 4.0 * dip * dip;
        if (cost < best) {
          best = cost;
          best_gap = scored.gap;
          chosen = keys_[i][kTailDancer];
        }
      };
      constexpr double kShifts[] = {0.0, -0.1, -0.2, 0.1, 0.2, 0.3};
      constexpr double kDips[] = {0.0, 0.05, 0.1, -0.05};
      for (int b = 0; b <= 3; ++b)
        for (double shift : kShifts)
          for (double dip : kDips)
            tail_try((20.0 + 20.0 * b) * kDegree, shift, dip);
      // Where the hands still stop short of the waist: leaning further ahead, sitting lower or
      // standing taller (the grid above is not tried again).
      auto in = [](const auto& list, double v) {
        return std::find(std::begin(list), std::end(list), v) != std::end(list);
      };
      if (best_gap > kWideSearchGap)
        for (int b = 0; b <= 3; ++b)
          for (double shift : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5})
            for (double dip : {0.0, 0.05, 0.1, 0.15, 0.2, -0.05, -0.1})
              if (!in(kShifts, shift) || !in(kDips, dip))
                tail_try((20.0 + 20.0 * b) * kDegree, shift, dip);
      keys_[i][kTailDancer] = chosen;
    }
  };
  for (int pass = 0; pass < kSearchPasses; ++pass)
    search_keys(pass > 0, std::vector<char>(n, 1));

  // The check: the scored moments can miss a joint leaving its range between them (a swinging
  // leg folding where the pelvis constraint's bounds meet, near a lift-off). The samples at
  // kCheckRate (check_rate) with a DOF out of range or a limb out of reach join the moments of
  // their step's two keys (at most one per kKeyCheckSpacing of a step), and those keys are
  // searched once more, as in the second pass.
  std::vector<char> again(n, 0);
  bool faulty = false;
  const double rate = check_rate(kCheckRate);
  for (std::size_t step = 0; step + 1 < n; ++step) {
    double last = -kInf;
    for (int k = 0;; ++k) {
      const double t = step_begin(step) + k / rate;
      if (t >= step_begin(step + 1)) break;
      if (t - last < kKeyCheckSpacing * T) continue;
      const DancerPoses p = search_pose(t, true);
      if (p.unreached_by[0] + p.unreached_by[1] == 0 && check_limits(p.pose[0]).empty() &&
          check_limits(p.pose[1]).empty())
        continue;
      last = t;
      for (std::size_t key : {step, step + 1}) {
        extra[key].push_back(t);
        again[key] = 1;
      }
      faulty = true;
    }
  }
  if (faulty) search_keys(true, again);
}

// Actions: one edge of the stance action graph per footstep.
void Performance::build_actions() {
  const std::size_t n = configurations_.size();
  actions_.clear();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Swing& w = swings_[i];
    const int d = dancer_of_leg(w.leg);
    actions_.push_back({int(i), d, w.leg, keys_[i][d].stance, keys_[i + 1][d].stance, step_begin(i),
                        w.t_lift, w.t_land, step_begin(i + 1)});
  }
}

// Evaluation --------------------------------------------------------------------------------

Performance::Located Performance::locate(double t) const {
  if (steps() == 0) return {0, 0.0};
  const double s = (t - rhythm_.lead_in_seconds()) / rhythm_.step_seconds();
  if (!(s > 0.0)) return {0, 0.0};
  if (s >= double(steps())) return {steps() - 1, 1.0};
  const std::size_t i = std::min(std::size_t(std::floor(s)), steps() - 1);
  return {i, clamp01(s - double(i))};
}

KeyPosture Performance::blended(int d, Located at) const {
  if (steps() == 0) return keys_[0][d];
  const KeyPosture& k0 = keys_[at.step][d];
  const KeyPosture& k1 = keys_[at.step + 1][d];
  KeyPosture k = mix(k0, k1, smooth5(at.u));
  // The pelvis rises early on a step up and sinks late on a step down, so that the free foot
  // has room under the hip while it is high (raise the leg, move the pelvis, lower the leg).
  // (sinking ends by the landing, 1 - settle).
  const double land = 1.0 - rhythm_.settle;
  const double sz = k1.pelvis.z > k0.pelvis.z
                        ? smooth5(at.u / kPelvisLate)
                        : smooth5((at.u - (land - kPelvisLate)) / kPelvisLate);
  k.pelvis.z = k0.pelvis.z + sz * (k1.pelvis.z - k0.pelvis.z);
  // The stepping dancer: dip, shift onto the support foot, lean over it.
  const Swing& w = swings_[at.step];
  if (dancer_of_leg(w.leg) == d) {
    const double b = bump3(at.u) * rhythm_.exaggeration;
    const int support = w.leg ^ 1;
    const Vec3 to_support =
        normalize(flat(plants_[plant_of_[at.step][support]].sole - w.sole_from), {0, 0, 0});
    const double scale = skeletons_[d].scale();
    k.pelvis += b * (kSway * scale) * to_support;
    k.pelvis.z -= b * kDip * scale;
    const double lean_left = support % 2 == 0 ? 1.0 : -1.0;
    k.chest_roll -= b * kSwayRoll * lean_left;
    k.pelvis_pitch += b * kStepPitch;
  }
  return k;
}

FootState Performance::foot_at(int leg, double t) const {
  FootState f;
  const Located at = locate(t);
  std::size_t config = 0;
  if (steps() > 0) {
    const Swing& w = swings_[at.step];
    config = at.step;
    if (w.leg == leg) {
      const double T = rhythm_.step_seconds();
      const double t_in = at.u * T;  // from the step's beginning
      const double lift = rhythm_.anticipation * T, land = (1.0 - rhythm_.settle) * T;
      const double v = land > lift ? (t_in - lift) / (land - lift) : 1.0;
      if (v >= 1.0) config = at.step + 1;
      if (v > 0.0 && v < 1.0) {
        // Swing: rise (v in [0, rise_end]), cross at the apex, come down (v in [fall_begin,
        // 1]); horizontal travel on v in [0.1, 0.9]. All quintic: C2 throughout.
        const double h = smooth5((v - kTravelBegin) / kTravelSpan);
        Vec3 p = lerp(w.sole_from, w.sole_to, h);
        p.z = v < 0.5 ? w.sole_from.z + (w.apex - w.sole_from.z) * smooth5(v / w.rise_end)
                      : w.sole_to.z +
                            (w.apex - w.sole_to.z) * smooth5((1.0 - v) / (1.0 - w.fall_begin));
        f.planted = false;
        f.plant = -1;
        f.swing = int(at.step);
        f.sole = p;
        f.yaw = w.yaw_from + h * (w.yaw_to - w.yaw_from);
        f.relax = smooth5(v / kRelaxSpan) * smooth5((1.0 - v) / kRelaxSpan);
        return f;
      }
    } else if (at.u >= 1.0) {
      config = at.step + 1;
    }
  }
  f.plant = plant_of_[config][leg];
  f.sole = plants_[f.plant].sole;
  f.yaw = plants_[f.plant].yaw;
  return f;
}

DancerPoses Performance::pose_at(double t) const {
  return evaluate(t, true);
}

DancerPoses Performance::evaluate(double t, bool with_tail) const {
  t = std::clamp(t, 0.0, duration());
  DancerPoses out;
  const Located at = locate(t);
  for (int leg = 0; leg < 4; ++leg)
    out.feet[leg] = foot_at(leg, t);
  const double beats = t / rhythm_.seconds_per_beat();
  auto drops = [&](int first_leg) {
    std::array<double, 2> d{};
    for (int side = 0; side < 2; ++side)
      if (const int w = out.feet[first_leg + side].swing; w >= 0) d[side] = swings_[w].drop;
    return d;
  };

  // Head dancer: trunk, feet on their targets, hands on the lion head's handles.
  const Skeleton& hs = skeletons_[kHeadDancer];
  KeyPosture hk = blended(kHeadDancer, at);
  Targets ht;
  for (int side = 0; side < 2; ++side) {
    ht.sole[side] = out.feet[side].sole;
    ht.foot_yaw[side] = out.feet[side].yaw;
    ht.relax[side] = out.feet[side].relax;
  }
  constrain_pelvis(hs, hk, ht.sole, ht.foot_yaw, ht.relax, drops(0));
  guard_hips(hs, hk, ht.sole, ht.foot_yaw);
  const Transform prop = lion_head(hs, hk, beats, rhythm_.exaggeration);
  head_arm_targets(hs, hk, prop, ht);
  std::array<double, 2> heel{};
  out.unreached_by[0] = pose_dancer(hs, hk, ht, out.pose[0], out.world[0], heel);
  out.heel_raise[0] = heel[0];
  out.heel_raise[1] = heel[1];
  if (!with_tail) return out;

  // Tail dancer: trunk, feet, hands on the head dancer's waist.
  const Skeleton& ts = skeletons_[kTailDancer];
  KeyPosture tk = blended(kTailDancer, at);
  Targets tt;
  for (int side = 0; side < 2; ++side) {
    tt.sole[side] = out.feet[2 + side].sole;
    tt.foot_yaw[side] = out.feet[2 + side].yaw;
    tt.relax[side] = out.feet[2 + side].relax;
  }
  constrain_pelvis(ts, tk, tt.sole, tt.foot_yaw, tt.relax, drops(2));
  const auto grips = grip_points(hs, ts, out.world[0][kPelvis]);
  fit_tail_trunk(ts, tk, grips);
  guard_hips(ts, tk, tt.sole, tt.foot_yaw);
  tail_arm_targets(ts, tk, grips, body_capsules(hs, out.world[0]), tt, out.grip_gap);
  out.unreached_by[1] = pose_dancer(ts, tk, tt, out.pose[1], out.world[1], heel);
  out.heel_raise[2] = heel[0];
  out.heel_raise[3] = heel[1];
  out.unreached = out.unreached_by[0] + out.unreached_by[1];

  // Anchors for the costume.
  Anchors& a = out.anchors;
  a.lion_head = prop;
  a.head_left_shoulder = out.world[0][kLShoulder].translation;
  a.head_right_shoulder = out.world[0][kRShoulder].translation;
  a.head_pelvis = out.world[0][kPelvis];
  a.tail_pelvis = out.world[1][kPelvis];
  const double k = ts.scale();
  a.tail_back = out.world[1][kChest].apply({-0.15 * k, 0.0, 0.5 * ts.offsets[kHead].z});
  a.tail_point = out.world[1][kPelvis].apply({-0.20 * k, 0.0, 0.05 * k});
  a.grip = grips;
  return out;
}

}  // namespace liondance::anim
