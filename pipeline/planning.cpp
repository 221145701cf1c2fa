#include "pipeline/planning.h"

#include <algorithm>
#include <limits>

namespace liondance::pipeline {

GripMargin grip_margin(const planner::Piles& piles, const planner::Limits& limits,
                       const std::vector<planner::Configuration>& configurations) {
  GripMargin least{std::numeric_limits<double>::infinity(), 0};
  if (!limits.grip.enabled()) return least;
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const planner::Configuration& q = configurations[i];
    const planner::Pile &h1 = piles[q[planner::kHeadLeft]], &h2 = piles[q[planner::kHeadRight]];
    const planner::Pile &t1 = piles[q[planner::kTailLeft]], &t2 = piles[q[planner::kTailRight]];
    const planner::Vec2 head = 0.5 * (h1.ground() + h2.ground());
    const planner::Vec2 tail = 0.5 * (t1.ground() + t2.ground());
    const double dz = 0.5 * (h1.height + h2.height) - 0.5 * (t1.height + t2.height);
    const double separation = planner::length(head - tail);
    const double margin = std::min(limits.grip.max_separation(dz) - separation,
                                   separation - limits.grip.min_separation(dz));
    if (margin < least.metres) least = {margin, i};
  }
  return least;
}

ShotPlan plan_shot(const shot::PlannerInput& input, const planner::SearchOptions& options) {
  ShotPlan out;
  planner::Planner planner(input.piles, input.limits, input.costs);
  out.plan = planner.plan(input.start, input.goal, options);
  if (out.plan.status == planner::PlanStatus::kFound) {
    out.moves = planner::moves_of(input.piles, out.plan.configurations);
    out.grip = grip_margin(input.piles, input.limits, out.plan.configurations);
  }
  return out;
}

}  // namespace liondance::pipeline
