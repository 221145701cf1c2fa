#pragma once
// A picture of what the performers can hold: the tail dancer's grip on the head dancer's belt
// as a region of (separation of the feet midpoints, height of the head dancer's plates above
// the tail dancer's), with the separation limits of L5 over it.

#include <string>

#include "planner/limits.h"
#include "planner/troupe.h"

namespace liondance::planner {

// Deterministic SVG: the region where GripReach holds (shaded), L5's min and max separation
// and the costume's length (dashed lines), axes in metres.
std::string reach_svg(const Troupe& troupe, const Limits& limits);

}  // namespace liondance::planner
