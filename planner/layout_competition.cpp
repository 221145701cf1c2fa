// Competition sets (docs/layouts.md, competition): a lane of rows across it, at the close
// spacing the single-step planner crosses, or at real competition spacing, crossed with jumps.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "planner/layout.h"
#include "planner/layout_draft.h"

namespace liondance::planner::layout_detail {

Draft competition_close(int n, Rng& rng) {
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
  const LayoutSpec spec = layout_spec(LayoutKind::kCompetition, LayoutSpacing::kClose);
  fit_heights(d.piles, profile, rng, spec.min_height, spec.max_height, 0.55, 0.03);
  d.start_anchor = {0.6, centre_y(0.6)};
  d.start_dir = direction(0.6);
  d.goal_anchor = {length - 0.6, centre_y(length - 0.6)};
  d.goal_dir = direction(length - 0.6);
  return d;
}

namespace {

// Real sets: the profile's top, then the tall poles' (the competition range).
constexpr double kRealProfileTop = 2.5;
constexpr double kRealTallTop = 3.0;
// The lion stands on plates at most this far apart (max_separation), so these are the poles a
// tall pole is climbed from and left for.
constexpr double kRealStanceReach = 1.6;

// The tall poles of a real set: the highest poles away from the ends (at least three rows
// apart) rise to what one jump up from their highest neighbour before them reaches (0.55 m,
// under max_jump_up) and one jump down to their highest neighbour after them (1.15 m, under
// max_jump_down), at most 3.0 m; one is kept only if it then stands 0.25 m above every
// neighbour. How many were raised.
int raise_summits(Piles& piles, const std::vector<int>& row_of, int count) {
  const int rows = row_of.back() + 1;
  std::vector<std::size_t> order;
  for (std::size_t p = 0; p < piles.size(); ++p)
    if (row_of[p] >= 2 && row_of[p] < rows - 2) order.push_back(p);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return piles[a].height > piles[b].height; });
  std::vector<int> raised_rows;
  for (std::size_t p : order) {
    if (int(raised_rows.size()) == count) break;
    if (std::any_of(raised_rows.begin(), raised_rows.end(),
                    [&](int r) { return std::abs(r - row_of[p]) < 3; }))
      continue;
    double before = -1.0, after = -1.0, highest = 0.0;
    for (std::size_t q = 0; q < piles.size(); ++q) {
      if (q == p || length(piles[q].ground() - piles[p].ground()) > kRealStanceReach) continue;
      highest = std::max(highest, piles[q].height);
      if (row_of[q] < row_of[p]) before = std::max(before, piles[q].height);
      if (row_of[q] > row_of[p]) after = std::max(after, piles[q].height);
    }
    if (before < 0.0 || after < 0.0) continue;
    const double h = std::min({kRealTallTop, before + 0.55, after + 1.15});
    if (h < highest + 0.25 || h < piles[p].height) continue;
    piles[p].height = h;
    raised_rows.push_back(row_of[p]);
  }
  return int(raised_rows.size());
}

}  // namespace

// Real competition spacing: rows of 1-3 poles across the lane; every pole's nearest neighbour
// 1.25-1.6 m away, so a dancer's two feet share a plate and the lion moves by jumps.
Draft competition_real(int n, Rng& rng) {
  // Row widths: the two rows at each end hold one pole (the lion stands straight along the lane
  // there), the middle rows 1, 2 or 3, drawn until the count is reached.
  std::vector<int> width{1, 1};
  for (int left = n - 4; left > 0;) {
    const double u = rng.uniform();
    const int w = std::min(left, u < 0.2 ? 1 : u < 0.7 ? 2 : 3);
    width.push_back(w);
    left -= w;
  }
  width.insert(width.end(), {1, 1});
  const int m = int(width.size());

  const double across = rng.uniform(1.30, 1.60);  // poles of a row apart
  auto offset = [&](int row, int j) { return (j - 0.5 * (width[row] - 1)) * across; };
  // The centre line winds gently (<= 0.15 m sideways per metre along), so that neighbouring
  // rows' poles never come closer than the gap drawn for them.
  const double wind_k = 2.0 * kPi / rng.uniform(8.0, 14.0);
  const double wind_amp = std::min(rng.uniform(0.3, 0.9), 0.15 / wind_k);
  const double wind_phase = rng.uniform(0.0, 2.0 * kPi);
  auto centre_y = [&](double x) { return wind_amp * det_sin(wind_k * x + wind_phase); };

  // Rows along x: the nearest pair of poles of two neighbouring rows stands `gap` apart, the
  // gap drawn per pair of rows; the row's x follows from the poles' sideways offsets.
  std::vector<double> xs(m, 0.0), cs(m, centre_y(0.0));
  for (int i = 1; i < m; ++i) {
    const double gap = rng.uniform(1.25, 1.50);
    double x = xs[i - 1] + gap;
    for (int pass = 0; pass < 2; ++pass) {
      const double c = centre_y(x);
      double sideways = std::numeric_limits<double>::infinity();
      for (int a = 0; a < width[i - 1]; ++a)
        for (int b = 0; b < width[i]; ++b)
          sideways = std::min(sideways, std::abs(c + offset(i, b) - cs[i - 1] - offset(i - 1, a)));
      x = xs[i - 1] + std::sqrt(std::max(gap * gap - sideways * sideways, 0.8 * 0.8));
    }
    xs[i] = x;
    cs[i] = centre_y(x);
  }
  const double length = xs[m - 1];

  // Heights: a profile along the lane that rises and falls (a long wave and a gentler short
  // one) within 0.8-2.5 m, at most 0.34 m per metre between poles up to 2 m apart: plates the
  // lion stands across (<= 1.6 m) differ by at most 0.58 m with the jitter, within a jump up.
  // Then one or two tall poles (above).
  const double k1 = 2.0 * kPi / std::max(6.0, rng.uniform(0.6, 1.1) * length);
  const double k2 = 2.0 * kPi / rng.uniform(5.0, 8.0);
  const double p1 = rng.uniform(0.0, 2.0 * kPi), p2 = rng.uniform(0.0, 2.0 * kPi);
  Draft d;
  std::vector<double> profile;
  std::vector<int> row_of;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < width[i]; ++j) {
      const double x = xs[i] + rng.uniform(-0.02, 0.02);
      const double y = cs[i] + offset(i, j) + rng.uniform(-0.02, 0.02);
      d.piles.push_back(plate(x, y, 0.0));
      profile.push_back(0.85 * det_sin(k1 * xs[i] + p1) + 0.15 * det_sin(k2 * xs[i] + p2));
      row_of.push_back(i);
    }
  fit_heights(d.piles, profile, rng, 0.8, kRealProfileTop, 0.34, 0.02, 2.0);
  if (raise_summits(d.piles, row_of, 1 + rng.below(2)) == 0) return {};  // no tall pole

  d.start_anchor = {0.5 * (xs[0] + xs[1]), 0.5 * (cs[0] + cs[1])};
  d.start_dir = unit(Vec2{xs[1] - xs[0], cs[1] - cs[0]});
  d.goal_anchor = {0.5 * (xs[m - 2] + xs[m - 1]), 0.5 * (cs[m - 2] + cs[m - 1])};
  d.goal_dir = unit(Vec2{xs[m - 1] - xs[m - 2], cs[m - 1] - cs[m - 2]});
  return d;
}

}  // namespace liondance::planner::layout_detail
