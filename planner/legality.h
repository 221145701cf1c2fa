#pragma once
// The legality conditions of a configuration (L1, L2, L4-L7) and of a move between two
// configurations (L3, and the lion's jump in flight); docs/planner.md, "Legality".

#include <string>
#include <vector>

#include "planner/configuration.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::planner {

enum class Condition {
  kDistinct,    // L1 no pile holds feet of both dancers; one dancer's feet share only big plates
  kTailBehind,  // L2 tail dancer's feet behind the head dancer's
  kStep,        // L3 one move (a step, a dancer's jump, the lion's jump) within reach
  kFeet,        // L4 spread and height gap of each dancer's feet
  kSeparation,  // L5 distance between the dancers
  kUncrossed,   // L6 each dancer's left foot left of its right foot
  kGrip,        // L7 the tail dancer's hands hold the head dancer's belt
};

const char* condition_id(Condition c);    // "L1" ... "L7"
const char* condition_name(Condition c);  // "distinct piles", ...

struct Violation {
  Condition condition;
  std::string detail;  // e.g. "head dancer's feet 1.23 m apart (max_spread 1.0)"
};

// Whether one dancer may stand with both feet on this plate (Limits::shared_plate_radius).
inline bool holds_both_feet(const Pile& plate, const Limits& limits) {
  return plate.radius >= limits.shared_plate_radius;
}

// Every failed condition of q, in condition order; empty when q is legal. Indices must be
// valid pile indices.
std::vector<Violation> check_configuration(const Piles& piles, const Limits& limits,
                                           const Configuration& q);

// L3 for the move from -> to (one leg, both feet of one dancer, or all four feet, each within
// its limits; a lion's jump also in flight), plus every condition `to` fails.
std::vector<Violation> check_transition(const Piles& piles, const Limits& limits,
                                        const Configuration& from, const Configuration& to);

// The same tests as check_configuration without building messages (the search's hot path).
bool is_legal(const Piles& piles, const Limits& limits, const Configuration& q);

// A jump from -> to in flight (planner/flight.h): the lion's jump, or a dancer's jump (one
// dancer flies, its partner stands; no lag). L2, L5's maximum and L7 at the moments
// flight_moments names, the feet on straight lines over the ground, the flying dancers on
// their parabolas, the tail dancer Limits::lion_jump_lag behind in the lion's jump.
// check_flight reports the first moment that fails.
bool flight_is_legal(const Piles& piles, const Limits& limits, const Configuration& from,
                     const Configuration& to);
std::vector<Violation> check_flight(const Piles& piles, const Limits& limits,
                                    const Configuration& from, const Configuration& to);

// Soft posture cost of q in [0, 4]: feet spread (each dancer; none on a shared plate), feet
// height gap, and the dancers' separation away from its comfortable middle. Zero for an easy
// stance.
double posture_cost(const Piles& piles, const Limits& limits, const Configuration& q);

// The head dancer's plates above the tail dancer's: the mean of each dancer's two (L7's dz).
double dancers_dz(const Piles& piles, const Configuration& q);

// How far q's feet midpoints could still move apart (or together) before the tail dancer's
// hands leave the belt (L7), metres; negative when q breaks L7, +infinity with the grip off.
double grip_margin(const Piles& piles, const Limits& limits, const Configuration& q);

// How far the tail dancer must reach for the head dancer's waist in q, in metres of the feet
// midpoints' horizontal separation: r = separation + max(0, -dz) + 0.2 max(0, dz), dz the head
// dancer's plates above the tail dancer's (a lower head dancer costs as much reach as distance).
double connection_reach(const Piles& piles, const Configuration& q);

// The legs' summed ground (horizontal) distance from a's piles to b's, leg by leg: the paper's
// "distance to the goal" that BFP orders by, and the connection bound's tie-break.
double ground_distance(const Piles& piles, const Configuration& a, const Configuration& b);

// Soft cost of how far q's dancers are from a connected lion: the tail dancer's hands reach the
// head dancer's waist while connection_reach stays under about 0.9 m; the cost is
// ((r - 0.9) / 0.3)^2 beyond that, 0 below.
double connection_cost(const Piles& piles, const Configuration& q);

// One short sentence: "L4 (dancer's feet): ...; L6 (...): ...".
std::string describe(const std::vector<Violation>& violations);

}  // namespace liondance::planner
