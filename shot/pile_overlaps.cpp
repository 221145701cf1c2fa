#include "shot/pile_overlaps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace liondance::shot::detail {

namespace {

// Plates are sorted into levels by radius: level e holds radii in (2^(e-1), 2^e], in a grid of
// cells 2^(e+1) wide, so a plate of level e meets a plate of the same or a higher level only in
// the 3 x 3 cells around it at that level. Each plate is also entered at every higher level's
// grid of smaller plates, so a large plate finds the smaller ones near it in its own 3 x 3
// cells. Until the first overlap no two plates overlap, which bounds how many of a level fit in
// a cell and how many large plates any small one is near: each look finds a bounded number.
class LevelGrids {
 public:
  // Only the levels some plate has get grids: a set of one plate size has one.
  explicit LevelGrids(const planner::Piles& piles) : piles_(piles) {
    const int levels = level_of(kMaxPileRadius) - level_of(kMinPileRadius) + 1;
    own_.resize(std::size_t(levels));
    smaller_.resize(std::size_t(levels));
    std::vector<bool> used(std::size_t(levels), false);
    for (const planner::Pile& p : piles)
      used[std::size_t(index(p.radius))] = true;
    for (int level = 0; level < levels; ++level)
      if (used[std::size_t(level)]) present_.push_back(level);
  }

  // The first earlier plate that `j` overlaps, or piles.size().
  std::size_t first_met(std::size_t j) const {
    const planner::Pile& b = piles_[j];
    const int lb = index(b.radius);
    std::size_t first = piles_.size();
    auto look = [&](const Grid& grid, int level) {
      const double cell = cell_size(level);
      const std::int64_t cx = cell_of(b.x, cell), cy = cell_of(b.y, cell);
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          auto it = grid.find({cx + dx, cy + dy});
          if (it == grid.end()) continue;
          for (std::uint32_t i : it->second) {
            const planner::Pile& a = piles_[i];
            if (i < first && std::hypot(a.x - b.x, a.y - b.y) < a.radius + b.radius) first = i;
          }
        }
    };
    for (int level : present_)
      if (level >= lb) look(own_[std::size_t(level)], level);
    look(smaller_[std::size_t(lb)], lb);
    return first;
  }

  void add(std::size_t j) {
    const planner::Pile& p = piles_[j];
    const int lp = index(p.radius);
    auto enter = [&](Grid& grid, int level) {
      const double cell = cell_size(level);
      grid[{cell_of(p.x, cell), cell_of(p.y, cell)}].push_back(std::uint32_t(j));
    };
    enter(own_[std::size_t(lp)], lp);
    for (int level : present_)
      if (level > lp) enter(smaller_[std::size_t(level)], level);
  }

 private:
  struct Cell {
    std::int64_t x, y;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  };
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return std::size_t(std::uint64_t(c.x) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(c.y));
    }
  };
  using Grid = std::unordered_map<Cell, std::vector<std::uint32_t>, CellHash>;

  // e with radius in (2^(e-1), 2^e].
  static int level_of(double radius) {
    int e = 0;
    const double m = std::frexp(radius, &e);  // radius = m 2^e, m in [0.5, 1)
    return m == 0.5 ? e - 1 : e;
  }
  static int index(double radius) {
    return std::clamp(level_of(radius) - level_of(kMinPileRadius), 0,
                      level_of(kMaxPileRadius) - level_of(kMinPileRadius));
  }
  static double cell_size(int index) { return std::ldexp(2.0, index + level_of(kMinPileRadius)); }
  static std::int64_t cell_of(double coordinate, double cell) {
    // Clamping keeps huge coordinates from overflowing; it only merges far-away cells.
    return static_cast<std::int64_t>(std::clamp(std::floor(coordinate / cell), -1e15, 1e15));
  }

  const planner::Piles& piles_;
  std::vector<int> present_;  // the levels some plate has, ascending
  std::vector<Grid> own_, smaller_;
};

}  // namespace

std::optional<std::pair<std::size_t, std::size_t>> first_overlap(const planner::Piles& piles) {
  LevelGrids grids(piles);
  for (std::size_t j = 0; j < piles.size(); ++j) {
    const std::size_t i = grids.first_met(j);
    if (i < piles.size()) return std::pair{j, i};
    grids.add(j);
  }
  return std::nullopt;
}

}  // namespace liondance::shot::detail
