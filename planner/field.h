#pragma once
// The pile field with its spatial index, and the graphs it induces: for every pile, the piles
// one leg can step to from it under the L3 limits (the paper's adjacency preprocessing), the
// piles a foot can jump to, and the piles that can stand beside it under one dancer (L4).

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

// Where one dancer's two feet land in a jump.
struct Landing {
  PileIndex left;
  PileIndex right;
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
  std::span<const PileIndex> steps_from(PileIndex from) const { return steps_.from(from); }
  // Piles from which one step reaches `to` (the step graph reversed; steps are not symmetric
  // because climbing and dropping have different limits).
  std::span<const PileIndex> steps_to(PileIndex to) const { return steps_.to(to); }
  // The same for one foot's jump (max_jump, max_jump_up, max_jump_down); empty when jumps are
  // off.
  std::span<const PileIndex> jumps_from(PileIndex from) const { return jumps_.from(from); }
  std::span<const PileIndex> jumps_to(PileIndex to) const { return jumps_.to(to); }
  // Piles that can carry a dancer's other foot while one foot stands on `pile`: L4's spread
  // and height gap, ascending (symmetric). The pile itself is not listed; shareable() says
  // whether both feet fit on it.
  std::span<const PileIndex> partners(PileIndex pile) const { return partners_.from(pile); }
  bool shareable(PileIndex pile) const { return shareable_[pile] != 0; }

  // Where a dancer standing on (left, right) can land in one jump: both feet leave their
  // plates, each lands within its jump limits, and the two landings are one plate that holds
  // both feet or a partner pair (L4); L6 and everything involving the other dancer are left to
  // the caller. Appended to `out` ordered by (left, right).
  void landings(PileIndex left, PileIndex right, std::vector<Landing>& out) const;

 private:
  // Edges in CSR form, grouped by source and again by target (sources ascending).
  struct Graph {
    std::vector<std::uint32_t> start;
    std::vector<PileIndex> targets;
    std::vector<std::uint32_t> source_start;
    std::vector<PileIndex> sources;

    std::span<const PileIndex> from(PileIndex a) const {
      return {targets.data() + start[a], targets.data() + start[a + 1]};
    }
    std::span<const PileIndex> to(PileIndex b) const {
      return {sources.data() + source_start[b], sources.data() + source_start[b + 1]};
    }
    void reverse(std::size_t n);
  };

 private:
  Piles piles_;
  Limits limits_;
  SpatialGrid grid_;
  Graph steps_;
  Graph jumps_;
  Graph partners_;
  std::vector<char> shareable_;
};

// True when moving a foot from plate a to plate b keeps within the L3 limits.
bool step_within_limits(const Pile& a, const Pile& b, const Limits& limits);

}  // namespace liondance::planner
