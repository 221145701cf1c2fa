#pragma once
// Jumps: one dancer's ballistic flight from its two take-off soles to its two landing soles,
// with the crouch before (anticipation) and the absorption after. The pelvis follows a parabola
// under gravity between take-off and landing; the feet ride with it, drawn up mid-flight, and
// leave and land with zero velocity. docs/anim.md, "Jumps".

#include <array>
#include <vector>

#include "anim/math.h"
#include "planner/configuration.h"
#include "planner/flight.h"
#include "planner/pile.h"

namespace liondance::anim {

inline constexpr double kGravity = planner::kGravity;

// What a flight's shape is built from: where the soles leave and land, where the pelvis is at
// take-off and landing, and the piles whose plates the feet must clear.
struct FlightPath {
  std::array<Vec3, 2> sole_from;  // sole centres, left and right
  std::array<Vec3, 2> sole_to;
  Vec3 pelvis_off;    // at take-off
  Vec3 pelvis_land;   // at landing
  double tuck = 0.0;  // the feet drawn up towards the pelvis mid-flight, metres
  double rise = 0.0;  // the pelvis above its stance's key at take-off and landing
  // The most the pelvis moves across in the push and in the absorption (their length follows).
  double phase_reach = 0.25;
  double half_sole = 0.0;   // the sole's half diagonal (its disc seen from above)
  double clearance = 0.10;  // above any plate under the path other than the dancer's own
};

// One dancer's jump (a dancer's jump, or its half of the lion's jump).
struct Flight {
  int step = 0;                              // the transition configurations[step] -> [step + 1]
  int dancer = 0;                            // 0 head, 1 tail
  std::array<planner::PileIndex, 2> from{};  // take-off and landing piles, left and right
  std::array<planner::PileIndex, 2> to{};
  FlightPath path;
  std::array<double, 2> yaw_from{};
  std::array<double, 2> yaw_to{};
  double t_begin = 0.0;     // the crouch begins (the transition's start)
  double t_crouch = 0.0;    // lowest in the crouch; the push begins
  double t_off = 0.0;       // both feet leave
  double t_land = 0.0;      // both feet land
  double t_absorbed = 0.0;  // lowest after landing; the dancer rises to its next key
  double t_end = 0.0;       // the transition's end
  Vec3 pelvis_crouch;       // at t_crouch and t_absorbed
  Vec3 pelvis_absorbed;
  std::vector<planner::PileIndex> corridor;  // piles other than its own under the path

  double airtime() const { return t_land - t_off; }
  Vec3 launch_velocity() const;   // the pelvis's velocity at take-off
  Vec3 landing_velocity() const;  // and at landing
};

// The airtime of a standing long jump from the take-off plates to the landing plates
// (planner::jump_airtime of the soles' midpoints: the planner's flight), or the least longer
// one at which the parabola under gravity through the path's take-off and landing pelvis
// carries the feet over every plate under the path (own plates: not into them; any other: by
// the path's clearance). `corridor` gets the other piles under the path.
double flight_airtime(const FlightPath& path, const planner::Piles& piles,
                      const std::array<planner::PileIndex, 2>& own_from,
                      const std::array<planner::PileIndex, 2>& own_to,
                      std::vector<planner::PileIndex>* corridor = nullptr);

// The pelvis during the flight's transition, t in [t_begin, t_end]: from `from` (the key before)
// down into the crouch, the push, the parabola, the absorption, and up to `to` (the key after).
// C2 except at take-off and landing, where the acceleration becomes gravity.
Vec3 flight_pelvis(const Flight& f, Vec3 from, Vec3 to, double t);
// How crouched the dancer is at t, 0 (standing at take-off height) to 1 (lowest), C2: the
// trunk leans forward by this share of its crouch lean.
double flight_crouch(const Flight& f, double t);

// Where foot `side` is at t in [t_off, t_land]: riding with the pelvis, drawn up mid-flight,
// leaving and landing with zero velocity and acceleration.
Vec3 flight_sole(const Flight& f, int side, double t);
// Phase of the flight, 0 at take-off to 1 at landing.
double flight_phase(const Flight& f, double t);

// Times of a flight's phases for an airtime: the crouch and the recovery over at least 0.3 s, the
// push and the absorption sized so that the pelvis moves monotonically into and out of them,
// sinking at most `push_depth` and `absorb_depth` (metres) and moving at most the path's
// phase_reach across.
struct FlightTiming {
  double crouch = 0.0;
  double push = 0.0;
  double airtime = 0.0;
  double absorb = 0.0;
  double recover = 0.0;
  double total() const { return crouch + push + airtime + absorb + recover; }
};
FlightTiming flight_timing(const FlightPath& path, double airtime, double push_depth,
                           double absorb_depth);

}  // namespace liondance::anim
