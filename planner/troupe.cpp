#include "planner/troupe.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

namespace liondance::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kLeanSteps = 300;  // the lean scan: 0.3 degrees at a 90 degree maximum

double clamp_to(double x, double lo, double hi) {
  return std::min(std::max(x, lo), hi);
}

// The tail dancer's shoulder for a lean, relative to its hips.
struct Shoulder {
  double ahead;
  double up;
};
Shoulder shoulder(const Troupe& t, double lean) {
  return {t.tail.trunk() * std::sin(lean), t.tail.trunk() * std::cos(lean)};
}

// The hip height in [lo, hi] nearest `rest` from which a shoulder `s` is within `r` of the grip
// vertically (given the horizontal gap dx), or the one nearest the grip's band with its miss.
struct HipChoice {
  double hip;
  double gap;
};
HipChoice choose_hip(double dx, double up, Shoulder s, double r, double lo, double hi,
                     double rest) {
  const double centre = up - s.up;  // hip height putting the shoulder level with the grip
  // A micrometre of slack: the table's edge (where the head dancer's sit-back puts the belt)
  // must hold despite rounding.
  constexpr double kSlack = 1e-6;
  if (std::abs(dx) <= r + kSlack) {
    const double w = std::sqrt(std::max(0.0, r * r - dx * dx)) + kSlack;
    const double band_lo = std::max(lo, centre - w), band_hi = std::min(hi, centre + w);
    if (band_lo <= band_hi) return {clamp_to(rest, band_lo, band_hi), 0.0};
  }
  const double hip = clamp_to(centre, lo, hi);
  return {hip, std::max(0.0, std::hypot(dx, centre - hip) - r)};
}

// The nearest and the farthest grip ahead of the tail dancer's hips it holds at height `up`
// above its plates, its hips in [lo, hi], over every lean: each lean holds an interval of
// distances, and the intervals of neighbouring leans overlap, so their union is one interval.
struct Span {
  double nearest = std::numeric_limits<double>::infinity();
  double farthest = -std::numeric_limits<double>::infinity();
};
Span ahead_span(const Troupe& t, const std::vector<Shoulder>& leans, double up, double lo,
                double hi) {
  const double r = t.reach * t.tail.arm();
  Span span;
  for (const Shoulder& s : leans) {
    const double centre = up - s.up;
    const double v = centre < lo ? lo - centre : centre > hi ? centre - hi : 0.0;
    if (v > r) continue;
    const double w = std::sqrt(r * r - v * v);
    span.nearest = std::min(span.nearest, s.ahead - w);
    span.farthest = std::max(span.farthest, s.ahead + w);
  }
  return span;
}

}  // namespace

LegReach::LegReach(const Troupe& troupe) : enabled_(true) {
  for (int d = 0; d < 2; ++d) {
    const Performer& p = d == 0 ? troupe.head : troupe.tail;
    const double thigh = (Proportions::kHip - Proportions::kKnee) * p.height;
    const double shank = (Proportions::kKnee - Proportions::kAnkle) * p.height;
    shortest_[d] = std::sqrt(thigh * thigh + shank * shank +
                             2.0 * thigh * shank * std::cos(troupe.knee_flexion_max));
    longest_[d] = troupe.stand * p.leg();
  }
}

double LegReach::max_gap(int dancer, double spread) const {
  if (!enabled_) return kInf;
  // Hips midway across: each ankle is spread / 2 to the side. The lower ankle at most
  // `longest` from the hips, the higher at least `shortest`.
  const double side2 = 0.25 * spread * spread;
  const double far2 = longest_[dancer] * longest_[dancer],
               near2 = shortest_[dancer] * shortest_[dancer];
  if (side2 > far2) return -kInf;
  return std::sqrt(far2 - side2) - std::sqrt(std::max(0.0, near2 - side2));
}

double hip_low(const Troupe& troupe, int dancer) {
  const Performer& p = dancer == 0 ? troupe.head : troupe.tail;
  return p.ankle() + (dancer == 0 ? troupe.head_crouch : troupe.crouch) * p.leg();
}
double hip_high(const Troupe& troupe, int dancer) {
  const Performer& p = dancer == 0 ? troupe.head : troupe.tail;
  return p.ankle() + troupe.stand * p.leg();
}

double costume_separation(const Troupe& troupe) {
  return troupe.costume_length - troupe.head_overhang * troupe.head.scale();
}

namespace {

GripPose least_lean(const Troupe& t, double ahead, double up, double lo, double hi, double rest) {
  const double r = t.reach * t.tail.arm();
  GripPose nearest{clamp_to(rest, lo, hi), 0.0, kInf};
  // The hands hold at the first lean that reaches; bisect between it and the last that did not.
  double miss = 0.0;
  for (int i = 0; i <= kLeanSteps; ++i) {
    const double lean = t.lean_max * i / kLeanSteps;
    const Shoulder s = shoulder(t, lean);
    const HipChoice c = choose_hip(ahead - s.ahead, up, s, r, lo, hi, rest);
    if (c.gap == 0.0) {
      if (i == 0) return {c.hip, 0.0, 0.0};
      double a = miss, b = lean;
      HipChoice held = c;
      for (int k = 0; k < 40; ++k) {
        const double m = 0.5 * (a + b);
        const Shoulder sm = shoulder(t, m);
        const HipChoice cm = choose_hip(ahead - sm.ahead, up, sm, r, lo, hi, rest);
        if (cm.gap == 0.0) {
          b = m;
          held = cm;
        } else {
          a = m;
        }
      }
      return {held.hip, b, 0.0};
    }
    miss = lean;
    if (c.gap < nearest.gap) nearest = {c.hip, lean, c.gap};
  }
  return nearest;
}

}  // namespace

GripPose hold_grip(const Troupe& t, double ahead, double up, double lo, double hi, double rest) {
  // First with the hips where the legs want them, leaning as needed; only then crouching or
  // rising within the band.
  const double at_rest = clamp_to(rest, lo, hi);
  const GripPose upright = least_lean(t, ahead, up, at_rest, at_rest, at_rest);
  if (upright.gap == 0.0) return upright;
  return least_lean(t, ahead, up, lo, hi, rest);
}

GripReach::GripReach(const Troupe& t) {
  static std::mutex mutex;
  static std::vector<std::pair<Troupe, std::shared_ptr<const std::vector<Entry>>>> built;
  const std::lock_guard<std::mutex> lock(mutex);
  sit_back_ = t.head_sit_back * t.head.scale();
  for (const auto& [troupe, table] : built)
    if (troupe == t) {
      table_ = table;
      return;
    }
  const int n = int(std::lround((kDzMax - kDzMin) / kDzStep)) + 1;
  auto table = std::make_shared<std::vector<Entry>>(n);
  const double head_lo = hip_low(t, 0), head_hi = hip_high(t, 0);
  const double tail_lo = hip_low(t, 1), tail_hi = hip_high(t, 1);
  const double back = t.grip_back * t.head.scale(), above = t.grip_up * t.head.scale();
  std::vector<Shoulder> leans;
  for (int i = 0; i <= kLeanSteps; ++i)
    leans.push_back(shoulder(t, t.lean_max * i / kLeanSteps));
  constexpr int kHeadSamples = 12;
  for (int i = 0; i < n; ++i) {
    const double dz = kDzMin + i * kDzStep;
    Entry e{-kInf, kInf};  // the worst case over the head dancer's hip heights
    for (int k = 0; k <= kHeadSamples; ++k) {
      const double head_hip = head_lo + (head_hi - head_lo) * k / kHeadSamples;
      const Span span = ahead_span(t, leans, dz + head_hip + above, tail_lo, tail_hi);
      e.min = std::max(e.min, span.nearest + back);
      e.max = std::min(e.max, span.farthest + back);
    }
    if (e.min > e.max) e = {kInf, -kInf};
    (*table)[i] = e;
  }
  table_ = table;
  built.emplace_back(t, std::move(table));
}

double GripReach::max_separation(double dz) const {
  if (!table_) return kInf;
  // The lesser of the two entries around dz: never more than the model allows between them.
  const std::vector<Entry>& t = *table_;
  const double x = (clamp_to(dz, kDzMin, kDzMax) - kDzMin) / kDzStep;
  const std::size_t i = std::min(std::size_t(x), t.size() - 2);
  const double upright = std::min(t[i].max, t[i + 1].max);
  return upright < min_separation(dz) ? upright : upright + sit_back_;
}

double GripReach::sit_back(double separation, double dz) const {
  if (!table_) return 0.0;
  const double upright = max_separation(dz) - sit_back_;
  return clamp_to(separation - upright, 0.0, sit_back_);
}

double GripReach::min_separation(double dz) const {
  if (!table_) return -kInf;
  const std::vector<Entry>& t = *table_;
  const double x = (clamp_to(dz, kDzMin, kDzMax) - kDzMin) / kDzStep;
  const std::size_t i = std::min(std::size_t(x), t.size() - 2);
  return std::max(t[i].min, t[i + 1].min);
}

bool GripReach::holds(double separation, double dz) const {
  return separation <= max_separation(dz) && separation >= min_separation(dz);
}

}  // namespace liondance::planner
