#pragma once
// Plans the planner makes for generated layouts, shared by the motion tests.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/layout.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::anim::testing {

struct PlanCase {
  std::string name;
  planner::Layout layout;
  planner::Plan plan;
};

// The paper's cost, without the connection term (the planner's default): the planner then
// uses the whole L5 range, so its plans hold the widest and most uneven stances the limits
// allow (the animator's hardest cases).
inline planner::CostWeights paper_costs() {
  return planner::CostWeights{};
}

// The paper's model: steps only (no jumps), no grip.
inline planner::Limits paper_limits() {
  planner::Limits limits;
  limits.max_jump = 0.0;
  return limits;
}

// The planner's own plan with the paper's model and cost: the widest, most uneven stances.
inline PlanCase plan_case(planner::LayoutKind kind, std::uint64_t seed) {
  PlanCase c;
  c.name = std::string(planner::layout_name(kind)) + " seed " + std::to_string(seed);
  c.layout = planner::generate_layout({kind, 0, seed, 0});
  planner::Planner planner(c.layout.piles, paper_limits(), paper_costs());
  c.plan = planner.plan(c.layout.start, c.layout.goal);
  return c;
}

// What users get: the plan with a shot file's default limits and costs (the grip a legal
// condition, L7; jumps), as the pipeline plans it (no rehearsal).
inline PlanCase shot_case(planner::LayoutKind kind, std::uint64_t seed) {
  PlanCase c;
  c.name = std::string(planner::layout_name(kind)) + " seed " + std::to_string(seed);
  c.layout = planner::generate_layout({kind, 0, seed, 0});
  planner::Planner planner(c.layout.piles, shot::shot_limits(), shot::shot_costs());
  c.plan = planner.plan(c.layout.start, c.layout.goal);
  return c;
}

// Every kind, seeds 1-6.
inline const std::vector<PlanCase>& all_cases() {
  static const std::vector<PlanCase> cases = [] {
    std::vector<PlanCase> v;
    for (auto kind : {planner::LayoutKind::kCompetition, planner::LayoutKind::kGrid,
                      planner::LayoutKind::kQuincunx, planner::LayoutKind::kRandom})
      for (std::uint64_t seed = 1; seed <= 6; ++seed)
        v.push_back(plan_case(kind, seed));
    return v;
  }();
  return cases;
}

}  // namespace liondance::anim::testing
