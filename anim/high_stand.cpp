// The high stand, performed (docs/anim.md, "The high stand"): its timing and keys, built once
// after the plan's performance, and the poses of its moments.

#include "anim/high_stand.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "anim/body.h"
#include "anim/posture.h"

namespace liondance::anim {

using namespace posture;

namespace {

// The head dancer's jump, as the plan's jumps (timeline.cpp): its hips above its ankles at
// take-off and landing, and as deep as it crouches before and absorbs after (x leg).
constexpr double kTakeOffExtension = 0.86;
constexpr double kLandingExtension = 0.88;
constexpr double kJumpCrouch = 0.81;
constexpr double kTuck = 0.22;         // feet drawn up mid-flight (x leg)
constexpr double kTakeOffRise = 0.10;  // the pelvis above its keys as it leaves and lands
constexpr double kPhaseReach = 0.08;   // the push's and absorption's most across (x H / 1.75)
constexpr double kFlightLift = 0.04;   // feet over other plates by the clearance and this
constexpr double kCrouchLean = 18.0 * kDegree;
// The tail dancer's hips and trunk follow its partner's belt until this share of the flight
// before the landing, then settle into the horse stance under it.
constexpr double kTailLetGo = 0.25;
// At least this many beats from the end of the last move to standing tall: the tail dancer
// sinks while the head dancer crouches.
constexpr double kMinBeats = 4.0;
constexpr double kStandBeats = 2.0;  // the pose shown before the shot's hold
// The stand: the head dancer's legs at this share of their length (the pelvis constraint's
// reach is 0.97), toes turned out, trunk and lion head raised.
constexpr double kStandExtension = 0.95;
constexpr double kTurnOut = 10.0 * kDegree;
constexpr double kStandChest = -6.0 * kDegree;  // leaning back a little under the lion head
constexpr double kLionHeadLift = 0.25;          // m (x H / 1.75): the lion head up high
constexpr double kLionHeadTilt = 12.0 * kDegree;
// The tail dancer upright in its horse stance, leaning back a little and looking up at its
// partner, so that its head stays clear of the head dancer's legs.
constexpr double kTailChest = -5.0 * kDegree;
constexpr double kTailLook = -15.0 * kDegree;
// The hands' grips on the back of the head dancer's thighs (planner's kGripShare of the way up
// from the knee), 40 degrees either side of straight back.
constexpr double kGripBack = 0.766;
constexpr double kGripClear = 0.008;  // beyond the thigh's and the hand's surfaces
constexpr int kTopSamples = 32;       // capsule_top's coarse scan along the segment

// The highest point of a capsule above the horizontal point (x, y); -infinity when it misses.
double capsule_top(const Capsule& c, double x, double y) {
  const double r2 = c.radius * c.radius;
  auto top = [&](double s) {
    const Vec3 p = lerp(c.a, c.b, s);
    const double h2 = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
    return h2 < r2 ? p.z + std::sqrt(r2 - h2) : -kInf;
  };
  int best_i = 0;
  double best = -kInf;
  for (int i = 0; i <= kTopSamples; ++i)
    if (const double v = top(double(i) / kTopSamples); v > best) best = v, best_i = i;
  if (best == -kInf) return best;
  // The union of spheres along the segment: refine the best sample by a golden section.
  double lo = std::max(0.0, (best_i - 1.0) / kTopSamples);
  double hi = std::min(1.0, (best_i + 1.0) / kTopSamples);
  for (int k = 0; k < 40; ++k) {
    const double a = hi - 0.618034 * (hi - lo), b = lo + 0.618034 * (hi - lo);
    (top(a) < top(b) ? lo : hi) = top(a) < top(b) ? a : b;
  }
  return std::max(best, top(0.5 * (lo + hi)));
}

// Where the head dancer's level sole rests on the tail dancer's thigh (and the top of its
// shank, near the knee): its centre over the point kStandAlong of the way from hip to knee,
// as low as no point of the sole goes into the flesh.
Vec3 sole_on_thigh(const Skeleton& head, const Skeleton& tail,
                   const std::array<Transform, kJointCount>& tail_world, int side, double yaw) {
  const Body body = body_capsules(tail, tail_world);
  const Capsule& thigh = body[side == 0 ? kPartLThigh : kPartRThigh];
  const Capsule& shank = body[side == 0 ? kPartLShank : kPartRShank];
  const Vec3 hip = tail_world[side == 0 ? kLHip : kRHip].translation;
  const Vec3 knee = tail_world[side == 0 ? kLKnee : kRKnee].translation;
  Vec3 c = lerp(hip, knee, planner::HighStandModel::kStandAlong);
  const Vec3 f = heading(yaw), l{-f.y, f.x, 0.0};
  double z = -kInf;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 p = c + ((i / 4.0 - 0.5) * head.foot_length()) * f +
                     ((j / 2.0 - 0.5) * head.foot_width()) * l;
      z = std::max({z, capsule_top(thigh, p.x, p.y), capsule_top(shank, p.x, p.y)});
    }
  c.z = z;
  return c;
}

// The tail dancer's legs for a trunk (no arms): its hips where its legs and the hip guard
// put them.
void pose_tail_legs(const Skeleton& tail, KeyPosture& k, const Targets& t, Pose& pose,
                    std::array<Transform, kJointCount>& world) {
  constrain_pelvis(tail, k, t.sole, t.foot_yaw, t.relax, {0.0, 0.0});
  guard_hips(tail, k, t.sole, t.foot_yaw);
  std::array<double, 2> heel{};
  Targets legs = t;
  legs.arms = false;
  pose_dancer(tail, k, legs, pose, world, heel);
}

// The grips on the back of the head dancer's thighs.
std::array<Vec3, 2> thigh_grips(const Skeleton& head, const Skeleton& tail,
                                const std::array<Transform, kJointCount>& head_world, double yaw) {
  const double g = 0.08 * head.scale() + hand_radius(tail) + kGripClear;
  const Vec3 f = heading(yaw), l{-f.y, f.x, 0.0};
  const double side_share = std::sqrt(1.0 - kGripBack * kGripBack);
  std::array<Vec3, 2> out;
  for (int side = 0; side < 2; ++side) {
    const Vec3 hip = head_world[side == 0 ? kLHip : kRHip].translation;
    const Vec3 knee = head_world[side == 0 ? kLKnee : kRKnee].translation;
    const Vec3 at = lerp(knee, hip, planner::HighStandModel::kGripShare);
    out[side] = at + g * (-kGripBack * f + (side == 0 ? side_share : -side_share) * l);
  }
  return out;
}

}  // namespace

void Performance::finish_in_high_stand() {
  const std::size_t last = configurations_.size() - 1;
  const planner::Configuration& q = configurations_[last];
  // The jump's limits are the planner's (plan_shot checks them); here the pose must exist.
  planner::Limits any;
  any.max_jump = any.max_jump_up = any.max_jump_down = kInf;
  const planner::HighStandCheck check = planner::check_high_stand(piles_, any, troupe_, q);
  if (!check.admits())
    throw std::invalid_argument(
        "performance: the last configuration cannot finish in the high stand: " +
        planner::describe(check.violations));
  auto hs = std::make_shared<HighStand>();
  hs->model = check.pose;
  hs->t_begin = step_begin(steps());
  hs->from = keys_[last];
  const double yaw = facing_[last];
  const Skeleton& head = skeletons_[kHeadDancer];
  const Skeleton& tail = skeletons_[kTailDancer];

  // The tail dancer in its horse stance, over the model's hips; posed, its thighs carry the
  // head dancer's soles.
  KeyPosture& tk = hs->to[kTailDancer];
  tk = hs->from[kTailDancer];
  tk.pelvis = {hs->model.tail_hips.x, hs->model.tail_hips.y, hs->model.tail_hips.z};
  tk.yaw = yaw;
  tk.pelvis_pitch = tk.pelvis_roll = tk.chest_roll = 0.0;
  tk.chest_pitch = kTailChest;
  tk.head_pitch = kTailLook;
  tk.stance = Stance::kHorse;
  {
    KeyPosture k = tk;
    Targets t;
    for (int side = 0; side < 2; ++side) {
      t.sole[side] = stand_sole(last, 2 + side);
      t.foot_yaw[side] = stand_yaw(last, 2 + side);
    }
    Pose pose;
    std::array<Transform, kJointCount> world;
    pose_tail_legs(tail, k, t, pose, world);
    for (int side = 0; side < 2; ++side) {
      hs->foot_yaw[side] = yaw + (side == 0 ? kTurnOut : -kTurnOut);
      hs->sole_on_thigh[side] = sole_on_thigh(head, tail, world, side, hs->foot_yaw[side]);
    }
  }

  // The head dancer standing on them: hips over its ankles at kStandExtension of its legs.
  KeyPosture& hk = hs->to[kHeadDancer];
  hk = hs->from[kHeadDancer];
  hk.yaw = yaw;
  hk.pelvis_pitch = hk.pelvis_roll = hk.chest_roll = 0.0;
  hk.chest_pitch = kStandChest;
  hk.head_pitch = -0.9 * kStandChest;
  hk.stance = Stance::kReady;
  {
    std::array<Vec3, 2> ankle;
    for (int side = 0; side < 2; ++side)
      ankle[side] = ankle_for(head, hs->sole_on_thigh[side], hs->foot_yaw[side]);
    hk.pelvis = flat(0.5 * (ankle[0] + ankle[1]));
    double z = kInf;
    const double reach = kStandExtension * head.leg();
    for (int side = 0; side < 2; ++side) {
      const Vec3 o = rotate(pelvis_rotation(hk), head.offsets[side == 0 ? kLHip : kRHip]);
      const double r = horizontal_distance(hk.pelvis + o, ankle[side]);
      z = std::min(z, ankle[side].z - o.z + std::sqrt(std::max(0.0, reach * reach - r * r)));
    }
    hk.pelvis.z = z;
  }

  // Its jump from its plates onto the thighs, timed as the plan's jumps are.
  Flight& f = hs->flight;
  f.step = int(steps());
  f.dancer = kHeadDancer;
  f.from = f.to = {q[planner::kHeadLeft], q[planner::kHeadRight]};
  FlightPath& path = f.path;
  for (int side = 0; side < 2; ++side) {
    path.sole_from[side] = stand_sole(last, side);
    path.sole_to[side] = hs->sole_on_thigh[side];
    f.yaw_from[side] = stand_yaw(last, side);
    f.yaw_to[side] = wrap_near(hs->foot_yaw[side], f.yaw_from[side]);
  }
  const Vec3 from_mid = 0.5 * (path.sole_from[0] + path.sole_from[1]);
  const Vec3 to_mid = 0.5 * (path.sole_to[0] + path.sole_to[1]);
  path.pelvis_off = flat(from_mid);
  path.pelvis_off.z = std::min(path.sole_from[0].z, path.sole_from[1].z) + head.ankle_height() +
                      kTakeOffExtension * head.leg();
  path.pelvis_land = flat(to_mid);
  path.pelvis_land.z = std::min(path.sole_to[0].z, path.sole_to[1].z) + head.ankle_height() +
                       kLandingExtension * head.leg();
  path.tuck = kTuck * head.leg();
  path.rise = kTakeOffRise * head.scale();
  path.phase_reach = kPhaseReach * head.scale();  // so the absorption stays over the feet
  path.half_sole = 0.5 * std::hypot(head.foot_length(), head.foot_width());
  path.clearance = kClearance + kFlightLift;
  const double airtime = flight_airtime(path, piles_, f.from, f.to, &f.corridor);
  const FlightTiming timing =
      flight_timing(path, airtime, (kTakeOffExtension - kJumpCrouch) * head.leg(),
                    (kLandingExtension - kJumpCrouch) * head.leg());
  const double beat = rhythm_.seconds_per_beat(), needed = timing.total();
  const double beats = std::max(kMinBeats, std::ceil(needed / beat - 1e-9));
  const double spare = 0.5 * std::max(beats * beat - needed, 0.0);
  f.t_begin = hs->t_begin;
  f.t_off = f.t_begin + timing.crouch + timing.push + spare;
  f.t_crouch = f.t_off - timing.push;
  f.t_land = f.t_off + timing.airtime;
  f.t_absorbed = f.t_land + timing.absorb;
  f.t_end = f.t_begin + beats * beat;
  // From rest over the feet to the launch, and from the landing to rest over the feet.
  f.pelvis_crouch = path.pelvis_off - (0.5 * timing.push) * f.launch_velocity();
  f.pelvis_absorbed = path.pelvis_land + (0.5 * timing.absorb) * f.landing_velocity();
  hs->t_stood = f.t_end;
  hs->t_end = f.t_end + kStandBeats * beat;
  high_stand_seconds_ = hs->t_end - hs->t_begin;
  high_stand_ = std::move(hs);
  if (!std::isfinite(duration()))
    throw std::invalid_argument("performance: the high stand would last longer than can be timed");
}

DancerPoses Performance::evaluate_high_stand(double t) const {
  const HighStand& hs = *high_stand_;
  const Flight& f = hs.flight;
  const std::size_t last = configurations_.size() - 1;
  const Skeleton& head = skeletons_[kHeadDancer];
  const Skeleton& tail = skeletons_[kTailDancer];
  DancerPoses out;
  const double beats = t / rhythm_.seconds_per_beat();
  // The head dancer lets its stance's hip rules go over the push (it leaves its plates), the
  // tail dancer its grip rules over the flight's last kTailLetGo (its legs then carry its
  // partner); the hands go from the belt to the thighs as the head dancer pushes off and comes
  // up to them; the lion head goes up as it rises.
  const double head_rules = 1.0 - smooth5((t - f.t_crouch) / (f.t_off - f.t_crouch));
  const double tail_rules =
      1.0 - smooth5((t - (f.t_land - kTailLetGo * f.airtime())) / (kTailLetGo * f.airtime()));
  const double to_thighs = smooth5((t - f.t_crouch) / (f.t_land - f.t_crouch));
  const double lift = smooth5((t - f.t_absorbed) / (f.t_end - f.t_absorbed));
  const bool on_thighs = t >= f.t_land;

  // The last configuration's footing, for the head dancer's hip rules.
  const planner::Configuration& q = configurations_[last];
  std::array<planner::Vec2, 2> mid;
  std::array<double, 2> plates{};
  for (int d = 0; d < 2; ++d) {
    mid[d] = 0.5 * (piles_[q[2 * d]].ground() + piles_[q[2 * d + 1]].ground());
    plates[d] = 0.5 * (piles_[q[2 * d]].height + piles_[q[2 * d + 1]].height);
  }
  const double separation = planner::length(mid[0] - mid[1]), dz = plates[0] - plates[1];

  // The tail dancer's feet stay planted; its trunk sinks into the horse stance by the landing.
  Targets tt;
  for (int side = 0; side < 2; ++side) {
    out.feet[2 + side] = foot_at(2 + side, t);
    tt.sole[side] = out.feet[2 + side].sole;
    tt.foot_yaw[side] = out.feet[2 + side].yaw;
  }
  // It sinks and goes back under its partner as that one pushes off and flies to it (sinking
  // with its hips over its feet it would fold its legs too far).
  KeyPosture tk = mix(hs.from[kTailDancer], hs.to[kTailDancer],
                      smooth5((t - f.t_crouch) / (f.t_land - f.t_crouch)));

  // The head dancer's trunk: the jump's pelvis, the stand's trunk.
  KeyPosture hk = mix(hs.from[kHeadDancer], hs.to[kHeadDancer],
                      smooth5((t - hs.t_begin) / (f.t_end - hs.t_begin)));
  hk.pelvis = flight_pelvis(f, hs.from[kHeadDancer].pelvis, hs.to[kHeadDancer].pelvis, t);
  // The jump goes back fast: its windup (the push carries the hips back from the crouch) would
  // first take the belt 0.2 m forward out of the tail dancer's hands, and its absorption as far
  // back into its face. Both are taken out horizontally: the crouch goes straight down, the
  // absorption too.
  {
    const Vec3 windup = (0.5 * (f.t_off - f.t_crouch)) * flat(f.launch_velocity());
    const Vec3 carry = (0.5 * (f.t_absorbed - f.t_land)) * flat(f.landing_velocity());
    const double s = flight_phase(f, t);
    const double off =
        t <= f.t_off ? smooth5((t - f.t_begin) / (f.t_crouch - f.t_begin)) : 1.0 - smooth5(s);
    const double on = t <= f.t_land ? smooth5(s) * (t > f.t_off ? 1.0 : 0.0)
                                    : 1.0 - smooth5((t - f.t_absorbed) / (f.t_end - f.t_absorbed));
    hk.pelvis += off * windup - on * carry;
  }
  const double lean = kCrouchLean * flight_crouch(f, t);
  hk.pelvis_pitch += 0.4 * lean;
  hk.chest_pitch += 0.6 * lean;
  hk.head_pitch -= 0.6 * lean;
  if (head_rules > 0.0) {
    const Vec3 pelvis = hk.pelvis;
    hk.pelvis -= grip_.sit_back(separation, dz) * heading(hk.yaw);
    keep_hips_in_band(hk, plates[0], planner::hip_low(troupe_, kHeadDancer),
                      planner::hip_high(troupe_, kHeadDancer));
    hk.pelvis = pelvis + head_rules * (hk.pelvis - pelvis);
  }
  Pose tail_pose;
  std::array<Transform, kJointCount> tail_world;
  if (on_thighs) {
    // The tail dancer's legs first: the head dancer's feet ride on its thighs.
    pose_tail_legs(tail, tk, tt, tail_pose, tail_world);
    for (int side = 0; side < 2; ++side) {
      FootState& foot = out.feet[side];
      foot.planted = false;
      foot.plant = -1;
      foot.yaw = hs.foot_yaw[side];
      foot.sole = sole_on_thigh(head, tail, tail_world, side, foot.yaw);
    }
  } else {
    for (int side = 0; side < 2; ++side) {
      FootState& foot = out.feet[side];
      foot = foot_at(side, t);
      if (t <= f.t_off) continue;
      const double s = flight_phase(f, t);
      foot.planted = false;
      foot.plant = -1;
      foot.sole = flight_sole(f, side, t);
      foot.yaw = f.yaw_from[side] + smooth5(s) * (f.yaw_to[side] - f.yaw_from[side]);
      foot.relax = smooth5(s / 0.22) * smooth5((1.0 - s) / 0.22);
    }
  }

  // The head dancer: pelvis constraint, hip guard, legs, hands on the (raised) lion head.
  Targets ht;
  for (int side = 0; side < 2; ++side) {
    ht.sole[side] = out.feet[side].sole;
    ht.foot_yaw[side] = out.feet[side].yaw;
    ht.relax[side] = out.feet[side].relax;
  }
  constrain_pelvis(head, hk, ht.sole, ht.foot_yaw, ht.relax, {0.0, 0.0});
  guard_hips(head, hk, ht.sole, ht.foot_yaw);
  Transform prop = lion_head(head, hk, beats, rhythm_.exaggeration);
  prop.translation.z += lift * kLionHeadLift * head.scale();
  prop.rotation = prop.rotation * rot_y(-lift * kLionHeadTilt);
  head_arm_targets(head, hk, prop, ht);
  std::array<double, 2> heel{};
  out.unreached_by[0] = pose_dancer(head, hk, ht, out.pose[0], out.world[0], heel);
  out.heel_raise[0] = heel[0];
  out.heel_raise[1] = heel[1];

  // The grips: the belt, then the back of the thighs.
  std::array<Vec3, 2> grips = grip_points(head, tail, out.world[0][kPelvis]);
  if (to_thighs > 0.0) {
    const std::array<Vec3, 2> thighs = thigh_grips(head, tail, out.world[0], hk.yaw);
    for (int side = 0; side < 2; ++side)
      grips[side] = lerp(grips[side], thighs[side], to_thighs);
  }

  // The tail dancer: before the landing its hips and trunk still go to the belt (fading out).
  if (!on_thighs) {
    const PelvisBounds legs =
        constrain_pelvis(tail, tk, tt.sole, tt.foot_yaw, tt.relax, {0.0, 0.0});
    if (tail_rules > 0.0) {
      KeyPosture ruled = tk;
      hips_to_the_belt(tail, ruled, grips, plates[1], planner::hip_low(troupe_, kTailDancer),
                       planner::hip_high(troupe_, kTailDancer), legs,
                       hip_room(tail, ruled, tt.sole, tt.foot_yaw));
      fit_tail_trunk(tail, ruled, grips, hip_room(tail, ruled, tt.sole, tt.foot_yaw));
      tk = mix(tk, ruled, tail_rules);
    }
    guard_hips(tail, tk, tt.sole, tt.foot_yaw);
  }
  tail_arm_targets(tail, tk, grips, body_capsules(head, out.world[0]), tt, out.grip_gap);
  out.unreached_by[1] = pose_dancer(tail, tk, tt, out.pose[1], out.world[1], heel);
  out.heel_raise[2] = heel[0];
  out.heel_raise[3] = heel[1];
  out.unreached = out.unreached_by[0] + out.unreached_by[1];

  out.anchors = costume_anchors(tail, out.world, prop, grips);
  return out;
}

ThighContact thigh_contact(const Performance& perf, const DancerPoses& pose, double t) {
  const HighStand* hs = perf.high_stand();
  ThighContact c;
  if (!hs || t < hs->flight.t_land) return c;
  c.on = true;
  const Body tail = body_capsules(perf.skeleton(kTailDancer), pose.world[kTailDancer]);
  for (int side = 0; side < 2; ++side) {
    const Transform& ankle = pose.world[kHeadDancer][side == 0 ? kLAnkle : kRAnkle];
    double nearest = kInf;
    for (const Vec3& p : sole_points(perf.skeleton(kHeadDancer), ankle)) {
      for (int part : {kPartLThigh, kPartRThigh, kPartLShank, kPartRShank}) {
        const Capsule& cap = tail[part];
        const double d = segment_distance(p, p, cap.a, cap.b) - cap.radius;
        c.penetration = std::max(c.penetration, -d);
        if (part == (side == 0 ? kPartLThigh : kPartRThigh)) nearest = std::min(nearest, d);
      }
    }
    c.gap = std::max(c.gap, nearest);
  }
  return c;
}

}  // namespace liondance::anim
