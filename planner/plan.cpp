// The plan's names and numbers outside the search: algorithm and status names, the bound on
// the moves of a weighted search, the footsteps of a plan.
#include <algorithm>
#include <cmath>

#include "planner/search.h"

namespace liondance::planner {

const char* algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::kBestFirst:
      return "bfp";
    case Algorithm::kAStar:
      return "astar";
    case Algorithm::kWeightedAStar:
      return "weighted";
  }
  return "unknown";
}

std::optional<Algorithm> algorithm_from_name(const std::string& name) {
  for (Algorithm a : {Algorithm::kBestFirst, Algorithm::kAStar, Algorithm::kWeightedAStar})
    if (name == algorithm_name(a)) return a;
  return std::nullopt;
}

const char* status_name(PlanStatus s) {
  switch (s) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kGaveUp:
      return "gave_up";
  }
  return "unknown";
}

double moves_bound(const Limits& limits, const CostWeights& costs, double weight) {
  if (costs.connection != 0.0) return std::numeric_limits<double>::infinity();
  // Per kind: its base, and the most its feet's effort can add.
  auto most = [&](double base, int feet, double reach, double up, double down) {
    return base + feet * (costs.distance * reach + costs.climb * std::max(up, down));
  };
  double low = costs.step;
  double high = most(costs.step, 1, limits.max_step, limits.max_step_up, limits.max_step_down);
  if (limits.jumps()) {
    low = std::min({low, costs.jump, costs.lion_jump});
    high = std::max(
        {high, most(costs.jump, 2, limits.max_jump, limits.max_jump_up, limits.max_jump_down),
         most(costs.lion_jump, 4, limits.max_jump, limits.max_jump_up, limits.max_jump_down)});
  }
  high += 4.0 * costs.posture;
  if (!(low > 0.0)) return std::numeric_limits<double>::infinity();
  return weight * high / low;
}

std::vector<Footstep> Plan::footsteps() const {
  std::vector<Footstep> steps;
  for (std::size_t i = 1; i < configurations.size(); ++i)
    for (int k = 0; k < kLegCount; ++k)
      if (configurations[i - 1][k] != configurations[i][k])
        steps.push_back({k, configurations[i - 1][k], configurations[i][k]});
  return steps;
}

}  // namespace liondance::planner
