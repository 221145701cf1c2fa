#pragma once
// Plans the planner makes for generated layouts, shared by the motion tests.

#include <cstdint>
#include <string>
#include <vector>

#include "planner/layout.h"
#include "planner/search.h"

namespace liondance::anim::testing {

struct PlanCase {
  std::string name;
  planner::Layout layout;
  planner::Plan plan;
};

inline PlanCase plan_case(planner::LayoutKind kind, std::uint64_t seed) {
  PlanCase c;
  c.name = std::string(planner::layout_name(kind)) + " seed " + std::to_string(seed);
  c.layout = planner::generate_layout({kind, 0, seed, 0});
  planner::Planner planner(c.layout.piles, planner::Limits{});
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
