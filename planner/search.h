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
  kBestFirst,      // the paper's BFP: steps only, greedy on goal distance + posture, stops when
                   // the goal is generated
  kAStar,          // optimal for the documented cost (consistent heuristic), jumps included
  kWeightedAStar,  // f = g + w h: cost within a factor w of the optimum, jumps included
};

const char* algorithm_name(Algorithm a);  // "bfp", "astar", "weighted"
std::optional<Algorithm> algorithm_from_name(const std::string& name);

struct SearchOptions {
  Algorithm algorithm = Algorithm::kWeightedAStar;
  double weight = 1.1;                     // kWeightedAStar only; >= 1 (see moves_bound)
  std::size_t max_expansions = 5'000'000;  // gives up (kGaveUp) beyond this
};

enum class PlanStatus { kFound, kNoPath, kGaveUp };
const char* status_name(PlanStatus s);  // "found", "no_path", "gave_up"

// A move from one configuration to the next (a step or a jump; planner/move.h names them).
using Step = std::pair<Configuration, Configuration>;

// One foot's part of a move.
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

  std::vector<Footstep> footsteps() const;  // one per foot that moves, transition by transition
};

// How many times the fewest moves a plan of this cost and weight can take at most: every move
// costs between c_min and c_max (its base, the moving feet's effort at their limits, and the
// posture term at most 4), so a plan within `weight` of the optimal cost has at most
// weight * c_max / c_min times the fewest moves. Infinite with the connection term on (it is
// unbounded) or a base of 0. The defaults give 1.1 * 1.12 = 1.232 (docs/planner.md, Cost).
double moves_bound(const Limits& limits, const CostWeights& costs, double weight);

class Planner {
 public:
  Planner(Piles piles, const Limits& limits, const CostWeights& costs = {});
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  // Reuses internal buffers between calls: keep one Planner to plan many times on a field.
  // `avoid`: transitions the plan must not take, legal ones the caller does not want.
  Plan plan(const Configuration& start, const Configuration& goal,
            const SearchOptions& options = {}, const std::vector<Step>& avoid = {});

  const Field& field() const;
  const CostWeights& costs() const;

  // Cost of one legal move (a step or a jump; docs/planner.md, Cost), and the admissible,
  // consistent heuristic that A* and weighted A* use (it knows jumps when the limits allow them).
  double move_cost(const Configuration& from, const Configuration& to) const;
  double step_cost(const Configuration& from, const Configuration& to) const {
    return move_cost(from, to);
  }
  double heuristic(const Configuration& q, const Configuration& goal) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liondance::planner
