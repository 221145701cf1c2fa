#pragma once
// A top view of a plan that people can read: plates shaded by height, each leg's footsteps
// in the paper's colours (1 yellow, 2 green, 3 blue, 4 purple), numbered in order.

#include <string>
#include <vector>

#include "planner/configuration.h"
#include "planner/pile.h"

namespace liondance::planner {

struct SvgOptions {
  std::string title;          // drawn at the top when not empty
  double pixels_per_metre = 120.0;
};

// `configurations` may be empty (just the field) or a plan from start to goal.
std::string plan_svg(const Piles& piles, const std::vector<Configuration>& configurations,
                     const SvgOptions& options = {});

}  // namespace liondance::planner
