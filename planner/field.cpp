#include "planner/field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/move.h"

namespace liondance::planner {

SpatialGrid::SpatialGrid(const Piles& piles, double cell_size) : cell_(cell_size) {
  if (piles.empty()) return;
  double max_x = piles[0].x, max_y = piles[0].y;
  min_x_ = piles[0].x;
  min_y_ = piles[0].y;
  for (const Pile& p : piles) {
    min_x_ = std::min(min_x_, p.x);
    min_y_ = std::min(min_y_, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  // A sparse field spread over a huge area must not allocate a huge grid: grow the cells.
  const double kMaxCells = 4.0 * double(piles.size()) + 16.0;
  while (((max_x - min_x_) / cell_ + 1.0) * ((max_y - min_y_) / cell_ + 1.0) > kMaxCells)
    cell_ *= 2.0;
  nx_ = int((max_x - min_x_) / cell_) + 1;
  ny_ = int((max_y - min_y_) / cell_) + 1;

  // Counting sort of the piles into cells (CSR), so each cell lists its piles in index order.
  std::vector<std::uint32_t> cell_of(piles.size());
  cell_start_.assign(std::size_t(nx_) * ny_ + 1, 0);
  for (std::size_t i = 0; i < piles.size(); ++i) {
    int cx = std::min(nx_ - 1, int((piles[i].x - min_x_) / cell_));
    int cy = std::min(ny_ - 1, int((piles[i].y - min_y_) / cell_));
    cell_of[i] = std::uint32_t(cy * nx_ + cx);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c)
    cell_start_[c] += cell_start_[c - 1];
  cell_piles_.resize(piles.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < piles.size(); ++i)
    cell_piles_[fill[cell_of[i]]++] = PileIndex(i);
}

std::vector<PileIndex> SpatialGrid::within(const Piles& piles, Vec2 centre, double radius) const {
  std::vector<PileIndex> found;
  if (nx_ == 0) return found;
  int x0 = std::max(0, int(std::floor((centre.x - radius - min_x_) / cell_)));
  int x1 = std::min(nx_ - 1, int(std::floor((centre.x + radius - min_x_) / cell_)));
  int y0 = std::max(0, int(std::floor((centre.y - radius - min_y_) / cell_)));
  int y1 = std::min(ny_ - 1, int(std::floor((centre.y + radius - min_y_) / cell_)));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      std::size_t c = std::size_t(cy) * nx_ + cx;
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        PileIndex i = cell_piles_[k];
        if (length(piles[i].ground() - centre) <= radius) found.push_back(i);
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

bool step_within_limits(const Pile& a, const Pile& b, const Limits& limits) {
  const double dz = b.height - a.height;
  return length(b.ground() - a.ground()) <= limits.max_step && dz <= limits.max_step_up &&
         -dz <= limits.max_step_down;
}

namespace {

// Distance from p to the segment ab (all on the ground plane).
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return length(p - (a + t * ab));
}

}  // namespace

void Field::Graph::reverse(std::size_t n) {
  // The same edges grouped by target (a counting sort keeps sources in index order).
  source_start.assign(n + 1, 0);
  for (PileIndex b : targets)
    ++source_start[b + 1];
  for (std::size_t i = 1; i < source_start.size(); ++i)
    source_start[i] += source_start[i - 1];
  sources.resize(targets.size());
  std::vector<std::uint32_t> fill(source_start.begin(), source_start.end() - 1);
  for (std::size_t a = 0; a < n; ++a)
    for (PileIndex b : from(PileIndex(a)))
      sources[fill[b]++] = PileIndex(a);
}

Field::Field(Piles piles, const Limits& limits) : piles_(std::move(piles)), limits_(limits) {
  if (piles_.size() > kMaxPiles)
    throw std::invalid_argument("a field holds at most " + std::to_string(kMaxPiles) + " piles");
  double max_radius = 0.0;
  for (const Pile& p : piles_)
    max_radius = std::max(max_radius, p.radius);
  grid_ = SpatialGrid(piles_, std::max(limits_.max_step, 0.05));

  // The moving foot passes over every plate its straight path crosses.
  const bool check_swing = std::isfinite(limits_.max_swing_lift);
  auto clear = [&](PileIndex a, PileIndex b) {
    if (!check_swing) return true;
    const Pile& from = piles_[a];
    const Pile& to = piles_[b];
    Vec2 mid = 0.5 * (from.ground() + to.ground());
    double reach = 0.5 * length(to.ground() - from.ground()) + max_radius;
    double top = std::max(from.height, to.height) + limits_.max_swing_lift;
    for (PileIndex c : grid_.within(piles_, mid, reach)) {
      if (c == a || c == b) continue;
      if (piles_[c].height > top &&
          distance_to_segment(piles_[c].ground(), from.ground(), to.ground()) < piles_[c].radius)
        return false;
    }
    return true;
  };

  // A hair wider than the largest limit, so rounding never drops a pair at a boundary.
  const double radius =
      (1.0 + 1e-9) *
      std::max({limits_.max_step, limits_.jumps() ? limits_.max_jump : 0.0, limits_.max_spread});
  for (Graph* g : {&steps_, &jumps_, &partners_})
    g->start.assign(piles_.size() + 1, 0);
  shareable_.resize(piles_.size());
  for (std::size_t a = 0; a < piles_.size(); ++a) {
    const Pile& from = piles_[a];
    shareable_[a] = from.radius >= limits_.shared_plate_radius;
    for (PileIndex b : grid_.within(piles_, from.ground(), radius)) {
      if (b == a) continue;
      const Pile& to = piles_[b];
      if (step_within_limits(from, to, limits_) && clear(PileIndex(a), b))
        steps_.targets.push_back(b);
      if (jump_within_limits(from, to, limits_) && clear(PileIndex(a), b))
        jumps_.targets.push_back(b);
      // Squared, as is_legal decides it, so no legal pair is missed at the boundary.
      const Vec2 v = to.ground() - from.ground();
      const double spread2 = dot(v, v);
      if (spread2 >= limits_.min_spread * limits_.min_spread &&
          spread2 <= limits_.max_spread * limits_.max_spread &&
          std::abs(to.height - from.height) <= limits_.max_height_gap)
        partners_.targets.push_back(b);
    }
    for (Graph* g : {&steps_, &jumps_, &partners_})
      g->start[a + 1] = std::uint32_t(g->targets.size());
  }
  for (Graph* g : {&steps_, &jumps_, &partners_})
    g->reverse(piles_.size());
}

void Field::landings(PileIndex left, PileIndex right, std::vector<Landing>& out) const {
  const std::span<const PileIndex> right_can = jumps_from(right);  // ascending
  auto reaches = [&](PileIndex b) {
    return std::binary_search(right_can.begin(), right_can.end(), b);
  };
  for (PileIndex a : jumps_from(left)) {
    // Pairs near each other only: the plate itself or one of its L4 partners.
    bool self_done = !shareable(a) || !reaches(a);
    for (PileIndex b : partners(a)) {
      if (!self_done && a < b) {
        out.push_back({a, a});
        self_done = true;
      }
      if (reaches(b)) out.push_back({a, b});
    }
    if (!self_done) out.push_back({a, a});
  }
}

}  // namespace liondance::planner
