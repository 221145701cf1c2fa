#pragma once
// Kinematic limits of the two dancers (hard legality bounds) and the weights of the soft
// posture costs. Defaults and their reasons are in docs/planner.md.

#include <limits>

namespace liondance::planner {

struct Limits {
  // L3: one footstep, plate centre to plate centre.
  double max_step = 1.0;       // horizontal reach of a stride in a low stance
  double max_step_up = 0.5;    // about knee height: the most a loaded leg can climb
  double max_step_down = 0.8;  // stepping down is easier than up
  // L4: one dancer's two feet.
  double min_spread = 0.25;
  double max_spread = 1.0;
  double max_height_gap = 0.6;
  // L5: head dancer's feet midpoint H to tail dancer's T. Shot files, whose plans are animated
  // and rehearsed, let the dancers stand closer (their own default, shot/shot.h;
  // docs/planner.md, Limits).
  double min_separation = 0.7;
  double max_separation = 1.6;
  // Optional, stricter (off when infinite): the swinging foot must clear every plate it passes
  // over; a step is illegal when a pile under its path rises more than this above the higher
  // of the two plates it joins.
  double max_swing_lift = std::numeric_limits<double>::infinity();
};

// Cost of a plan (see docs/planner.md): per footstep
//   step_cost + distance * horizontal length + climb * |dz| + posture * posture(q')
//   + connection * connection(q')
// where posture(q') in [0, 4] measures how far q' is from an easy stance and connection(q') how
// far beyond the tail dancer's reach of the head dancer's waist the dancers stand.
struct CostWeights {
  double step = 0.1;
  double distance = 1.0;
  double climb = 0.5;
  double posture = 0.2;
  // Off by default: the paper's cost, and its speed (the per-leg heuristic cannot see this
  // term, so weighted A* expands 40-300x more nodes with it; docs/planner.md, Benchmark). Shot
  // files, whose plans are animated, turn it on (shot/shot.h).
  double connection = 0.0;
};

}  // namespace liondance::planner
