// Ballistic flight of a jumping dancer: the airtime, the pelvis's path from the crouch through
// the parabola to the absorption, and the feet riding with it (docs/anim.md, "Jumps").

#include "anim/flight.h"

#include <algorithm>
#include <cmath>

namespace liondance::anim {

namespace {

constexpr double kAirtimeStep = 0.01;
constexpr double kMaxAirtime = 3.0;
constexpr int kPathSamples = 48;
constexpr double kCorridorMargin = 0.05;  // piles this near the straight path are checked
// The feet leave and land over this long (at most 0.3 of the flight): zero velocity at contact,
// and short enough that a leg at take-off extension stays within reach while its foot follows.
constexpr double kFootBlend = 0.09;
constexpr double kLandingReach = 0.12;     // metres of the pelvis's fall the feet reach over
constexpr double kLandingBlendMin = 0.03;  // seconds: the feet still land without a snap
// The push and the absorption: their length follows from the depth and the speed (the pelvis
// then moves one way only), within these bounds.
constexpr double kPhaseMin = 0.12;
constexpr double kPhaseMax = 0.45;
constexpr double kCrouchMin = 0.30;   // seconds sinking into the crouch, at least
constexpr double kRecoverMin = 0.30;  // and rising to the next key after the absorption

// Quintic Hermite over h from (p0, v0, a0) to (p1, v1, a1) at u in [0, 1].
Vec3 hermite5(Vec3 p0, Vec3 v0, Vec3 a0, Vec3 p1, Vec3 v1, Vec3 a1, double h, double u) {
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  const double h0 = 1.0 - 10.0 * u3 + 15.0 * u4 - 6.0 * u5;
  const double h1 = u - 6.0 * u3 + 8.0 * u4 - 3.0 * u5;
  const double h2 = 0.5 * u2 - 1.5 * u3 + 1.5 * u4 - 0.5 * u5;
  const double h3 = 0.5 * u3 - u4 + 0.5 * u5;
  const double h4 = -4.0 * u3 + 7.0 * u4 - 3.0 * u5;
  const double h5 = 10.0 * u3 - 15.0 * u4 + 6.0 * u5;
  return h0 * p0 + (h * h1) * v0 + (h * h * h2) * a0 + h5 * p1 + (h * h4) * v1 + (h * h * h3) * a1;
}

constexpr Vec3 kDown{0.0, 0.0, -kGravity};

Vec3 ballistic(const FlightPath& p, double airtime, double dt) {
  const double s = dt / airtime;
  Vec3 q = lerp(p.pelvis_off, p.pelvis_land, s);
  q.z += 0.5 * kGravity * dt * (airtime - dt);
  return q;
}

Vec3 velocity_at(const FlightPath& p, double airtime, double dt) {
  Vec3 v = (1.0 / airtime) * (p.pelvis_land - p.pelvis_off);
  v.z += 0.5 * kGravity * (airtime - 2.0 * dt);
  return v;
}

// Foot `side` dt after take-off in a flight of `airtime` (docs/anim.md, "Jumps": riding with
// the pelvis, drawn up by `tuck` mid-flight, blended onto its plates at both ends).
Vec3 sole_at(const FlightPath& p, double airtime, int side, double dt) {
  const double s = clamp01(dt / airtime);
  const Vec3 from = p.sole_from[side] - p.pelvis_off, to = p.sole_to[side] - p.pelvis_land;
  Vec3 attached = ballistic(p, airtime, dt) + lerp(from, to, smooth5(s));
  attached.z += p.tuck * bump3(s);
  const double blend = std::min(kFootBlend, 0.3 * airtime);
  // A fast descent closes on the plate quickly: the feet reach for it only over the last
  // kLandingReach of the fall, or the legs would be stretched past their length holding them
  // there while the pelvis is still coming down.
  const double falling = std::max(0.0, -velocity_at(p, airtime, airtime).z);
  const double land_blend =
      std::clamp(kLandingReach / std::max(falling, 1e-9), kLandingBlendMin, blend);
  const double w_off = smooth5(dt / blend), w_land = smooth5((airtime - dt) / land_blend);
  return attached + (1.0 - w_off) * (p.sole_from[side] - attached) +
         (1.0 - w_land) * (p.sole_to[side] - attached);
}

bool on_list(const std::array<planner::PileIndex, 2>& list, std::size_t p) {
  return list[0] == p || list[1] == p;
}

}  // namespace

Vec3 Flight::launch_velocity() const {
  return velocity_at(path, airtime(), 0.0);
}
Vec3 Flight::landing_velocity() const {
  return velocity_at(path, airtime(), airtime());
}

double flight_airtime(const FlightPath& path, const planner::Piles& piles,
                      const std::array<planner::PileIndex, 2>& own_from,
                      const std::array<planner::PileIndex, 2>& own_to,
                      std::vector<planner::PileIndex>* corridor) {
  // Piles under either foot's straight path, seen from above.
  std::vector<std::size_t> near;
  for (std::size_t p = 0; p < piles.size(); ++p) {
    const Vec3 c{piles[p].x, piles[p].y, 0.0};
    const double reach = piles[p].radius + path.half_sole + kCorridorMargin;
    for (int side = 0; side < 2; ++side) {
      const Vec3 a{path.sole_from[side].x, path.sole_from[side].y, 0.0};
      const Vec3 ab{path.sole_to[side].x - a.x, path.sole_to[side].y - a.y, 0.0};
      const double ab2 = dot(ab, ab);
      const double u = ab2 > 0.0 ? std::clamp(dot(c - a, ab) / ab2, 0.0, 1.0) : 0.0;
      if (length(c - a - u * ab) <= reach) {
        near.push_back(p);
        break;
      }
    }
  }
  if (corridor) {
    corridor->clear();
    for (std::size_t p : near)
      if (!on_list(own_from, p) && !on_list(own_to, p)) corridor->push_back(planner::PileIndex(p));
  }
  // From the plates' distance and height difference, as the planner flies it.
  const Vec3 chord =
      0.5 * (path.sole_to[0] + path.sole_to[1]) - 0.5 * (path.sole_from[0] + path.sole_from[1]);
  double airtime = planner::jump_airtime(std::hypot(chord.x, chord.y), chord.z);
  auto clear = [&](double t_air) {
    for (int i = 1; i < kPathSamples; ++i) {
      const double dt = t_air * i / kPathSamples;
      for (int side = 0; side < 2; ++side) {
        const Vec3 s = sole_at(path, t_air, side, dt);
        for (std::size_t p : near) {
          const planner::Pile& pile = piles[p];
          if (std::hypot(s.x - pile.x, s.y - pile.y) > pile.radius + path.half_sole) continue;
          const bool own = on_list(own_from, p) || on_list(own_to, p);
          if (s.z < pile.height + (own ? -1e-6 : path.clearance)) return false;
        }
      }
    }
    return true;
  };
  while (airtime < kMaxAirtime && !clear(airtime))
    airtime += kAirtimeStep;
  return airtime;
}

FlightTiming flight_timing(const FlightPath& path, double airtime, double push_depth,
                           double absorb_depth) {
  FlightTiming t;
  t.airtime = airtime;
  const Vec3 chord = path.pelvis_land - path.pelvis_off;
  const double up = chord.z / airtime + 0.5 * kGravity * airtime;    // vertical speed, leaving
  const double down = 0.5 * kGravity * airtime - chord.z / airtime;  // and arriving
  const double across = std::hypot(chord.x, chord.y) / airtime;      // horizontal speed
  // Covering the depth at half the speed (a smooth start from rest or stop), and no more than
  // kPhaseReach across (the pelvis stays over the feet).
  auto phase = [&](double depth, double speed) {
    double h = speed > 0.0 ? 2.0 * depth / speed : kPhaseMax;
    if (across > 0.0) h = std::min(h, 2.0 * path.phase_reach / across);
    return std::clamp(h, kPhaseMin, kPhaseMax);
  };
  t.crouch = kCrouchMin;
  t.push = phase(push_depth, up);
  t.absorb = phase(absorb_depth, down);
  t.recover = kRecoverMin;
  return t;
}

double flight_phase(const Flight& f, double t) {
  return clamp01((t - f.t_off) / f.airtime());
}

Vec3 flight_sole(const Flight& f, int side, double t) {
  return sole_at(f.path, f.airtime(), side, std::clamp(t - f.t_off, 0.0, f.airtime()));
}

Vec3 flight_pelvis(const Flight& f, Vec3 from, Vec3 to, double t) {
  // The path's pelvis stands over the feet; the keys' stands where the posture rules put it
  // (leaning towards the partner, lower in a wide stance): the jump is offset to leave from a
  // little above the key before it and to land a little above the key after it, the flight
  // carrying the offset from one to the other linearly (still a parabola under gravity).
  const Vec3 shift_off = from + Vec3{0.0, 0.0, f.path.rise} - f.path.pelvis_off;
  const Vec3 shift_land = to + Vec3{0.0, 0.0, f.path.rise} - f.path.pelvis_land;
  const double T = f.airtime();
  const Vec3 v_shift = (1.0 / T) * (shift_land - shift_off);
  if (t <= f.t_crouch)
    return lerp(from, f.pelvis_crouch + shift_off,
                smooth5((t - f.t_begin) / (f.t_crouch - f.t_begin)));
  if (t < f.t_off) {
    const double h = f.t_off - f.t_crouch;
    return hermite5(f.pelvis_crouch + shift_off, {}, {}, f.path.pelvis_off + shift_off,
                    f.launch_velocity() + v_shift, kDown, h, (t - f.t_crouch) / h);
  }
  if (t <= f.t_land) {
    const double dt = t - f.t_off;
    return ballistic(f.path, T, dt) + lerp(shift_off, shift_land, dt / T);
  }
  if (t < f.t_absorbed) {
    const double h = f.t_absorbed - f.t_land;
    return hermite5(f.path.pelvis_land + shift_land, f.landing_velocity() + v_shift, kDown,
                    f.pelvis_absorbed + shift_land, {}, {}, h, (t - f.t_land) / h);
  }
  return lerp(f.pelvis_absorbed + shift_land, to,
              smooth5((t - f.t_absorbed) / (f.t_end - f.t_absorbed)));
}

double flight_crouch(const Flight& f, double t) {
  if (t <= f.t_crouch) return smooth5((t - f.t_begin) / (f.t_crouch - f.t_begin));
  if (t < f.t_off) return 1.0 - smooth5((t - f.t_crouch) / (f.t_off - f.t_crouch));
  if (t <= f.t_land) return 0.0;
  if (t < f.t_absorbed) return smooth5((t - f.t_land) / (f.t_absorbed - f.t_land));
  return 1.0 - smooth5((t - f.t_absorbed) / (f.t_end - f.t_absorbed));
}

}  // namespace liondance::anim
