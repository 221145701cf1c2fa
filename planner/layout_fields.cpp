// The lattice and scattered kinds: grid, quincunx and random (docs/layouts.md, Kinds), and the
// heights every kind takes from a smooth value.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "planner/layout.h"
#include "planner/layout_draft.h"

namespace liondance::planner::layout_detail {

Waves random_waves(Rng& rng, int count, double lambda_lo, double lambda_hi) {
  Waves f;
  double total = 0.0;
  for (int i = 0; i < count; ++i) {
    double k = 2.0 * kPi / rng.uniform(lambda_lo, lambda_hi);
    double angle = rng.uniform(0.0, 2.0 * kPi);
    double weight = rng.uniform(0.5, 1.0);
    f.waves.push_back(
        {k * det_cos(angle), k * det_sin(angle), rng.uniform(0.0, 2.0 * kPi), weight});
    total += weight;
  }
  for (Waves::Wave& w : f.waves)
    w.weight /= total;
  return f;
}

void fit_heights(Piles& piles, const std::vector<double>& f, Rng& rng, double lo, double hi,
                 double slope_cap, double jitter, double neighbourhood) {
  double f_min = std::numeric_limits<double>::infinity(), f_max = -f_min, gradient = 0.0;
  for (std::size_t i = 0; i < piles.size(); ++i) {
    f_min = std::min(f_min, f[i]);
    f_max = std::max(f_max, f[i]);
  }
  for_each_pair_within(piles, neighbourhood, [&](std::size_t i, std::size_t j, double d) {
    if (d > 0.0) gradient = std::max(gradient, std::abs(f[i] - f[j]) / d);
  });
  const double span = hi - lo - 2.0 * jitter;
  double scale = f_max > f_min ? span / (f_max - f_min) : 0.0;
  if (gradient > 0.0) scale = std::min(scale, slope_cap / gradient);
  const double relief = scale * (f_max - f_min);
  const double base = rng.uniform(lo + jitter, hi - jitter - relief);
  for (std::size_t i = 0; i < piles.size(); ++i) {
    double h = base + scale * (f[i] - f_min) + (jitter > 0.0 ? rng.uniform(-jitter, jitter) : 0.0);
    piles[i].height = std::clamp(h, lo, hi);
  }
}

namespace {

// Heights for grid, quincunx and random from a smooth field.
void shade(Piles& piles, Rng& rng, LayoutKind kind, double slope_cap) {
  const double lo = layout_spec(kind).min_height, hi = layout_spec(kind).max_height;
  const Waves waves = random_waves(rng, 3, 3.0, 8.0);
  std::vector<double> f;
  for (const Pile& p : piles)
    f.push_back(waves(p.x, p.y));
  fit_heights(piles, f, rng, lo, hi, slope_cap, 0.0);
}

void set_ends(Draft& d, double x_min, double x_max) {
  d.start_anchor = {x_min + 0.6, 0.0};
  d.goal_anchor = {x_max - 0.6, 0.0};
  d.start_dir = d.goal_dir = {1.0, 0.0};
}

// Columns of a lattice along x (each a list of y), trimmed to exactly n poles by taking one
// edge pole off each of the `excess` columns nearest the middle that have at least `min_keep`
// + 1 poles (alternating the edge), so both ends stay full.
Piles columns_to_piles(std::vector<std::vector<double>> cols, double dx, int n, int min_keep) {
  int total = 0;
  for (const auto& c : cols)
    total += int(c.size());
  int excess = total - n;
  std::vector<int> order(cols.size());
  std::iota(order.begin(), order.end(), 0);
  const double middle = 0.5 * (double(cols.size()) - 1.0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(a - middle) < std::abs(b - middle); });
  bool top = true;
  for (int c : order) {
    if (excess == 0) break;
    if (int(cols[c].size()) <= min_keep) continue;
    if (top)
      cols[c].pop_back();
    else
      cols[c].erase(cols[c].begin());
    top = !top;
    --excess;
  }
  if (excess != 0) throw std::logic_error("layout: could not trim the lattice");
  Piles piles;
  for (std::size_t i = 0; i < cols.size(); ++i)
    for (double y : cols[i])
      piles.push_back(plate(dx * double(i), y, 0.0));
  return piles;
}

}  // namespace

Draft grid(int n, Rng& rng) {
  const int rows = std::max(3, int(std::lround(std::sqrt(n / 2.5))));
  const int cols = (n + rows - 1) / rows;
  const double dx = rng.uniform(0.62, 0.72), dy = rng.uniform(0.60, 0.70);
  std::vector<std::vector<double>> lattice(cols);
  for (auto& c : lattice)
    for (int j = 0; j < rows; ++j)
      c.push_back((j - 0.5 * (rows - 1)) * dy);
  Draft d;
  d.piles = columns_to_piles(lattice, dx, n, 2);
  shade(d.piles, rng, LayoutKind::kGrid, 0.55);
  set_ends(d, 0.0, dx * (cols - 1));
  return d;
}

Draft quincunx(int n, Rng& rng) {
  // Poles in c columns alternating r, r - 1: about c (r - 1/2); 2.5:1 wants c ~ 4 (r - 1).
  int rows = 3;
  for (int r = 3; r < 200; ++r)
    if (std::abs(4.0 * (r - 1) * (r - 0.5) - n) < std::abs(4.0 * (rows - 1) * (rows - 0.5) - n))
      rows = r;
  const double dx = rng.uniform(0.46, 0.52), dy = rng.uniform(0.80, 0.90);
  std::vector<std::vector<double>> lattice;
  for (int total = 0; total < n;) {
    int size = lattice.size() % 2 == 0 ? rows : rows - 1;
    std::vector<double> c;
    for (int j = 0; j < size; ++j)
      c.push_back((j - 0.5 * (size - 1)) * dy);
    lattice.push_back(c);
    total += size;
  }
  const int cols = int(lattice.size());
  Draft d;
  d.piles = columns_to_piles(lattice, dx, n, rows - 1);  // only the long columns lose poles
  shade(d.piles, rng, LayoutKind::kQuincunx, 0.55);
  set_ends(d, 0.0, dx * (cols - 1));
  return d;
}

// Poisson-disk points (Bridson's algorithm: candidates in the annulus r..2r around an active
// point, a background grid of r / sqrt(2) cells holding one point each) fill a rectangle a
// good deal longer than needed; the n points nearest the start end (smallest x) are kept, so
// the count is exact and the kept part is a maximal Poisson-disk set: no hole of radius r.
Draft random_field(int n, Rng& rng) {
  const double r = 0.52;              // minimum centre distance
  const double area_per_pile = 0.40;  // what a maximal set at this r gives, about
  const double width = std::max(2.2, std::sqrt(n * area_per_pile / 2.5));
  const double length = 1.4 * n * area_per_pile / width + 2.0;
  const double cell = r / std::sqrt(2.0);
  const int nx = int(length / cell) + 1, ny = int(width / cell) + 1;
  std::vector<int> cells(std::size_t(nx) * ny, -1);
  std::vector<Vec2> points;
  std::vector<int> active;
  auto add = [&](Vec2 p) {
    cells[std::size_t(int(p.y / cell)) * nx + int(p.x / cell)] = int(points.size());
    active.push_back(int(points.size()));
    points.push_back(p);
  };
  auto free = [&](Vec2 p) {
    const int cx = int(p.x / cell), cy = int(p.y / cell);
    for (int j = std::max(0, cy - 2); j <= std::min(ny - 1, cy + 2); ++j)
      for (int i = std::max(0, cx - 2); i <= std::min(nx - 1, cx + 2); ++i) {
        int o = cells[std::size_t(j) * nx + i];
        if (o < 0) continue;
        Vec2 v = points[o] - p;
        if (dot(v, v) < r * r) return false;
      }
    return true;
  };
  add({rng.uniform(0.0, length), rng.uniform(0.0, width)});
  while (!active.empty()) {
    const int slot = rng.below(int(active.size()));
    const Vec2 p = points[active[slot]];
    bool placed = false;
    for (int t = 0; t < 30 && !placed; ++t) {
      const double angle = rng.uniform(0.0, 2.0 * kPi);
      const double radius = r * std::sqrt(1.0 + 3.0 * rng.uniform());  // uniform in the annulus
      const Vec2 q{p.x + radius * det_cos(angle), p.y + radius * det_sin(angle)};
      if (q.x < 0.0 || q.x >= length || q.y < 0.0 || q.y >= width || !free(q)) continue;
      add(q);
      placed = true;
    }
    if (!placed) {
      active[slot] = active.back();
      active.pop_back();
    }
  }
  if (int(points.size()) < n) return {};
  // Keep the n points nearest the start end; ties (never in practice) by y.
  std::stable_sort(points.begin(), points.end(),
                   [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  Draft d;
  const double x0 = points[0].x;
  for (int i = 0; i < n; ++i)
    d.piles.push_back(plate(points[i].x - x0, points[i].y - 0.5 * width, 0.0));
  shade(d.piles, rng, LayoutKind::kRandom, 0.5);
  set_ends(d, 0.0, d.piles.back().x);
  return d;
}

}  // namespace liondance::planner::layout_detail
