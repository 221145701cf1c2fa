// Sampling a performance and measuring its feet, bodies and smoothness.

#include "anim/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "anim/body.h"
#include "anim/high_stand.h"

namespace liondance::anim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The sole as a level rectangle: centre, axes and half extents.
struct Sole {
  Vec3 centre;
  Vec3 fx, fy;
  double hx, hy;
  double bottom;  // lowest corner
};

Sole sole_of(const Skeleton& s, const Transform& ankle) {
  Sole r;
  r.centre = ankle.apply(s.sole_centre_offset());
  r.fx = normalize(rotate(ankle.rotation, {1, 0, 0}));
  r.fy = normalize(rotate(ankle.rotation, {0, 1, 0}));
  r.hx = 0.5 * s.foot_length();
  r.hy = 0.5 * s.foot_width();
  r.bottom = kInf;
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0})
      r.bottom = std::min(r.bottom, (r.centre + a * r.hx * r.fx + b * r.hy * r.fy).z);
  return r;
}

// Horizontal distance from a pile's axis to the sole rectangle seen from above (0 inside). A
// pitched sole (a raised heel, a swinging foot) covers a parallelogram, not its full rectangle.
double plan_distance(const Sole& s, const planner::Pile& p) {
  std::array<Vec3, 4> c;
  int n = 0;
  for (double a : {-1.0, 1.0})
    for (double b : {-a, a}) {  // round the rectangle
      c[n] = s.centre + a * s.hx * s.fx + b * s.hy * s.fy;
      c[n].z = 0.0;
      ++n;
    }
  const Vec3 q{p.x, p.y, 0.0};
  bool inside = true;
  double side = 0.0, nearest = kInf;
  for (int i = 0; i < 4; ++i) {
    const Vec3 e = c[(i + 1) % 4] - c[i], w = q - c[i];
    const double turn = e.x * w.y - e.y * w.x;
    if (turn != 0.0) {
      if (side == 0.0) side = turn;
      if ((turn > 0.0) != (side > 0.0)) inside = false;
    }
    const double t = dot(e, e) > 0.0 ? std::clamp(dot(w, e) / dot(e, e), 0.0, 1.0) : 0.0;
    nearest = std::min(nearest, length(w - t * e));
  }
  return inside && side != 0.0 ? 0.0 : nearest;
}

// How far inside a pile's plate the sole reaches seen from above (radius - plan distance);
// <= 0 when it is not over the plate.
double over_pile(const Sole& sole, const planner::Pile& pile) {
  if (std::hypot(pile.x - sole.centre.x, pile.y - sole.centre.y) > pile.radius + 0.3) return 0.0;
  return pile.radius - plan_distance(sole, pile);
}

// Whether two soles overlap seen from above (separating axes of the two rectangles).
bool soles_overlap(const Sole& a, const Sole& b) {
  auto corners = [](const Sole& s) {
    std::array<Vec3, 4> c;
    int n = 0;
    for (double x : {-1.0, 1.0})
      for (double y : {-1.0, 1.0})
        c[n++] = s.centre + x * s.hx * s.fx + y * s.hy * s.fy;
    return c;
  };
  const std::array<Vec3, 4> ca = corners(a), cb = corners(b);
  for (const Vec3 axis : {a.fx, a.fy, b.fx, b.fy}) {
    const Vec3 n = normalize(Vec3{axis.x, axis.y, 0.0});
    double a_lo = kInf, a_hi = -kInf, b_lo = kInf, b_hi = -kInf;
    for (const Vec3& c : ca)
      a_lo = std::min(a_lo, dot(c, n)), a_hi = std::max(a_hi, dot(c, n));
    for (const Vec3& c : cb)
      b_lo = std::min(b_lo, dot(c, n)), b_hi = std::max(b_hi, dot(c, n));
    if (a_hi < b_lo || b_hi < a_lo) return false;
  }
  return true;
}

// Depth of one sole in the ground or a pile (0 when clear).
double sole_penetration(const Sole& sole, const planner::Piles& piles) {
  double deepest = std::max(0.0, -sole.bottom);  // the ground
  for (const planner::Pile& pile : piles)
    if (const double inside = over_pile(sole, pile); inside > 0.0)
      deepest = std::max(deepest, std::min(pile.height - sole.bottom, inside));
  return deepest;
}

}  // namespace

double JerkTracker::add(const DancerPoses& p, double dt) {
  auto& slot = ring_[count_ % 4];
  for (int d = 0; d < 2; ++d)
    for (int j = 0; j < kJointCount; ++j)
      slot[d * kJointCount + j] = p.world[d][j].translation;
  ++count_;
  if (count_ < 4) return 0.0;
  const auto& a = ring_[(count_ - 4) % 4];
  const auto& b = ring_[(count_ - 3) % 4];
  const auto& c = ring_[(count_ - 2) % 4];
  const auto& e = ring_[(count_ - 1) % 4];
  double latest = 0.0;
  for (int j = 0; j < 2 * kJointCount; ++j) {
    const Vec3 jerk = (1.0 / (dt * dt * dt)) * (e[j] - 3.0 * c[j] + 3.0 * b[j] - a[j]);
    latest = std::max(latest, length(jerk));
  }
  max_ = std::max(max_, latest);
  return latest;
}

double foot_penetration(const Performance& perf, const DancerPoses& p) {
  double deepest = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    const int d = dancer_of_leg(leg);
    const Sole sole = sole_of(perf.skeleton(d), p.world[d][leg % 2 == 0 ? kLAnkle : kRAnkle]);
    deepest = std::max(deepest, sole_penetration(sole, perf.piles()));
  }
  return deepest;
}

QualityReport measure_quality(const Performance& perf, const QualityOptions& options) {
  if (!(options.fps > 0.0) || options.oversample < 1)
    throw std::invalid_argument("measure_quality: fps must be > 0 and oversample >= 1");
  QualityReport r;
  r.fps = options.fps;
  r.oversample = options.oversample;
  r.seconds = perf.duration();
  r.min_swing_clearance_m = kInf;
  r.min_body_distance_m = kInf;
  const CheckSpan span = perf.check_span();
  r.sampled_seconds = span.seconds;
  r.rate = perf.check_rate(options.fps * options.oversample);
  const double dt = 1.0 / r.rate;
  r.samples = frame_count(span.seconds, r.rate);
  const auto& piles = perf.piles();
  JerkTracker jerk;
  double worst_excess = 0.0;
  int grip_off = 0;  // samples with the hands off the waist

  for (int i = 0; i < r.samples; ++i) {
    const double t = span.begin + std::min(i * dt, span.seconds);
    const DancerPoses p = perf.pose_at(t);
    r.ik_failures += p.unreached;
    r.max_grip_gap_mm = std::max(r.max_grip_gap_mm, 1e3 * p.grip_gap);
    if (QualityReport::hands_off_waist(p)) ++grip_off;

    // Feet: slide, plates, penetration, clearance
    for (int leg = 0; leg < 4; ++leg) {
      const int d = dancer_of_leg(leg);
      const Skeleton& s = perf.skeleton(d);
      const int ankle = leg % 2 == 0 ? kLAnkle : kRAnkle;
      const Sole sole = sole_of(s, p.world[d][ankle]);
      const FootState& f = p.feet[leg];
      if (f.planted) {
        const Plant& plant = perf.plants()[f.plant];
        const planner::Pile& pile = piles[plant.pile];
        // The lock: the toe edge's middle, which stays while the foot pivots; with the heel
        // down the whole sole, at the heading it has pivoted to.
        const Vec3 toe = p.world[d][ankle].apply(toe_offset(s));
        r.planted_slide_mm = std::max(r.planted_slide_mm, 1e3 * distance(toe, plant.toe));
        if (p.heel_raise[leg] == 0.0)
          r.planted_slide_mm = std::max(r.planted_slide_mm, 1e3 * distance(sole.centre, f.sole));
        r.max_heel_raise_deg = std::max(r.max_heel_raise_deg, p.heel_raise[leg] / kDegree);
        // From where the plant places it: the plate centre, or beside its partner on a shared
        // plate (a pivot moves it about the toe).
        r.plate_offset_mm = std::max(
            r.plate_offset_mm,
            1e3 * std::hypot(sole.centre.x - plant.place.x, sole.centre.y - plant.place.y));
        bool outside = false;
        for (double a : {-1.0, 1.0})
          for (double b : {-1.0, 1.0}) {
            const Vec3 c = sole.centre + a * sole.hx * sole.fx + b * sole.hy * sole.fy;
            outside |= std::hypot(c.x - pile.x, c.y - pile.y) > pile.radius + 1e-9;
          }
        r.sole_outside_plate += outside;
      }
      r.penetration_mm = std::max(r.penetration_mm, 1e3 * sole_penetration(sole, piles));
      if (f.planted) continue;
      if (f.swing < 0 && f.flight < 0) continue;  // on the partner's thighs: below
      // A swinging foot over plates other than its own two; a flying one over any but its
      // dancer's take-off and landing plates.
      auto own = [&](std::size_t k) {
        if (f.swing >= 0) {
          const Swing& w = perf.swings()[f.swing];
          return k == w.from || k == w.to;
        }
        const Flight& fl = perf.flights()[f.flight];
        return k == fl.from[0] || k == fl.from[1] || k == fl.to[0] || k == fl.to[1];
      };
      for (std::size_t k = 0; k < piles.size(); ++k)
        if (!own(k) && over_pile(sole, piles[k]) > 0.0)
          r.min_swing_clearance_m =
              std::min(r.min_swing_clearance_m, sole.bottom - piles[k].height);
    }
    // Both feet of a dancer on one plate: their soles side by side, never overlapping.
    for (int d = 0; d < 2; ++d) {
      const FootState& a = p.feet[2 * d];
      const FootState& b = p.feet[2 * d + 1];
      if (!a.planted || !b.planted) continue;
      if (perf.plants()[a.plant].pile != perf.plants()[b.plant].pile) continue;
      const Skeleton& s = perf.skeleton(d);
      r.soles_overlapping +=
          soles_overlap(sole_of(s, p.world[d][kLAnkle]), sole_of(s, p.world[d][kRAnkle]));
    }

    // Joint limits
    for (int d = 0; d < 2; ++d)
      for (const LimitViolation& v : check_limits(p.pose[d])) {
        ++r.limit_violations;
        const double excess = std::max(v.min - v.value, v.value - v.max);
        if (excess > worst_excess) {
          worst_excess = excess;
          r.worst_limit_dof = std::string(d == 0 ? "head:" : "tail:") + dof_name(v.joint, v.axis);
        }
      }

    // Bodies
    const BodyContact c = body_distance(body_capsules(perf.skeleton(0), p.world[0]),
                                        body_capsules(perf.skeleton(1), p.world[1]));
    if (c.distance < r.min_body_distance_m) {
      r.min_body_distance_m = c.distance;
      r.closest_parts =
          std::string("head:") + body_part_name(c.part_a) + " / tail:" + body_part_name(c.part_b);
    }
    if (const ThighContact on = thigh_contact(perf, p, t); on.on) {
      ++r.thigh_samples;
      r.thigh_penetration_mm = std::max(r.thigh_penetration_mm, 1e3 * on.penetration);
      r.thigh_gap_mm = std::max(r.thigh_gap_mm, 1e3 * on.gap);
    }
    jerk.add(p, dt);
  }
  r.worst_limit_excess_deg = worst_excess / kDegree;
  r.interpenetration_mm = std::max(0.0, -1e3 * r.min_body_distance_m);
  r.max_joint_jerk = jerk.max();

  // Dimensionless jerk of each swing, sampled finely.
  double sum = 0.0;
  for (const Swing& w : perf.swings()) {
    const int n = 400;
    const double T = w.t_land - w.t_lift, h = T / n;
    std::vector<Vec3> x(n + 1);
    for (int i = 0; i <= n; ++i)
      x[i] = perf.foot_at(w.leg, w.t_lift + i * h).sole;
    double path = 0.0, integral = 0.0;
    for (int i = 0; i < n; ++i)
      path += distance(x[i + 1], x[i]);
    for (int i = 0; i + 3 <= n; ++i) {
      const Vec3 j = (1.0 / (h * h * h)) * (x[i + 3] - 3.0 * x[i + 2] + 3.0 * x[i + 1] - x[i]);
      integral += dot(j, j) * h;
    }
    const double dj = path > 0.0 ? integral * std::pow(T, 5.0) / (path * path) : 0.0;
    r.max_dimensionless_jerk = std::max(r.max_dimensionless_jerk, dj);
    sum += dj;
  }
  if (!perf.swings().empty()) r.mean_dimensionless_jerk = sum / double(perf.swings().size());
  if (r.samples > 0) r.grip_off_fraction = double(grip_off) / double(r.samples);
  return r;
}

std::string describe(const QualityReport& r) {
  std::string out;
  char line[256];
  auto add = [&](const char* fmt, auto... args) {
    std::snprintf(line, sizeof line, fmt, args...);
    out += line;
    out += '\n';
  };
  add("samples: %d over %.3f s (%.1f fps x %d)", r.samples, r.seconds, r.fps, r.oversample);
  if (r.rate < r.fps * r.oversample)
    add("  at %.4g per second: below 60 bpm a beat is sampled as at 60 bpm", r.rate);
  if (r.sampled_seconds < r.seconds)
    add("  sampled %.3f s of them: the standing before the first step and after the last repeats "
        "every beat",
        r.sampled_seconds);
  add("planted-foot slide: %.4f mm (largest heel raise %.1f deg)", r.planted_slide_mm,
      r.max_heel_raise_deg);
  add("planted sole off plate centre: %.4f mm; corners off the plate: %d", r.plate_offset_mm,
      r.sole_outside_plate);
  add("foot penetration (piles, ground): %.4f mm", r.penetration_mm);
  add("soles overlapping on a shared plate: %d", r.soles_overlapping);
  add("lowest swing or flight over another plate: %.4f m", r.min_swing_clearance_m);
  add("IK reach failures: %d", r.ik_failures);
  add("joint-limit violations: %d (worst %.3f deg %s)", r.limit_violations,
      r.worst_limit_excess_deg, r.worst_limit_dof.c_str());
  add("closest approach of the dancers: %.4f m (%s); interpenetration %.4f mm",
      r.min_body_distance_m, r.closest_parts.c_str(), r.interpenetration_mm);
  add("tail grip gap: %.2f mm", r.max_grip_gap_mm);
  if (r.thigh_samples > 0)
    add("high stand: %d samples on the thighs, soles %.2f mm into them, %.2f mm above at most",
        r.thigh_samples, r.thigh_penetration_mm, r.thigh_gap_mm);
  add("tail hands off the waist (> 50 mm): %.1f %% of samples", 100.0 * r.grip_off_fraction);
  add("max joint jerk: %.1f m/s^3", r.max_joint_jerk);
  add("dimensionless swing jerk: max %.0f, mean %.0f", r.max_dimensionless_jerk,
      r.mean_dimensionless_jerk);
  if (r.costume_stretch) add("costume stretch: %.4f", *r.costume_stretch);
  return out;
}

}  // namespace liondance::anim
