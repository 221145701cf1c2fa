// The timeline of a performance: when each transition runs (from the rhythm), where each foot
// stands and when (plants), how it crosses (swings), the stance action graph's edges, and the
// trunk's blend between the keys (docs/anim.md, "Rhythm", "Actions", "Swing curves").

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "anim/performance.h"
#include "anim/posture.h"

namespace liondance::anim {

using namespace posture;

namespace {

constexpr double kTurnOut = 15.0 * kDegree;  // toes turned out, each foot
constexpr double kDip = 0.03;                // pelvis dip during a step, metres per exaggeration
constexpr double kSway = 0.03;               // pelvis shift onto the support foot, per exaggeration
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

double turn_out(int leg) {
  return leg % 2 == 0 ? kTurnOut : -kTurnOut;
}

}  // namespace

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
    swings_.push_back(std::move(w));
  }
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

// Where the trunk and the feet are in time ---------------------------------------------------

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

}  // namespace liondance::anim
