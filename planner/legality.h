#pragma once
// The six legality conditions of a configuration and of a transition between two
// configurations (docs/planner.md, "Legality").

#include <string>
#include <vector>

#include "planner/configuration.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::planner {

enum class Condition {
  kDistinct,    // L1 four different piles
  kTailBehind,  // L2 tail dancer's feet behind the head dancer's
  kStep,        // L3 one leg moves, within reach, climb and drop (transitions only)
  kFeet,        // L4 spread and height gap of each dancer's feet
  kSeparation,  // L5 distance between the dancers
  kUncrossed,   // L6 each dancer's left foot left of its right foot
};

const char* condition_id(Condition c);    // "L1" ... "L6"
const char* condition_name(Condition c);  // "distinct piles", ...

struct Violation {
  Condition condition;
  std::string detail;  // e.g. "head dancer's feet 1.23 m apart (max_spread 1.0)"
};

// Every failed condition of q, in condition order; empty when q is legal. Indices must be
// valid pile indices.
std::vector<Violation> check_configuration(const Piles& piles, const Limits& limits,
                                           const Configuration& q);

// L3 for the step from -> to (exactly one leg moved, within the limits), plus every
// condition `to` fails.
std::vector<Violation> check_transition(const Piles& piles, const Limits& limits,
                                        const Configuration& from, const Configuration& to);

// The same tests as check_configuration without building messages (the search's hot path).
bool is_legal(const Piles& piles, const Limits& limits, const Configuration& q);

// Soft posture cost of q in [0, 4]: feet spread (each dancer), feet height gap, and the
// dancers' separation away from its comfortable middle. Zero for an easy stance.
double posture_cost(const Piles& piles, const Limits& limits, const Configuration& q);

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
