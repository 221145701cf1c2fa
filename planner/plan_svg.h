#pragma once
// A top view of a plan that people can read: plates shaded by height, each leg's footsteps
// in the paper's colours (1 yellow, 2 green, 3 blue, 4 purple), numbered in order.

#include <string>
#include <vector>

#include "planner/configuration.h"
#include "planner/pile.h"

namespace liondance::planner {

struct SvgOptions {
  std::string title;  // drawn at the top when not empty
  double pixels_per_metre = 120.0;
  std::vector<PileIndex> raised{};  // piles drawn with a heavy outline (the layout's --tall poles)
  // Where the head dancer's soles stand in the high stand after the goal (planner/high_stand.h),
  // drawn as two diamonds labelled "high stand"; empty: none.
  std::vector<Vec2> high_stand{};
};

// `configurations` may be empty (just the field) or a plan from start to goal.
//
// Drawn, back to front: plates at true radius filled by a height ramp with their index; each
// leg's path (straight for a step, an arc for a jump: both feet of its dancer moved); the start
// (black, dashed) and goal (red, dashed) stances with an arrow T -> H; and per leg one marker on
// every plate it stands on, placed in that leg's own quadrant of the plate (front-left,
// front-right, back-left, back-right relative to the start-to-goal direction) and labelled "S" for
// the start and the global step numbers 1..N at which the leg landed there. Each marker is a <g
// class="mark leg{1..4}"> so tools and tests can find them. Output is deterministic: the same input
// gives the same bytes.
std::string plan_svg(const Piles& piles, const std::vector<Configuration>& configurations,
                     const SvgOptions& options = {});

// The paper's leg colours as "#rrggbb": 1 yellow, 2 green, 3 blue, 4 purple (legs 0..3).
const char* leg_colour(int leg);

}  // namespace liondance::planner
