#pragma once
// The pile field with its spatial index, and the step graph it induces: for every pile, the
// piles one leg can step to from it under the L3 limits (the paper's adjacency preprocessing).

#include <cstdint>
#include <span>
#include <vector>

#include "planner/configuration.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::planner {

// Uniform grid over the field's bounding box; a query visits only the cells a disc overlaps.
class SpatialGrid {
 public:
  SpatialGrid() = default;
  SpatialGrid(const Piles& piles, double cell_size);

  // Indices of piles whose centre lies within `radius` of `centre`, ascending.
  std::vector<PileIndex> within(const Piles& piles, Vec2 centre, double radius) const;

 private:
  double cell_ = 1.0;
  double min_x_ = 0.0, min_y_ = 0.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  // CSR layout: piles of cell c are
  std::vector<PileIndex> cell_piles_;      // cell_piles_[cell_start_[c] .. cell_start_[c+1])
};

class Field {
 public:
  Field(Piles piles, const Limits& limits);

  const Piles& piles() const { return piles_; }
  std::size_t size() const { return piles_.size(); }
  const Pile& operator[](PileIndex i) const { return piles_[i]; }
  const Limits& limits() const { return limits_; }
  const SpatialGrid& grid() const { return grid_; }

  // Piles a foot on `from` may step to (L3: reach, climb and drop; swing clearance when set).
  std::span<const PileIndex> steps_from(PileIndex from) const {
    return {step_targets_.data() + step_start_[from], step_targets_.data() + step_start_[from + 1]};
  }
  // Piles from which one step reaches `to` (the step graph reversed; steps are not symmetric
  // because climbing and dropping have different limits).
  std::span<const PileIndex> steps_to(PileIndex to) const {
    return {step_sources_.data() + source_start_[to], step_sources_.data() + source_start_[to + 1]};
  }

 private:
  Piles piles_;
  Limits limits_;
  SpatialGrid grid_;
  std::vector<std::uint32_t> step_start_;
  std::vector<PileIndex> step_targets_;
  std::vector<std::uint32_t> source_start_;
  std::vector<PileIndex> step_sources_;
};

// True when moving a foot from plate a to plate b keeps within the L3 limits.
bool step_within_limits(const Pile& a, const Pile& b, const Limits& limits);

}  // namespace liondance::planner
