// Where the feet and the trunk are in time: the swing of a stepping foot over the piles, the
// feet riding a jump's flight, and the trunk's blend between the keys with the stepping or
// jumping dancer's own motion on top (docs/anim.md, "Swing curves", "Jumps", "Actions").

#include <algorithm>
#include <cmath>

#include "anim/performance.h"
#include "anim/posture.h"

namespace liondance::anim {

using namespace posture;

namespace {

constexpr double kDip = 0.03;   // pelvis dip during a step, metres per exaggeration
constexpr double kSway = 0.03;  // pelvis shift onto the support foot, per exaggeration
constexpr double kSwayRoll = 3.0 * kDegree;
constexpr double kStepPitch = 3.0 * kDegree;
constexpr double kLiftExtra = 0.04;   // extra swing lift per unit exaggeration, metres
constexpr double kOwnLift = 0.06;     // lift above its own two plates when nothing is between
constexpr double kPelvisLate = 0.65;  // a step's pelvis height change takes this share of it
// A swinging foot at least this x leg length under its hip; more on a step down or over another
// pile, where the foot stays high while the pelvis sinks (less folded the hip past its range).
constexpr double kSwingDrop = 0.40;
constexpr double kSwingDropHigh = 0.50;
constexpr double kStepDown = 0.10;     // metres down that make a step a step down
constexpr double kRelaxSpan = 0.22;    // swing phase over which the free foot's ankle relaxes
constexpr double kTravelBegin = 0.05;  // swing phase where horizontal travel starts
constexpr double kTravelSpan = 0.9;
constexpr double kRiseMin = 0.12;               // fastest rise / fall, as a fraction of the swing
constexpr double kCrouchLean = 18.0 * kDegree;  // a jump's crouch leans the trunk this far
// A planted foot pivots over this part of a move: after its partner lifts, before it lands.
constexpr double kPivotBegin = 0.15;
constexpr double kPivotEnd = 0.7;

// u with smooth5(u) = y, y in [0, 1] (bisection: smooth5 is increasing).
double smooth5_inverse(double y) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (smooth5(mid) < y ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// Swings: the corridor under each step and the height the sole crosses at; the flights' feet
// turn from their take-off to their landing headings.
void Performance::build_swings() {
  swings_.clear();
  for (std::size_t i = 0; i < transitions_.size(); ++i) {
    Transition& tr = transitions_[i];
    if (tr.kind != planner::MoveKind::kStep) {
      for (int d = 0; d < 2; ++d) {
        if (tr.flight[d] < 0) continue;
        Flight& f = flights_[tr.flight[d]];
        f.path = flight_path(i, d);  // the airtime and the times stay the timing's
        shape_flight(f);
        for (int side = 0; side < 2; ++side) {
          f.yaw_from[side] = stand_yaw(i, 2 * d + side);
          f.yaw_to[side] = wrap_near(stand_yaw(i + 1, 2 * d + side), f.yaw_from[side]);
        }
      }
      continue;
    }
    const int leg = tr.leg;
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
    w.sole_from = stand_sole(i, leg);
    w.sole_to = b.sole;
    w.yaw_from = stand_yaw(i, leg);
    w.yaw_to = wrap_near(b.yaws.front(), w.yaw_from);
    // Corridor: plates within (plate radius + the sole's half diagonal + 5 cm) of the
    // straight line between the two plate centres, seen from above.
    const double half_diag =
        0.5 * std::sqrt(s.foot_length() * s.foot_length() + s.foot_width() * s.foot_width());
    auto under_sole = [&](std::size_t p) { return piles_[p].radius + half_diag + 0.05; };
    const Vec3 ab = flat(w.sole_to - w.sole_from);
    const double ab2 = dot(ab, ab);
    w.highest = std::max(w.sole_from.z, w.sole_to.z);
    double h_first = 1.0, h_last = 0.0;  // horizontal progress over the first / last corridor plate
    for (std::size_t p = 0; p < piles_.size(); ++p) {
      if (p == a.pile || p == b.pile) continue;
      const Vec3 c{piles_[p].x, piles_[p].y, 0.0};
      const Vec3 ac = c - flat(w.sole_from);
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
      // step down it starts down once it has left its own plate (held up, it kept the hip over
      // the lower support foot too high); on a step up it is still rising until it comes over
      // the plate it goes to.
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
    tr.swing = int(swings_.size());
    swings_.push_back(std::move(w));
  }
}

KeyPosture Performance::blended(int d, Located at, double t, bool raw) const {
  if (steps() == 0) return keys_[0][d];
  const KeyPosture& k0 = keys_[at.step][d];
  const KeyPosture& k1 = keys_[at.step + 1][d];
  KeyPosture k = mix(k0, k1, smooth5(at.u));
  const Transition& tr = transitions_[at.step];
  if (tr.kind != planner::MoveKind::kStep) {
    // A jumping dancer's pelvis crouches, flies and absorbs; its trunk leans into the crouch.
    if (tr.flight[d] < 0) return k;
    const Flight& f = flights_[tr.flight[d]];
    // From the stance the grip model holds to the one it holds next.
    const bool held = !raw && !held_.empty();
    k.pelvis = flight_pelvis(f, held ? held_[at.step][d] : k0.pelvis,
                             held ? held_[at.step + 1][d] : k1.pelvis, t);
    const double lean = kCrouchLean * flight_crouch(f, t);
    k.pelvis_pitch += 0.4 * lean;
    k.chest_pitch += 0.6 * lean;
    k.head_pitch -= 0.6 * lean;
    return k;
  }
  // The pelvis rises early on a step up and sinks late on a step down, so that the free foot
  // has room under the hip while it is high (raise the leg, move the pelvis, lower the leg).
  // (sinking ends by the landing, 1 - settle).
  const double land = 1.0 - rhythm_.settle;
  const double sz = k1.pelvis.z > k0.pelvis.z
                        ? smooth5(at.u / kPelvisLate)
                        : smooth5((at.u - (land - kPelvisLate)) / kPelvisLate);
  k.pelvis.z = k0.pelvis.z + sz * (k1.pelvis.z - k0.pelvis.z);
  // The stepping dancer: dip, shift onto the support foot, lean over it.
  const Swing& w = swings_[tr.swing];
  if (dancer_of_leg(w.leg) == d) {
    const double b = bump3(at.u) * rhythm_.exaggeration;
    const int support = w.leg ^ 1;
    const Vec3 to_support = normalize(flat(stand_sole(at.step, support) - w.sole_from), {0, 0, 0});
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
    const Transition& tr = transitions_[at.step];
    config = at.step;
    const bool moves = configurations_[at.step + 1][leg] != configurations_[at.step][leg];
    if (moves && tr.kind == planner::MoveKind::kStep) {
      const Swing& w = swings_[tr.swing];
      const double v = w.t_land > w.t_lift ? (t - w.t_lift) / (w.t_land - w.t_lift) : 1.0;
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
        f.swing = tr.swing;
        f.sole = p;
        f.yaw = w.yaw_from + h * (w.yaw_to - w.yaw_from);
        f.relax = smooth5(v / kRelaxSpan) * smooth5((1.0 - v) / kRelaxSpan);
        return f;
      }
    } else if (moves) {
      const int flight = tr.flight[dancer_of_leg(leg)];
      const Flight& fl = flights_[flight];
      if (t >= fl.t_land) config = at.step + 1;
      if (t > fl.t_off && t < fl.t_land) {
        const int side = leg % 2;
        const double s = flight_phase(fl, t);
        f.planted = false;
        f.plant = -1;
        f.flight = flight;
        f.sole = flight_sole(fl, side, t);
        f.yaw = fl.yaw_from[side] + smooth5(s) * (fl.yaw_to[side] - fl.yaw_from[side]);
        f.relax = smooth5(s / kRelaxSpan) * smooth5((1.0 - s) / kRelaxSpan);
        return f;
      }
    } else {
      // Planted through the move: the foot pivots on its ball from this configuration's heading
      // to the next's while the lion turns.
      f.plant = plant_of_[config][leg];
      const Plant& p = plants_[f.plant];
      const double from = p.yaws[config - p.first], to = p.yaws[config + 1 - p.first];
      f.yaw = from == to
                  ? from
                  : from + smooth5((at.u - kPivotBegin) / (kPivotEnd - kPivotBegin)) * (to - from);
      f.sole = plant_sole(p, f.yaw);
      return f;
    }
  }
  f.plant = plant_of_[config][leg];
  f.sole = stand_sole(config, leg);
  f.yaw = stand_yaw(config, leg);
  return f;
}

}  // namespace liondance::anim
