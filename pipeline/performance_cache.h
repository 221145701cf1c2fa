#pragma once
// The performance's searches (key postures, foot yaws) run once per shot and build: their
// outcome is kept beside the plan, so later frames, ranges and farm tasks rebuild the same
// performance (bitwise: the doubles are stored exactly) without searching again.

#include <filesystem>
#include <memory>

#include "anim/performance.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::pipeline {

struct CachedPerformance {
  std::unique_ptr<anim::Performance> performance;
  std::filesystem::path file;
  bool from_cache = false;
};

// Reads `dir`/performance-<key>.txt when it is there and fits, else animates and writes it
// (atomically). The key hashes the planner input, the rhythm and this executable's bytes
// (executable_digest: a different build never trusts another's cache). Throws
// std::invalid_argument for a bad rhythm.
CachedPerformance cached_performance(const shot::Shot& shot, const planner::Plan& plan,
                                     const std::filesystem::path& dir);

}  // namespace liondance::pipeline
