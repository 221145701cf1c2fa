#pragma once
// The shot's one road from its planner input to the plan the animator performs. `plan`,
// `animate` and `render` (through the plan cache) all take it, so they perform the same moves.
// There is no repair stage after it: the planner's legality conditions include what the
// performers can hold (planner/troupe.h), so its plan is the one animated.

#include <cstddef>
#include <optional>
#include <vector>

#include "planner/high_stand.h"
#include "planner/move.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::pipeline {

// How close a plan comes to the edge of the grip (L7): the least, over its configurations, of
// how far the feet midpoints could still move apart (or together) before the tail dancer lets go.
struct GripMargin {
  double metres = 0.0;            // +infinity when the grip is off or the plan is empty
  std::size_t configuration = 0;  // where it is least
};

struct ShotPlan {
  planner::Plan plan;
  std::vector<planner::Move> moves;  // the plan's moves (empty unless found)
  GripMargin grip;
  // The shot's lion.finish is the high stand: its pose after the goal (planner/high_stand.h).
  std::optional<planner::HighStandPose> high_stand;
};

// Plans from the shot's start to its goal with its limits and costs; where the shot finishes in
// the high stand and its goal does not admit it, answers no_path naming the condition. Throws
// std::invalid_argument for a planner input the shot reader could not judge (a field too big).
ShotPlan plan_shot(const shot::PlannerInput& input, const planner::SearchOptions& options = {});

GripMargin grip_margin(const planner::Piles& piles, const planner::Limits& limits,
                       const std::vector<planner::Configuration>& configurations);

}  // namespace liondance::pipeline
