#pragma once
// The shot's plan, computed once and kept in a file keyed by a hash of everything the plan
// depends on (piles, start, goal, limits, costs, planner version), so that every frame of a
// range, and every farm task, animates the same footsteps without planning again.

#include <filesystem>
#include <string>

#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::pipeline {

// FNV-1a 64 of the planner input as planner_input_json writes it (exact doubles), hex.
std::string plan_key(const shot::PlannerInput& input);

struct CachedPlan {
  planner::Plan plan;
  std::filesystem::path file;  // where it is cached
  bool from_cache = false;     // read back (true) or planned now (false)
};

// Reads `dir`/plan-<key>.txt when it is there and well formed, else plans and writes it
// (atomically). A corrupt cache file is replaced, never trusted. Throws
// std::invalid_argument for an unusable planner input.
CachedPlan cached_plan(const shot::PlannerInput& input, const std::filesystem::path& dir);

}  // namespace liondance::pipeline
