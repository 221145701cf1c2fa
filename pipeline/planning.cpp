#include "pipeline/planning.h"

#include <limits>

#include "planner/legality.h"

namespace liondance::pipeline {

GripMargin grip_margin(const planner::Piles& piles, const planner::Limits& limits,
                       const std::vector<planner::Configuration>& configurations) {
  GripMargin least{std::numeric_limits<double>::infinity(), 0};
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const double margin = planner::grip_margin(piles, limits, configurations[i]);
    if (margin < least.metres) least = {margin, i};
  }
  return least;
}

ShotPlan plan_shot(const shot::PlannerInput& input, const planner::SearchOptions& options) {
  ShotPlan out;
  if (input.finish == planner::Finish::kHighStand) {
    // Asked before the search: a goal the lion cannot finish in is no goal for this shot.
    const planner::HighStandCheck check =
        planner::check_high_stand(input.piles, input.limits, planner::Troupe{}, input.goal);
    if (!check.admits()) {
      out.plan.status = planner::PlanStatus::kNoPath;
      out.plan.algorithm = options.algorithm;
      out.plan.reason =
          "the goal " + planner::to_string(input.goal) +
          " cannot finish in the high stand (lion.finish): " + planner::describe(check.violations);
      return out;
    }
    out.high_stand = check.pose;
  }
  planner::Planner planner(input.piles, input.limits, input.costs);
  out.plan = planner.plan(input.start, input.goal, options);
  if (out.plan.status == planner::PlanStatus::kFound) {
    out.moves = planner::moves_of(input.piles, out.plan.configurations);
    out.grip = grip_margin(input.piles, input.limits, out.plan.configurations);
  }
  return out;
}

}  // namespace liondance::pipeline
