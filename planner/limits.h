#pragma once
// Kinematic limits of the two dancers (hard legality bounds) and the weights of the soft costs.
// Defaults and their reasons are in docs/planner.md.

#include <limits>

#include "planner/troupe.h"

namespace liondance::planner {

struct Limits {
  // L3: one footstep, plate centre to plate centre.
  double max_step = 1.0;       // horizontal reach of a stride in a low stance
  double max_step_up = 0.5;    // about knee height: the most a loaded leg can climb
  double max_step_down = 0.8;  // stepping down is easier than up
  // L3 for jumps (a dancer's jump, the lion's jump), per foot, plate centre to plate centre.
  // max_jump <= 0 turns jumps off: every move is then a step (the paper's model).
  double max_jump = 1.9;       // a standing long jump from a crouch, landing on a plate
  double max_jump_up = 0.6;    // both legs push: a little more than one leg climbs
  double max_jump_down = 1.2;  // both legs absorb the landing
  // The tail dancer is a fraction of its flight behind the head dancer in a lion's jump: the
  // flight is checked (L2, L5's maximum, L7) at mid-flight and at the head dancer's landing
  // with the tail dancer this far behind. 1: it leaves only once the head dancer has landed.
  double lion_jump_lag = 0.0;
  // L4: one dancer's two feet.
  double min_spread = 0.25;
  double max_spread = 1.0;
  double max_height_gap = 0.6;
  // L4 with the performers' model: both legs reach their plates, the knee within its range
  // (planner/troupe.h). Disabled by default (the paper's model); shot files turn it on.
  LegReach legs;
  // L1, L4, L6: a plate at least this big holds both feet of one dancer (never feet of both
  // dancers); that dancer's spread and left-right conditions are then waived.
  double shared_plate_radius = 0.18;
  // L5: head dancer's feet midpoint H to tail dancer's T. Shot files, whose plans are animated,
  // let the dancers stand closer (their own default, shot/shot.h; docs/planner.md, Limits).
  double min_separation = 0.7;
  double max_separation = 1.6;
  // L7: the tail dancer's hands hold the head dancer's belt (planner/troupe.h). Disabled by
  // default: the paper's model has no grip.
  GripReach grip;
  // Optional, stricter (off when infinite): the moving foot must clear every plate it passes
  // over; a step or a jump is illegal when a pile under its path rises more than this above
  // the higher of the two plates it joins.
  double max_swing_lift = std::numeric_limits<double>::infinity();

  bool jumps() const { return max_jump > 0.0; }
};

// Cost of a plan (docs/planner.md, Cost): per move
//   base(kind) + sum over the moving feet of (distance * horizontal length + climb * |dz|)
//   + posture * posture(q') + connection * connection(q')
// base(kind) is `step`, `jump` or `lion_jump`; posture(q') in [0, 4] measures how far q' is
// from an easy stance and connection(q') how far beyond the tail dancer's reach of the head
// dancer's waist the dancers stand. The per-move base dominates, so plans cross in few moves
// (the bound is moves_bound in search.h).
struct CostWeights {
  double step = 1.0;
  double jump = 1.0;
  double lion_jump = 1.0;
  double distance = 0.01;
  double climb = 0.005;
  double posture = 0.005;
  // Off: with the grip a hard condition (Limits::grip, L7) the soft term is not needed, and
  // the per-leg heuristic cannot see it (weighted A* expands many times more nodes with it).
  double connection = 0.0;
};

}  // namespace liondance::planner
