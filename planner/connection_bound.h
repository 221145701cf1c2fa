#pragma once
// How far apart the field forces the dancers: over every legal path from start to goal, the
// least possible reach at the path's widest stance (a bottleneck, or minimax, path search).
// A plan whose widest reach is above it could have kept the lion more connected; one at it
// could not (docs/planner.md, Connection bound).

#include <cstddef>
#include <vector>

#include "planner/configuration.h"
#include "planner/field.h"
#include "planner/search.h"

namespace liondance::planner {

struct ConnectionBound {
  PlanStatus status = PlanStatus::kNoPath;  // kGaveUp beyond max_expansions, as a plan
  // The least widest reach of any legal path (connection_reach, metres), and a path that
  // attains it with its widest configuration.
  double reach = 0.0;
  std::vector<Configuration> path;
  Configuration widest;
  std::size_t expanded = 0;
};

// With `enough` > 0 the question is only whether some path stays within it (the layout
// generator's): kFound with such a path, not always the least wide, and `reach` its widest;
// kNoPath when none does, with `reach` a lower bound on the least widest reach (above
// `enough`). The search runs towards the goal among the configurations within `enough`.
ConnectionBound connection_bound(const Field& field, const Configuration& start,
                                 const Configuration& goal, std::size_t max_expansions = 5'000'000,
                                 double enough = 0.0);

// The widest reach along a sequence of configurations and the index where it is (0 when empty).
struct WidestReach {
  double reach = 0.0;
  std::size_t index = 0;
};
WidestReach widest_reach(const Piles& piles, const std::vector<Configuration>& configurations);

}  // namespace liondance::planner
