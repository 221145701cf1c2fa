// Key postures: the posture rule per configuration (pelvis first, trunk from the stance), the
// grid search over its free parameters that chooses each key, and the feet's headings
// (docs/anim.md, "Posture rules").

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "anim/body.h"
#include "anim/ik.h"
#include "anim/performance.h"
#include "anim/posture.h"

namespace liondance::anim {

using namespace posture;

namespace {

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
constexpr double kHeelComfort = 20.0 * kDegree;  // search: heel raises above this cost
// Per dancer, what (heel raise - kHeelComfort)^2 costs in the key search: the tail dancer's back
// heel rises as it leans to the waist, so its raise costs a tenth; with a tenth the head
// dancer's legs overstretched mid-step.
constexpr std::array<double, 2> kHeelWeight{1e3, 1e2};
constexpr double kClearanceSearch = 0.04;  // tail posture search: body distance kept
constexpr int kSearchPasses = 2;
// A key whose best candidate leaves the tail dancer's hands this far short of the waist (at
// any moment scored) tries a wider grid of candidates.
constexpr double kWideSearchGap = 0.001;
// The rate at which the searches check a performance (the key search's check, the foot yaws'
// refinement): the quality report's; at half of it a sample past a range went unseen.
constexpr double kCheckRate = 96.0;
// The least spacing (share of a step) between two moments the key search's check adds.
constexpr double kKeyCheckSpacing = 0.05;
constexpr double kRefineMargin = 0.3;  // seconds checked before landing and after lifting

// Foot yaw: each plant's heading is chosen once, at landing, for the whole plant interval.
// Candidates: the rule's yaw (mean lion heading + turn-out) turned outwards by delta in
// kYawCandidates. Cost of a candidate: over every configuration the plant stands in, the leg
// posed at the plain rule's key (pelvis constraint applied; the other feet at their current
// yaws), sum over the hip's and ankle's DOFs of (excess beyond 80% of the half range)^2,
// + kYawPreference delta^2. The smallest cost wins (the first on ties: deterministic).
constexpr double kYawCandidates[] = {0.0,  5.0,  -5.0, 10.0, -10.0, 15.0, -15.0, 20.0,
                                     25.0, 30.0, 35.0, 40.0, 45.0,  50.0, 55.0,  60.0};
constexpr double kYawPreference = 0.02;  // per rad^2
// A foot always sharing its plate keeps its toes parallel to its partner's (its yaw is unused).
constexpr double kNoTurn[] = {0.0};
// Whether the plant stands beside its partner's plate at some moment (its yaw is used there).
bool stands_alone(const Plant& p, const std::vector<planner::Configuration>& q) {
  for (std::size_t k = 0; k < p.yaws.size(); ++k)
    if (q[p.first + k][p.leg] != q[p.first + k][p.leg ^ 1]) return true;
  return false;
}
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
    for (double delta_deg : stands_alone(plants_[p], configurations_)
                                ? std::span<const double>(kYawCandidates)
                                : std::span<const double>(kNoTurn)) {
      const double delta = delta_deg * kDegree;
      plants_[p].yaw = base[p] + outward * delta;
      settle_plant(plants_[p]);
      double cost = kYawPreference * delta * delta;
      for (std::size_t i = 0; i < n; ++i) {
        if (plant_of_[i][leg] != int(p)) continue;
        KeyPosture k = rule_key(i, d, 40.0 * kDegree, 0.0, 0.0);
        std::array<Vec3, 2> sole;
        std::array<double, 2> yaw{};
        for (int f = 0; f < 2; ++f) {
          sole[f] = stand_sole(i, 2 * d + f);
          yaw[f] = stand_yaw(i, 2 * d + f);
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
    settle_plant(plants_[p]);
  }
  return base;
}

// Second look at the foot yaws, with the keys built: a plant whose leg still leaves its joint
// ranges while it stands (sampled at kCheckRate, check_rate, inside check_span, from
// kRefineMargin before landing to as long after lifting; at a slower check rate the margin
// grows with it) tries every candidate turn again, scored with the real pose_at over that
// interval: 1 per DOF-sample of that dancer out of range + the leg's squared excess beyond 80%
// of its half ranges + kYawPreference delta^2; the swings are rebuilt after each change.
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
    for (double delta_deg : stands_alone(plants_[p], configurations_)
                                ? std::span<const double>(kYawCandidates)
                                : std::span<const double>(kNoTurn)) {
      const double delta = delta_deg * kDegree;
      plants_[p].yaw = rule_yaw[p] + outward * delta;
      settle_plant(plants_[p]);
      build_swings();
      const double c = cost(false) + kYawPreference * delta * delta;
      if (c < best) {
        best = c;
        chosen = plants_[p].yaw;
      }
    }
    plants_[p].yaw = chosen;
    settle_plant(plants_[p]);
    build_swings();
  }
}

// The trunk of dancer d in configuration i; the tail's bend, forward shift and extra dip
// are free parameters (the head dancer's are fixed).
KeyPosture Performance::rule_key(std::size_t i, int d, double bend, double shift,
                                 double dip) const {
  const double ex = rhythm_.exaggeration;
  const Skeleton& s = skeletons_[d];
  const std::array<Vec3, 2> sole{stand_sole(i, 2 * d), stand_sole(i, 2 * d + 1)};
  const std::array<double, 2> yaw{stand_yaw(i, 2 * d), stand_yaw(i, 2 * d + 1)};
  KeyPosture k;
  k.yaw = facing_[i];
  const Vec3 f = heading(k.yaw), left{-f.y, f.x, 0.0};
  const Vec3 dv = sole[0] - sole[1];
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
      flat(w_left * ankle_for(s, sole[0], yaw[0]) + (1.0 - w_left) * ankle_for(s, sole[1], yaw[1]));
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
      const Vec3 a = ankle_for(s, sole[side], yaw[side]);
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
  auto length = [&](std::size_t step) { return step_begin(step + 1) - step_begin(step); };
  bool both_sides = false;                    // second pass: the step leaving the key is scored too
  std::vector<std::vector<double>> extra(n);  // the check's moments, per key (below)
  auto moments = [&](std::size_t i) {
    std::vector<double> ts{step_begin(i)};
    for (double u : {0.1, 0.25, 0.4, 0.5, 0.55, 0.7, 0.85, 0.95}) {
      if (i > 0) ts.push_back(step_begin(i - 1) + u * length(i - 1));
      if (both_sides && i + 1 < n) ts.push_back(step_begin(i) + u * length(i));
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

  // Provisional keys (the plain rules) so that pose_at works during the search; the jumps fly
  // between the stances they hold, kept up to date as each key changes.
  for (std::size_t i = 0; i < n; ++i) {
    keys_[i][kHeadDancer] = trunk(i, kHeadDancer, 0.0, 0.0, 0.0);
    keys_[i][kTailDancer] = trunk(i, kTailDancer, 40.0 * kDegree, 0.0, 0.0);
  }
  hold_keys();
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
          hold_key(i);
          const double cost = score(i, kHeadDancer).cost + 10.0 * (dip * dip + shift * shift);
          if (cost < best) {
            best = cost;
            chosen = keys_[i][kHeadDancer];
          }
        }
      keys_[i][kHeadDancer] = chosen;
      hold_key(i);
    }
    // Tail dancer: how far it bends forward, how far its pelvis leans ahead of its feet, how much
    // lower it sits; hands within easy reach of the waist, every part clear of the head dancer.
    // Standing taller (dip -0.05) lets it reach a partner standing higher; the bodies, closest
    // mid-step (the stepping dancer's weight shift), are scored at u = 0.5 for it.
    const double tk = skeletons_[kTailDancer].scale();
    for (std::size_t i = 0; i < n; ++i) {
      if (!which[i]) continue;
      double best = kInf, best_gap = 0.0;
      KeyPosture chosen = keys_[i][kTailDancer];
      auto tail_try = [&](double bend, double shift, double dip) {
        keys_[i][kTailDancer] = trunk(i, kTailDancer, bend, shift * tk, dip * tk);
        hold_key(i);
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
      // ... or upright, reaching up to a partner standing much higher.
      if (best_gap > kWideSearchGap)
        for (double dip : {0.0, -0.05, -0.1})
          tail_try(0.0, 0.0, dip);
      keys_[i][kTailDancer] = chosen;
      hold_key(i);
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
      if (t - last < kKeyCheckSpacing * length(step)) continue;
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

}  // namespace liondance::anim
