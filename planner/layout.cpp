// The pile arrangement module: generated pole sets, each with a legal start and goal, checked
// solvable with the planner before it is returned.
//
// Layouts (docs/layouts.md is written from this block)
// -------------------------------------------------------------------------------------------
// Units metres, z up. Every layout runs along +x: the start stance stands at the low-x end
// facing +x (along the lane), the goal stance at the high-x end facing the same way. All plates
// have radius 0.19 m (38 cm); centres are at least 0.48 m apart (plates >= 0.10 m apart, pole
// gaps >= ~0.4 m as in real sets). Counts: at least 12 piles for every kind.
//
//  Relief: heights come from a smooth value per pile (below), scaled to as much relief as the
//    kind's height range allows while any two piles within 1 m differ by at most a slope cap
//    times their distance (measured on the actual piles), at a random base height.
//
//  competition (default 21 poles, 12..400): a winding lane of rows 2 or 3 poles wide (about
//    count / 2.5 rows; which rows are 3 wide is random). Rows 0.60-0.75 m apart along x, poles
//    0.56-0.66 m apart across a row, 2-wide rows sitting between a 3-wide row's poles;
//    +-0.015 m placement jitter. The lane's centre line swings sideways as a sinusoid
//    (amplitude 0.25-0.7 m, wavelength 5-8 m, at most 0.5 m sideways per metre along).
//    Heights 1.20-2.50 m (the competition range): a profile along the lane, 0.75 of a long
//    wave (0.6-1.1 lane lengths, at least 3.5 m) plus 0.25 of a short one (2.5-4 m), so it
//    rises and falls; slope cap 0.55 m/m, then +-0.03 m jitter per pole: poles of neighbouring
//    rows (<= ~0.78 m apart) differ by less than max_step_up (0.5 m).
//  grid (default 24, 12..65,535): rows x cols with rows across = max(3, round(sqrt(count /
//    2.5))), so the set is about 2.5 times longer than wide (a 3-wide lane up to ~35 poles,
//    then wider); cols = ceil(count / rows); the missing poles (fewer than one row) come off
//    the edges of the columns nearest the middle, one per column, alternating sides, so both
//    ends stay full. Spacing 0.62-0.72 m along x, 0.60-0.70 m across. Heights 0.80-2.00 m,
//    smooth field, slope cap 0.55 m/m.
//  quincunx (default 23, 12..65,535): the plum-blossom pattern: columns 0.46-0.52 m apart
//    along x holding alternately `rows` and rows - 1 poles 0.80-0.90 m apart across, the short
//    columns offset by half a spacing (nearest neighbours diagonal, 0.61-0.69 m apart). rows is
//    the r >= 3 for which a ~2.5:1 set (4 (r - 1) columns) best fits count; surplus poles come
//    off the long columns nearest the middle. Heights 0.80-2.00 m, smooth field, slope cap
//    0.55 m/m.
//  random (default 60, the paper's field size; 12..65,535): Poisson-disk sampling (Bridson's
//    algorithm on a background grid) with minimum centre distance 0.52 m in a strip about
//    0.40 m^2 per pile, 2.5:1 along x and at least 2.2 m wide; the count nearest the start end
//    are kept, so the count is exact and there is no hole wider than the disk. Nearest
//    neighbours sit 0.52-0.65 m apart (mean ~0.57). Heights 0.60-2.00 m, smooth field, slope
//    cap 0.5 m/m. 10,000 piles generate (and are checked solvable) in about 0.1 s.
//  Smooth field: a weighted sum of three plane waves, random directions, wavelengths 3-8 m.
//
// Start and goal: near each end, the 14 piles nearest an anchor point 0.6 m in from the end on
// the lane's centre line are tried as every ordered quadruple; among the legal ones
// (is_legal) the lowest posture_cost + max(0, connection_cost - 4) (no stance far beyond the
// tail dancer's reach of the head dancer's waist: reach(q) past 1.5 m) + 4 (1 - cos(facing vs
// lane direction)) + |cos(each dancer's feet line vs facing)| (feet side by side) + distance of
// the stance's centre from the anchor wins. The goal uses none of the start's piles.
//
// Solvable: Planner(piles, limits).plan(start, goal) with the default options and at most
// 2,000,000 expansions must find a plan, and the connection bound (least widest reach of any
// path) must be within 1.5 m, else the next attempt runs with a seed derived from (kind,
// seed, attempt); after 16 attempts std::runtime_error.
//
// --tall K (the paper's Figure 8): with the found plan, the piles it steps on (not the start's
// or goal's) are tried, those stepped on nearest the middle of the plan first: one is raised
// to (its tallest neighbour within max_step) + max_step_up + 0.4 m, at most 3.5 m, so no leg can
// climb onto it; the raise is kept if the layout stays solvable (the next tries then come from
// the new plan), else undone. This stops at K raised or when no candidate is left, so as many
// as possible up to K are raised (a greedy maximal set: each kept raise leaves the set
// solvable); Layout::raised lists them in the order raised. When fewer than K could be raised
// (a narrow lane where every pole is needed), the next attempts' fields are tried too and the
// first with K raised, else the one with the most, is returned.
//
// Determinism: own xoshiro256** generator seeded by splitmix64, own sine (a polynomial), only
// +, -, *, / and sqrt on doubles, stable sorts with index tie-breaks: the same options give
// bitwise the same piles on every machine.

#include "planner/layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "core/det_math.h"
#include "planner/connection_bound.h"
#include "planner/legality.h"
#include "planner/search.h"
#include "planner/text.h"

namespace liondance::planner {

const char* layout_name(LayoutKind k) {
  switch (k) {
    case LayoutKind::kCompetition:
      return "competition";
    case LayoutKind::kGrid:
      return "grid";
    case LayoutKind::kQuincunx:
      return "quincunx";
    case LayoutKind::kRandom:
      return "random";
  }
  return "unknown";
}

std::optional<LayoutKind> layout_from_name(const std::string& name) {
  for (LayoutKind k :
       {LayoutKind::kCompetition, LayoutKind::kGrid, LayoutKind::kQuincunx, LayoutKind::kRandom})
    if (name == layout_name(k)) return k;
  return std::nullopt;
}

LayoutSpec layout_spec(LayoutKind k) {
  switch (k) {
    case LayoutKind::kCompetition:
      return {21, 12, 400, 1.2, 2.5};
    case LayoutKind::kGrid:
      return {24, 12, int(kMaxPiles), 0.8, 2.0};
    case LayoutKind::kQuincunx:
      return {23, 12, int(kMaxPiles), 0.8, 2.0};
    case LayoutKind::kRandom:
      return {60, 12, int(kMaxPiles), 0.6, 2.0};
  }
  throw std::invalid_argument("layout: unknown kind");
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPlateRadius = 0.19;
constexpr double kMinCentreDistance = 0.48;  // plates at least 0.10 m apart
constexpr int kAttempts = 16;
constexpr std::size_t kMaxExpansions = 2'000'000;
constexpr double kTallCap = 3.5;
constexpr double kTallMargin = 0.4;
// Start and goal: connection_cost up to this is left to the natural-stance terms (reach(q) up to
// 1.5 m). Scoring all of it moved most layouts' stances, and the paper's-cost plans from them
// brought the animator joint-limit and body-contact faults it has no answer for yet.
constexpr double kStanceReachFree = 4.0;
// Crossable connected: some legal path from start to goal keeps connection_reach within this
// (connection_cost 4), the reach at which the tail dancer's hands still find the head
// dancer's waist standing (anim.md, Status). A field that forces more makes the dancers let go.
constexpr double kConnectedReach = 1.5;

// Random numbers ----------------------------------------------------------------------------

std::uint64_t splitmix64(std::uint64_t& state) {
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

std::uint64_t attempt_seed(LayoutKind kind, std::uint64_t seed, int attempt) {
  std::uint64_t s = seed ^ (std::uint64_t(int(kind) + 1) << 56);
  std::uint64_t a = splitmix64(s);
  s = a ^ std::uint64_t(attempt) * 0xd1b54a32d192ed03ull;
  return splitmix64(s);
}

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

// Calls fn(i, j, distance) once for every pair i < j of piles whose centres lie within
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
// piles within 1 m of each other differ by at most slope_cap metres per metre (measured on
// the actual piles, so it holds whatever the waves), at a random base height; then +-jitter.
void fit_heights(Piles& piles, const std::vector<double>& f, Rng& rng, double lo, double hi,
                 double slope_cap, double jitter) {
  double f_min = std::numeric_limits<double>::infinity(), f_max = -f_min, gradient = 0.0;
  for (std::size_t i = 0; i < piles.size(); ++i) {
    f_min = std::min(f_min, f[i]);
    f_max = std::max(f_max, f[i]);
  }
  for_each_pair_within(piles, 1.0, [&](std::size_t i, std::size_t j, double d) {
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

// Drafts ------------------------------------------------------------------------------------

// A generated field before the start and goal are chosen.
struct Draft {
  Piles piles;
  Vec2 start_anchor, start_dir;  // where the start stance's centre should be, and its facing
  Vec2 goal_anchor, goal_dir;
};

Pile plate(double x, double y, double h) {
  return {x, y, h, kPlateRadius};
}

Vec2 unit(Vec2 v) {
  double n = std::sqrt(dot(v, v));
  return n > 0.0 ? (1.0 / n) * v : Vec2{1.0, 0.0};
}

Draft competition(int n, Rng& rng) {
  // Rows of 2 or 3 poles summing to n: m rows, n - 2m of them 3 wide, chosen at random.
  const int m_lo = (n + 2) / 3, m_hi = n / 2;
  const int m = std::clamp(int(std::lround(n / 2.5)) + rng.below(3) - 1, m_lo, m_hi);
  std::vector<int> width(m, 2), order(m);
  std::iota(order.begin(), order.end(), 0);
  for (int i = 0; i < n - 2 * m; ++i) {
    std::swap(order[i], order[i + rng.below(m - i)]);
    width[order[i]] = 3;
  }

  // Row positions along x, the winding centre line, the height profile
  std::vector<double> xs(m, 0.0);
  for (int i = 1; i < m; ++i)
    xs[i] = xs[i - 1] + rng.uniform(0.60, 0.75);
  const double length = xs[m - 1];
  const double across = rng.uniform(0.56, 0.66);
  const double wind_lambda = rng.uniform(5.0, 8.0);
  const double wind_k = 2.0 * kPi / wind_lambda;
  const double wind_amp = std::min(rng.uniform(0.25, 0.7), 0.5 / wind_k);  // <= 0.5 m/m
  const double wind_phase = rng.uniform(0.0, 2.0 * kPi);
  auto centre_y = [&](double x) { return wind_amp * det_sin(wind_k * x + wind_phase); };
  auto direction = [&](double x) {
    return unit({1.0, wind_amp * wind_k * det_cos(wind_k * x + wind_phase)});
  };

  const double k1 = 2.0 * kPi / std::max(3.5, rng.uniform(0.6, 1.1) * length);
  const double k2 = 2.0 * kPi / rng.uniform(2.5, 4.0);
  const double p1 = rng.uniform(0.0, 2.0 * kPi), p2 = rng.uniform(0.0, 2.0 * kPi);

  Draft d;
  std::vector<double> profile;
  for (int i = 0; i < m; ++i) {
    const double cy = centre_y(xs[i]);
    for (int j = 0; j < width[i]; ++j) {
      double offset = (j - 0.5 * (width[i] - 1)) * across;
      double x = xs[i] + rng.uniform(-0.015, 0.015);
      double y = cy + offset + rng.uniform(-0.015, 0.015);
      d.piles.push_back(plate(x, y, 0.0));
      profile.push_back(0.75 * det_sin(k1 * xs[i] + p1) + 0.25 * det_sin(k2 * xs[i] + p2));
    }
  }
  const LayoutSpec spec = layout_spec(LayoutKind::kCompetition);
  fit_heights(d.piles, profile, rng, spec.min_height, spec.max_height, 0.55, 0.03);
  d.start_anchor = {0.6, centre_y(0.6)};
  d.start_dir = direction(0.6);
  d.goal_anchor = {length - 0.6, centre_y(length - 0.6)};
  d.goal_dir = direction(length - 0.6);
  return d;
}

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

// Checks and stances ------------------------------------------------------------------------

bool plates_apart(const Piles& piles) {
  bool apart = true;
  for_each_pair_within(piles, 1.0, [&](std::size_t i, std::size_t j, double d) {
    apart = apart && d >= std::max(kMinCentreDistance, piles[i].radius + piles[j].radius + 0.10);
  });
  return apart;
}

std::optional<Configuration> pick_stance(const Piles& piles, const Limits& limits, Vec2 anchor,
                                         Vec2 dir, const std::vector<PileIndex>& exclude) {
  // The 14 piles nearest the anchor (ties by index), minus the excluded ones.
  std::vector<PileIndex> near;
  for (PileIndex i = 0; i < piles.size(); ++i)
    if (std::find(exclude.begin(), exclude.end(), i) == exclude.end()) near.push_back(i);
  auto dist2 = [&](PileIndex i) {
    Vec2 v = piles[i].ground() - anchor;
    return dot(v, v);
  };
  std::stable_sort(near.begin(), near.end(),
                   [&](PileIndex a, PileIndex b) { return dist2(a) < dist2(b); });
  if (near.size() > 14) near.resize(14);

  std::optional<Configuration> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (PileIndex a : near)
    for (PileIndex b : near)
      for (PileIndex c : near)
        for (PileIndex e : near) {
          Configuration q{{a, b, c, e}};
          if (a == b || c == e || !is_legal(piles, limits, q)) continue;
          Vec2 head = 0.5 * (piles[a].ground() + piles[b].ground());
          Vec2 tail = 0.5 * (piles[c].ground() + piles[e].ground());
          Vec2 centre = 0.5 * (head + tail) - anchor;
          Vec2 facing = unit(head - tail);
          // Natural stances: facing along the lane, each dancer's feet side by side across it,
          // the dancers within reach of each other.
          double score = posture_cost(piles, limits, q) +
                         std::max(0.0, connection_cost(piles, q) - kStanceReachFree) +
                         4.0 * (1.0 - dot(facing, dir)) +
                         std::abs(dot(unit(piles[a].ground() - piles[b].ground()), facing)) +
                         std::abs(dot(unit(piles[c].ground() - piles[e].ground()), facing)) +
                         std::sqrt(dot(centre, centre));
          if (score < best_score) {
            best_score = score;
            best = q;
          }
        }
  return best;
}

SearchOptions check_options() {
  SearchOptions o;
  o.max_expansions = kMaxExpansions;
  return o;
}

// Solvable, and crossable without the dancers letting go: a plan exists and the connection
// bound (the least widest reach of any path) is within kConnectedReach. The plan, else nothing
// with the reason in `why`.
std::optional<Plan> solve(const Piles& piles, const Limits& limits, const Configuration& start,
                          const Configuration& goal, std::string* why = nullptr) {
  Planner planner(piles, limits);
  Plan plan = planner.plan(start, goal, check_options());
  if (plan.status != PlanStatus::kFound) {
    if (why) *why = "no plan from start to goal (" + std::string(status_name(plan.status)) + ")";
    return std::nullopt;
  }
  const ConnectionBound bound =
      connection_bound(planner.field(), start, goal, kMaxExpansions, kConnectedReach);
  if (bound.status == PlanStatus::kFound) return plan;
  if (why)
    *why = bound.status == PlanStatus::kNoPath
               ? "every path makes the tail dancer reach more than " +
                     format_text("%.2f m", kConnectedReach) +
                     " for the head dancer's waist (at least " +
                     format_text("%.3f m", bound.reach) + ")"
               : "the connection bound gave up";
  return std::nullopt;
}

// The --tall pass: see the comment block at the top.
void raise_tall(Layout& layout, const Limits& limits, Plan plan, int tall) {
  const Piles base = layout.piles;
  std::vector<bool> tried(base.size(), false);
  for (int k = 0; k < kLegCount; ++k)
    tried[layout.start[k]] = tried[layout.goal[k]] = true;

  while (int(layout.raised.size()) < tall) {
    // Candidates: piles the current plan steps on, nearest the plan's middle step first.
    const int steps = int(plan.configurations.size());
    std::vector<std::pair<int, PileIndex>> candidates;  // (distance from the middle, pile)
    std::vector<bool> listed(base.size(), false);
    for (int i = 0; i < steps; ++i)
      for (int k = 0; k < kLegCount; ++k) {
        PileIndex p = plan.configurations[i][k];
        if (tried[p] || listed[p]) continue;
        listed[p] = true;
        candidates.push_back({std::abs(2 * i - steps), p});
      }
    std::stable_sort(candidates.begin(), candidates.end());
    bool kept = false;
    for (auto [unused, p] : candidates) {
      tried[p] = true;
      // Tallest neighbour within a step, on the base heights so two raised poles next to each
      // other do not push each other up.
      double top = 0.0;
      for (PileIndex o = 0; o < base.size(); ++o) {
        Vec2 v = base[o].ground() - base[p].ground();
        if (o != p && dot(v, v) <= limits.max_step * limits.max_step)
          top = std::max(top, base[o].height);
      }
      double h = std::min(kTallCap, top + limits.max_step_up + kTallMargin);
      if (!(h > top + limits.max_step_up + 0.05) || !(h > base[p].height)) continue;
      layout.piles[p].height = h;
      std::optional<Plan> next = solve(layout.piles, limits, layout.start, layout.goal);
      if (next) {
        layout.raised.push_back(p);
        plan = *std::move(next);
        kept = true;
        break;
      }
      layout.piles[p].height = base[p].height;
    }
    if (!kept) break;
  }
}

}  // namespace

Layout generate_layout(const LayoutOptions& options, const Limits& limits) {
  const LayoutKind kind = options.kind;
  const LayoutSpec spec = layout_spec(kind);
  const int n = options.count == 0 ? spec.default_count : options.count;
  if (n < spec.min_count || n > spec.max_count)
    throw std::invalid_argument(
        std::string("layout ") + layout_name(kind) + ": count " + std::to_string(n) +
        " is outside " + std::to_string(spec.min_count) + ".." + std::to_string(spec.max_count));
  if (options.tall < 0)
    throw std::invalid_argument("layout: tall must be >= 0, got " + std::to_string(options.tall));

  std::string why = "no attempt produced a field";
  std::optional<Layout> best_tall;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Rng rng(attempt_seed(kind, options.seed, attempt));
    Draft d;
    switch (kind) {
      case LayoutKind::kCompetition:
        d = competition(n, rng);
        break;
      case LayoutKind::kGrid:
        d = grid(n, rng);
        break;
      case LayoutKind::kQuincunx:
        d = quincunx(n, rng);
        break;
      case LayoutKind::kRandom:
        d = random_field(n, rng);
        break;
    }
    if (int(d.piles.size()) != n || !plates_apart(d.piles)) {
      why = "the generated field had overlapping plates";
      continue;
    }
    auto start = pick_stance(d.piles, limits, d.start_anchor, d.start_dir, {});
    if (!start) {
      why = "no legal start stance near the start end";
      continue;
    }
    std::vector<PileIndex> used(start->legs.begin(), start->legs.end());
    auto goal = pick_stance(d.piles, limits, d.goal_anchor, d.goal_dir, used);
    if (!goal) {
      why = "no legal goal stance near the goal end";
      continue;
    }
    std::optional<Plan> plan = solve(d.piles, limits, *start, *goal, &why);
    if (!plan) continue;
    Layout layout{std::move(d.piles), *start, *goal, {}};
    if (options.tall == 0) return layout;
    // A narrow lane may have no pole that can be raised without cutting it: try the next
    // attempt's field, keeping the one with the most raised poles.
    raise_tall(layout, limits, *std::move(plan), options.tall);
    if (int(layout.raised.size()) == options.tall) return layout;
    if (!best_tall || layout.raised.size() > best_tall->raised.size())
      best_tall = std::move(layout);
  }
  if (best_tall) return *std::move(best_tall);
  throw std::runtime_error(std::string("layout ") + layout_name(kind) + " seed " +
                           std::to_string(options.seed) + ": no solvable layout in " +
                           std::to_string(kAttempts) + " attempts; last: " + why);
}

}  // namespace liondance::planner
