#pragma once
// Searching the configuration space for a legal sequence from a start to a goal configuration.

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/configuration.h"
#include "planner/field.h"
#include "planner/limits.h"

namespace liondance::planner {

enum class Algorithm {
  kBestFirst,      // the paper's BFP: greedy on goal distance + posture, stops when the goal is
                   // generated
  kAStar,          // optimal for the documented cost (consistent heuristic)
  kWeightedAStar,  // f = g + w h: cost within a factor w of the optimum
};

const char* algorithm_name(Algorithm a);  // "bfp", "astar", "weighted"
std::optional<Algorithm> algorithm_from_name(const std::string& name);

struct SearchOptions {
  Algorithm algorithm = Algorithm::kWeightedAStar;
  double weight = 1.5;                     // kWeightedAStar only; >= 1
  std::size_t max_expansions = 5'000'000;  // gives up (kGaveUp) beyond this
};

enum class PlanStatus { kFound, kNoPath, kGaveUp };
const char* status_name(PlanStatus s);  // "found", "no_path", "gave_up"

// A step from one configuration to the next.
using Step = std::pair<Configuration, Configuration>;

struct Footstep {
  int leg;
  PileIndex from;
  PileIndex to;
};

struct Plan {
  PlanStatus status = PlanStatus::kNoPath;
  Algorithm algorithm = Algorithm::kWeightedAStar;
  std::vector<Configuration> configurations;  // start first, goal last (when found)
  double cost = 0.0;
  // The found cost is at most bound * optimum (1 for A*, w for weighted A*, inf for BFP).
  double bound = std::numeric_limits<double>::infinity();
  std::size_t expanded = 0;
  std::size_t generated = 0;
  double seconds = 0.0;
  std::string reason;                    // why no path, in words (empty when found)
  std::optional<Configuration> closest;  // no path: the reached configuration nearest the goal

  std::vector<Footstep> footsteps() const;  // one per transition
};

class Planner {
 public:
  Planner(Piles piles, const Limits& limits, const CostWeights& costs = {});
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  // Reuses internal buffers between calls: keep one Planner to plan many times on a field.
  // `avoid`: steps the plan must not take, legal ones another stage cannot use (the animator's
  // rehearsal, anim/rehearsal.h, asks for those it cannot perform cleanly).
  Plan plan(const Configuration& start, const Configuration& goal,
            const SearchOptions& options = {}, const std::vector<Step>& avoid = {});

  const Field& field() const;
  const CostWeights& costs() const;

  // Cost of one legal transition, and the admissible, consistent heuristic (docs/planner.md).
  double step_cost(const Configuration& from, const Configuration& to) const;
  double heuristic(const Configuration& q, const Configuration& goal) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liondance::planner
