#pragma once
// The shot's plan, computed once (pipeline/planning.h) and kept in a file keyed by a hash of
// everything the plan depends on (piles, start, goal, limits, costs, planner version, and this
// binary's bytes), so that
// every frame of a range, and every farm task, animates the same footsteps without planning
// again.

#include <filesystem>
#include <string>

#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::pipeline {

// FNV-1a 64 of the planner input as planner_input_json writes it (exact doubles), hex.
std::string plan_key(const shot::PlannerInput& input);

// FNV-1a 64 of this executable's bytes (hex) and its size, read once per process: a rebuilt
// animator may perform differently, while the same build copied to every farm node, at
// whatever time, keys alike.
const std::string& executable_digest();

// plan_key plus what the animation depends on besides: the rhythm (exact
// doubles) and this binary (executable_digest). Not hashed: the caches hash it with what else
// they hold.
std::string animation_key_text(const shot::PlannerInput& input, const anim::Rhythm& rhythm);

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
