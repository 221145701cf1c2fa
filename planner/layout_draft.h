#pragma once
// Shared by the layout generator's files (planner/layout*.cpp): its random numbers, heights from
// a smooth value, neighbour pairs, and the drafts (a field before its start and goal are
// chosen). docs/layouts.md has the geometry of every kind.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/det_math.h"
#include "planner/configuration.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::planner::layout_detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPlateRadius = 0.19;

// Random numbers ----------------------------------------------------------------------------

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// xoshiro256**: integer-only, so the same stream everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (std::uint64_t& w : s_)
      w = splitmix64(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return n > 0 ? int(next() % std::uint64_t(n)) : 0; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

// Smooth height field: a weighted sum of plane waves, in [-1, 1].
struct Waves {
  struct Wave {
    double kx, ky, phase, weight;
  };
  std::vector<Wave> waves;

  double operator()(double x, double y) const {
    double f = 0.0;
    for (const Wave& w : waves)
      f += w.weight * det_sin(w.kx * x + w.ky * y + w.phase);
    return f;
  }
};

Waves random_waves(Rng& rng, int count, double lambda_lo, double lambda_hi);

// `radius`, visiting only neighbouring cells of a background grid (fields of 10,000 piles).
template <class Fn>
void for_each_pair_within(const Piles& piles, double radius, Fn&& fn) {
  if (piles.empty()) return;
  double min_x = piles[0].x, min_y = piles[0].y, max_x = min_x, max_y = min_y;
  for (const Pile& p : piles) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  double cell = radius;
  while ((max_x - min_x) / cell * ((max_y - min_y) / cell) > 4.0 * double(piles.size()) + 64.0)
    cell *= 2.0;  // a sparse, spread-out field must not allocate a huge grid
  const int nx = int((max_x - min_x) / cell) + 1, ny = int((max_y - min_y) / cell) + 1;
  auto cell_of = [&](const Pile& p) {
    return std::pair{std::min(nx - 1, int((p.x - min_x) / cell)),
                     std::min(ny - 1, int((p.y - min_y) / cell))};
  };
  // Counting sort of the piles into cells (CSR).
  std::vector<std::uint32_t> start(std::size_t(nx) * ny + 1, 0), members(piles.size());
  for (const Pile& p : piles) {
    auto [cx, cy] = cell_of(p);
    ++start[std::size_t(cy) * nx + cx + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c)
    start[c] += start[c - 1];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < piles.size(); ++i) {
    auto [cx, cy] = cell_of(piles[i]);
    members[fill[std::size_t(cy) * nx + cx]++] = std::uint32_t(i);
  }
  for (std::size_t i = 0; i < piles.size(); ++i) {
    auto [cx, cy] = cell_of(piles[i]);
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x) {
        const std::size_t c = std::size_t(y) * nx + x;
        for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
          const std::size_t j = members[k];
          if (j <= i) continue;
          const double ex = piles[j].x - piles[i].x, ey = piles[j].y - piles[i].y;
          const double d2 = ex * ex + ey * ey;
          if (d2 <= radius * radius) fn(i, j, std::sqrt(d2));
        }
      }
  }
}

// Heights in lo..hi from a smooth value f per pile: as much relief as the range allows while
// piles within `neighbourhood` of each other differ by at most slope_cap metres per metre
// (measured on the actual piles, so it holds whatever the values), at a random base height;
// then +-jitter.
void fit_heights(Piles& piles, const std::vector<double>& f, Rng& rng, double lo, double hi,
                 double slope_cap, double jitter, double neighbourhood = 1.0);

// Drafts ------------------------------------------------------------------------------------

// A generated field before the start and goal are chosen.
struct Draft {
  Piles piles;
  Vec2 start_anchor, start_dir;  // where the start stance's centre should be, and its facing
  Vec2 goal_anchor, goal_dir;
  // A kind that designs its route (real competition sets) names its stances; the others leave
  // them to pick_stance near the anchors.
  std::optional<Configuration> start, goal;
};

inline Pile plate(double x, double y, double h) {
  return {x, y, h, kPlateRadius};
}

inline Vec2 unit(Vec2 v) {
  double n = std::sqrt(dot(v, v));
  return n > 0.0 ? (1.0 / n) * v : Vec2{1.0, 0.0};
}

// The kinds (planner/layout_competition.cpp, planner/layout_fields.cpp). An empty draft when
// this attempt's random choices gave no field. A real set's route is laid out for `limits`
// (its jumps, its separation, its grip: the performers' when the limits have none).
Draft competition_close(int n, Rng& rng);
Draft competition_real(int n, Rng& rng, const Limits& limits);
// Why no real set's route can be laid for these limits (its jumps at real spacing beyond the
// grip's reach, the jumps or the separation), else empty.
std::string real_route_refusal(const Limits& limits);
Draft grid(int n, Rng& rng);
Draft quincunx(int n, Rng& rng);
Draft random_field(int n, Rng& rng);

}  // namespace liondance::planner::layout_detail
