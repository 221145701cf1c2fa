// The trunk and the arms per frame: the pelvis constraint, the hip guard, the tail dancer's
// trunk and hands towards the grips, the lion head and the head dancer's hands on it
// (docs/anim.md, "Posture rules").

#include <algorithm>
#include <cmath>

#include "anim/ik.h"
#include "anim/posture.h"
#include "planner/troupe.h"

namespace liondance::anim::posture {

namespace {

constexpr double kNod = 4.0 * kDegree;  // the lion head's nod on the beat, per exaggeration
// The lion head in the head dancer's chest frame, and its handles in the lion head's frame
// (for a 1.75 m dancer; scaled with height).
constexpr Vec3 kLionHeadAnchor{0.38, 0.0, 0.52};
constexpr Vec3 kHandle{-0.08, 0.15, -0.16};
// Tail dancer's reach is kept inside [0, kGripMax] of its arm's length (soft limit from
// kGripSoft).
constexpr double kGripSoft = 0.93;
constexpr double kGripMax = 0.99;
// ... and outside kGripNear of it (the elbow then bends about 138 degrees at most, of its 150).
constexpr double kGripNear = 0.38;
constexpr double kGripNearSoft = 0.02;
// The grips: the back of the head dancer's belt, 41 degrees either side of the spine (direction
// (-0.75, +-0.66) round the waist), nearer the tail dancer than the flanks and level with its
// hands when it bends; higher, the chest's capsule would push the hands off.
constexpr double kGripHeight = 0.12;  // above the head dancer's pelvis joint, in its frame
constexpr double kGripBack = 0.75;
constexpr double kHandClear = 0.004;  // hand targets kept this far clear of the other body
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
// A swinging leg's near bound, blended in by the swing's relax: higher, the stepping dancer's
// pelvis stood above its key mid-step.
constexpr double kLegNearSwing = 0.60;
constexpr double kLegSoft = 0.03;  // metres
// Where the bounds conflict, the pelvis moves horizontally by this share of the conflict per
// round and reach wins the rest: the whole conflict threw the pelvis sideways.
constexpr double kConflictShare = 0.25;
}  // namespace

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

PelvisBounds constrain_pelvis(const Skeleton& s, KeyPosture& k, const std::array<Vec3, 2>& sole,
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
  // The heights the pelvis may still move to: down to where smax(z, low) = z, up to a soft
  // width short of the legs' reach.
  return {std::min(z_near, z_far - kLegSoft) - kLegSoft, z_far - kLegSoft};
}

Transform chest_world(const Skeleton& s, const KeyPosture& k) {
  const Transform pelvis{k.pelvis, pelvis_rotation(k)};
  return pelvis * Transform{s.offsets[kChest], from_euler_yxz(k.chest_pitch, k.chest_roll, 0.0)};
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

namespace {
// Keeps a hand target inside the arm's reach with a soft (C1) limit.
void soft_reach(Vec3 shoulder, double reach, Vec3& target) {
  const Vec3 d = target - shoulder;
  const double r = length(d);
  // Not so near that the elbow folds past its range either.
  const double near = kGripNear * reach;
  if (r < near + kGripNearSoft && r > 1e-9) {
    target = shoulder + (smooth_max(r, near, kGripNearSoft) / r) * d;
    return;
  }
  const double r0 = kGripSoft * reach, w = (kGripMax - kGripSoft) * reach;
  if (r <= r0) return;
  const double x = (r - r0) / w;
  const double r1 = r0 + w * x / (1.0 + x);
  target = shoulder + (r1 / r) * d;
}

// Tail trunk, per frame (docs/anim.md, "Tail posture"): the tail dancer bends forward beyond its
// key's bend where its hands would not reach the grips (how low it sits is the key search's).
//  1. Bend: the extra bend e goes to the hips as far as they comfortably flex, the rest to the
//     chest (bend_trunk; the head looks up by kTailHeadShare of it). With R(e) = max_side
//     |S_side(e) - G_side| (shoulder to grip) and want = kGripFit x arm: e_m = argmin R on [-bend,
//     kBendMax - bend] (golden section, 40 fixed rounds); e* = the smallest root of R(e) = want in
//     [-bend, e_m] (bisection, 40 rounds) when R(e_m) <= want, else e_m; e = smin(smax(e*, 0),
//     kBendMax - bend) (C1, width kBendSoft).
constexpr double kGripFit = 0.85;
constexpr double kTailPelvisShare = 0.35;
constexpr double kTailHeadShare = -0.55;
constexpr double kBendMax = 105.0 * kDegree;  // trunk pitch, pelvis + chest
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
}  // namespace

double grip_hand(const Skeleton& tail) {
  return planner::Proportions::kGripHand * tail.height;
}

KeyPosture bend_trunk(KeyPosture k, double e, double hip_room) {
  // A bend forward goes to the hips first, as far as they comfortably flex (a flat back reaches
  // furthest), the rest to the spine; a straightening is shared as the key's bend is.
  const double at_hips = e > 0.0 ? soft_cap(e, hip_room) : kTailPelvisShare * e;
  k.pelvis_pitch += at_hips;
  k.chest_pitch += e - at_hips;
  k.head_pitch += kTailHeadShare * e;
  return k;
}

void fit_tail_trunk(const Skeleton& tail, KeyPosture& k, const std::array<Vec3, 2>& grips,
                    double hip_room) {
  aim_tail_chest(tail, k, grips);
  const double bend = k.pelvis_pitch + k.chest_pitch;
  auto bent = [&](double e) { return bend_trunk(k, e, hip_room); };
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
  const double want = kGripFit * tail.arm() + grip_hand(tail);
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

namespace {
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
}  // namespace

double hip_room(const Skeleton& s, const KeyPosture& k, const std::array<Vec3, 2>& sole,
                const std::array<double, 2>& yaw) {
  const Quat rp = pelvis_rotation(k);
  double flex = -kInf;
  for (int side = 0; side < 2; ++side) {
    const Vec3 hip = k.pelvis + rotate(rp, s.offsets[side == 0 ? kLHip : kRHip]);
    const Vec3 ankle = ankle_for(s, sole[side], yaw[side]);
    const Vec3 pole = knee_pole(hip, ankle, s.thigh(), s.shank(), yaw[side]);
    const TwoBoneSolution leg = solve_two_bone(hip, ankle, s.thigh(), s.shank(), pole, 1.0);
    flex = std::max(flex, -euler_yxz(conjugate(rp) * leg.upper).x);
  }
  return std::max(0.0, kHipFlexComfort - kHipSoft - flex);
}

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

namespace {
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
}  // namespace

// Arms of the tail dancer towards the grips (kept within reach and clear of the head dancer);
// elbows down and out.
void tail_arm_targets(const Skeleton& tail, const KeyPosture& k, const std::array<Vec3, 2>& grips,
                      const Body& head_body, Targets& t, double& gap) {
  const Transform chest = chest_world(tail, k);
  t.arms = true;
  gap = 0.0;
  const Vec3 left = rotate(rot_z(k.yaw), {0.0, 1.0, 0.0});
  const double hand_r = hand_radius(tail);
  const double hand = grip_hand(tail);
  for (int side = 0; side < 2; ++side) {
    const Vec3 shoulder = chest.apply(tail.offsets[side == 0 ? kLShoulder : kRShoulder]);
    // The closed hand's middle on the grip: the wrist a hand's length short of it.
    const Vec3 along = normalize(grips[side] - shoulder, {0.0, 0.0, -1.0});
    const Vec3 wanted = grips[side] - hand * along;
    t.hand[side] = wanted;
    soft_reach(shoulder, tail.arm(), t.hand[side]);
    t.hand[side] =
        shoulder + rotate(chest.rotation,
                          flex_limited(rotate(conjugate(chest.rotation), t.hand[side] - shoulder)));
    gap = std::max(gap, length(wanted - t.hand[side]));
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

Anchors costume_anchors(const Skeleton& tail,
                        const std::array<std::array<Transform, kJointCount>, 2>& world,
                        const Transform& lion_head, const std::array<Vec3, 2>& grips) {
  Anchors a;
  a.lion_head = lion_head;
  a.head_left_shoulder = world[0][kLShoulder].translation;
  a.head_right_shoulder = world[0][kRShoulder].translation;
  a.head_pelvis = world[0][kPelvis];
  a.tail_pelvis = world[1][kPelvis];
  const double k = tail.scale();
  a.tail_back = world[1][kChest].apply({-0.15 * k, 0.0, 0.5 * tail.offsets[kHead].z});
  a.tail_point = world[1][kPelvis].apply({-0.20 * k, 0.0, 0.05 * k});
  a.grip = grips;
  return a;
}

}  // namespace liondance::anim::posture
