// Competition sets (docs/layouts.md, competition): a lane of rows across it, at the close
// spacing the single-step planner crosses, or at real competition spacing, crossed with jumps.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "planner/layout.h"
#include "planner/layout_draft.h"
#include "planner/text.h"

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

// Real sets: the route, one pole of each row, every one within the grip's reach of the next.
constexpr double kRouteStepMin = 1.25;  // the real 1.2 m and the row-mates' placement jitter
constexpr double kRouteStepMax = 1.38;
constexpr double kGripSpare = 0.04;  // reach the grip keeps in hand on every route jump
// The profile's largest rise and fall between route poles, before the jitter: the grip holds
// the belt further with the head dancer below.
constexpr double kRouteRise = 0.26;
constexpr double kRouteFall = 0.42;
constexpr double kHeightJitter = 0.02;
constexpr double kMateJitter = 0.015;  // placement, each way
constexpr double kRealLow = 0.8;
constexpr double kRealProfileTop = 2.5;
constexpr double kRealCrestLow = 2.0;  // the profile's crest at least, so a tall pole is tall
constexpr double kRealMateTop = 2.6;
constexpr double kRealTallTop = 3.0;
// A tall pole stands this much above every other pole within kNearby of it.
constexpr double kTallAbove = 0.25;
constexpr double kNearby = 1.8;  // every nearest neighbour (real spacing)

// What a route jump may ask of the lion: the grip (the performers' own when the limits have
// none), the jumps, the separation.
class RouteReach {
 public:
  explicit RouteReach(const Limits& limits)
      : limits_(limits), grip_(limits.grip.enabled() ? limits.grip : GripReach(Troupe{})) {}

  double shortest() const { return std::max(kRouteStepMin, limits_.min_separation); }
  // The longest route jump onto a plate dz above the one before (-infinity: none), rounded down
  // to the millimetre so that the last bits of the grip's table (libm) cannot move a pole.
  double longest(double dz) const {
    if (dz > limits_.max_jump_up || -dz > limits_.max_jump_down ||
        grip_.min_separation(dz) > shortest())
      return -std::numeric_limits<double>::infinity();
    const double r = std::min({kRouteStepMax, grip_.max_separation(dz) - kGripSpare,
                               limits_.max_jump, limits_.max_separation - kGripSpare});
    return std::floor(r * 1000.0) / 1000.0;
  }
  // The most a route pole may rise above its predecessor (down: fall below it), in centimetres
  // as far as the shortest route jump still holds half a centimetre further (the grip's table
  // takes the lesser of its samples either side of a dz, so a rise of exactly `most` is safe).
  double most(bool down) const {
    double best = 0.0;
    for (int cm = 1; cm <= 400; ++cm) {
      const double dz = cm / 100.0, beyond = dz + 0.005;
      if (longest(down ? -beyond : beyond) < shortest()) break;
      best = dz;
    }
    return best;
  }

 private:
  const Limits& limits_;
  GripReach grip_;
};

}  // namespace

std::string real_route_refusal(const Limits& limits) {
  const RouteReach reach(limits);
  const double longest = reach.longest(0.0);
  if (longest >= reach.shortest()) return {};
  return format_text("real spacing needs route jumps of %.2f m between level plates, ",
                     reach.shortest()) +
         (std::isfinite(longest)
              ? format_text("and these limits (grip less %.2f m, jumps, separation) allow %.3f m",
                            kGripSpare, longest)
              : std::string("and these limits allow none"));
}

namespace {

// A tall pole of the route at row k: as high as one route jump up from the row before and one
// down to the row after allow, at most 3.0 m, if that stands kTallAbove over both.
bool raise_summit(std::vector<double>& h, int k, double up, double down) {
  const double top = std::min({kRealTallTop, h[k - 1] + up, h[k + 1] + down});
  if (top < std::max(h[k - 1], h[k + 1]) + kTallAbove || top <= h[k]) return false;
  h[k] = top;
  return true;
}

}  // namespace

// Real competition spacing (docs/layouts.md, competition, real): rows of 1-3 poles across the
// lane; the route takes one pole of each row, 1.25-1.38 m from the next and within the grip's
// reach of it, so that the lion crosses in lion's jumps, the tail dancer landing where the head
// dancer stood. The row-mates stand 1.45-1.70 m to the side, out of the grip's reach.
Draft competition_real(int n, Rng& rng, const Limits& limits) {
  const RouteReach reach(limits);
  if (reach.longest(0.0) < reach.shortest()) return {};

  // Row widths: the two rows at each end hold one pole (the lion stands there in line with the
  // lane), the middle rows 1, 2 or 3, drawn until the count is reached. `first[i]`: the k of
  // row i's first pole, its poles at k = first .. first + width - 1 across, the route at k = 0.
  std::vector<int> width{1, 1};
  for (int left = n - 4; left > 0;) {
    const double u = rng.uniform();
    const int w = std::min(left, u < 0.2 ? 1 : u < 0.7 ? 2 : 3);
    width.push_back(w);
    left -= w;
  }
  width.insert(width.end(), {1, 1});
  const int m = int(width.size());
  std::vector<int> first(m);
  for (int i = 0; i < m; ++i)
    first[i] = width[i] == 1 ? 0 : width[i] == 3 ? -1 : -rng.below(2);
  const double across = rng.uniform(1.45, 1.70);

  // The route's heights: a profile along it that rises and falls (a long wave that climbs
  // gently and drops steeply, and a gentler short one), scaled to as much relief as 0.8-2.5 m
  // allows with at most kRouteRise up and kRouteFall down between neighbours, at a random base
  // that puts its crest at 2.0 m or higher, +-jitter.
  const double nominal = 0.5 * (kRouteStepMin + kRouteStepMax);
  const double k1 = 2.0 * kPi / std::max(6.0, rng.uniform(0.6, 1.1) * (m - 1) * nominal);
  const double k2 = 2.0 * kPi / rng.uniform(5.0, 8.0);
  // The long wave's crest (sin t - sin 2t / 4 peaks at t = 1.9455) at a row away from the ends,
  // where a tall pole can stand with a jump up to it and one down from it.
  const double p1 = 1.9455 - k1 * (2 + rng.below(m - 4)) * nominal;
  const double p2 = rng.uniform(0.0, 2.0 * kPi);
  std::vector<double> f(m);
  double f_min = std::numeric_limits<double>::infinity(), f_max = -f_min, rise = 0.0, fall = 0.0;
  for (int i = 0; i < m; ++i) {
    const double theta = k1 * i * nominal + p1;
    f[i] = 0.85 * (det_sin(theta) - 0.25 * det_sin(2.0 * theta)) +
           0.15 * det_sin(k2 * i * nominal + p2);
    f_min = std::min(f_min, f[i]);
    f_max = std::max(f_max, f[i]);
    if (i > 0) {
      rise = std::max(rise, f[i] - f[i - 1]);
      fall = std::max(fall, f[i - 1] - f[i]);
    }
  }
  // The grip's own climb and drop at the shortest route jump bound the profile's too.
  const double up = reach.most(false), down = reach.most(true);
  const double span = kRealProfileTop - kRealLow - 2.0 * kHeightJitter;
  double scale = f_max > f_min ? span / (f_max - f_min) : 0.0;
  if (rise > 0.0)
    scale = std::min(scale, std::max(0.0, std::min(kRouteRise, up - 2.0 * kHeightJitter)) / rise);
  if (fall > 0.0)
    scale = std::min(scale, std::max(0.0, std::min(kRouteFall, down - 2.0 * kHeightJitter)) / fall);
  const double relief = scale * (f_max - f_min);
  const double base = rng.uniform(std::max(kRealLow + kHeightJitter, kRealCrestLow - relief),
                                  kRealProfileTop - kHeightJitter - relief);
  std::vector<double> profile(m), h(m);
  for (int i = 0; i < m; ++i) {
    profile[i] = base + scale * (f[i] - f_min);
    h[i] = profile[i] + rng.uniform(-kHeightJitter, kHeightJitter);
  }

  // One or two tall poles: the first on the route at its highest row away from the ends (two
  // rows in), the second either another on the route (three rows or more from the first) or
  // beside it, a row-mate the route goes round. Where the grip allows no jump onto a tall pole
  // (or no row-mate stands by), the other kind stands in.
  const int tall = 1 + rng.below(2);
  const bool beside = tall == 2 && rng.below(2) == 1;
  std::vector<int> rows;
  for (int i = 2; i < m - 2; ++i)
    rows.push_back(i);
  std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) { return h[a] > h[b]; });
  std::vector<int> summits, tall_rows;
  auto apart = [&](int row, int rows_apart) {
    return std::none_of(tall_rows.begin(), tall_rows.end(),
                        [&](int t) { return std::abs(t - row) < rows_apart; });
  };
  for (int k : rows) {
    if (int(summits.size()) == (beside ? 1 : tall)) break;
    if (apart(k, 3) && raise_summit(h, k, up, down)) {
      summits.push_back(k);
      tall_rows.push_back(k);
    }
  }

  // The route along x, winding gently sideways (at most 0.2 m per metre along, so a row's
  // poles never come nearer the next row's than the route jump between them): each jump as
  // long as drawn within what the grip holds at its height step, exactly.
  const double wind_k = 2.0 * kPi / rng.uniform(8.0, 14.0);
  const double wind_amp = std::min(rng.uniform(0.3, 1.2), 0.2 / wind_k);
  const double wind_phase = rng.uniform(0.0, 2.0 * kPi);
  auto centre_y = [&](double x) { return wind_amp * det_sin(wind_k * x + wind_phase); };
  std::vector<double> xs(m, 0.0), ys(m, centre_y(0.0));
  for (int i = 1; i < m; ++i) {
    const double lo = reach.shortest(), hi = reach.longest(h[i] - h[i - 1]);
    if (hi < lo) return {};
    const double r = rng.uniform(lo, hi);
    double x = xs[i - 1] + r, y = centre_y(x);
    for (int pass = 0; pass < 3; ++pass) {
      y = centre_y(x);
      x = xs[i - 1] + std::sqrt(std::max(r * r - (y - ys[i - 1]) * (y - ys[i - 1]), 0.0));
    }
    xs[i] = x;
    ys[i] = y;
  }

  // The poles, row by row across (k ascending); the row-mates' heights lean across the lane
  // (a tilt that changes slowly along it) and stay below any tall pole near them.
  const double tilt_amp = rng.uniform(0.0, 0.15);
  const double tilt_k = 2.0 * kPi / rng.uniform(6.0, 12.0),
               tilt_phase = rng.uniform(0.0, 2.0 * kPi);
  Draft d;
  std::vector<PileIndex> route(m);
  std::vector<std::pair<int, PileIndex>> mates;  // (row, pile)
  for (int i = 0; i < m; ++i)
    for (int k = first[i]; k < first[i] + width[i]; ++k) {
      if (k == 0) {
        route[i] = PileIndex(d.piles.size());
        d.piles.push_back(plate(xs[i], ys[i], h[i]));
        continue;
      }
      const double tilt = tilt_amp * det_sin(tilt_k * xs[i] + tilt_phase);
      const double height = profile[i] + tilt * k * across + rng.uniform(-0.03, 0.03);
      mates.push_back({i, PileIndex(d.piles.size())});
      d.piles.push_back(plate(xs[i] + rng.uniform(-kMateJitter, kMateJitter),
                              ys[i] + k * across + rng.uniform(-kMateJitter, kMateJitter),
                              std::clamp(height, kRealLow, kRealMateTop)));
    }
  auto lower_beside = [&](PileIndex t) {
    for (auto [row, p] : mates)
      if (p != t && length(d.piles[p].ground() - d.piles[t].ground()) <= kNearby)
        d.piles[p].height =
            std::max(kRealLow, std::min(d.piles[p].height, d.piles[t].height - kTallAbove - 0.05));
  };
  for (int k : summits)
    lower_beside(route[k]);

  // Tall row-mates beside the route, as many as the route's summits left wanted: a middle
  // row's (two rows or more from a summit, three from another such pole), raised 0.5-0.9 m
  // above every pole near it, at most 3.0 m.
  for (int wanted = tall - int(summits.size()); wanted > 0; --wanted) {
    std::vector<std::pair<int, PileIndex>> candidates;
    for (const std::pair<int, PileIndex>& mate : mates) {
      const int row = mate.first;  // a plain variable: clang 14 cannot capture a binding
      if (row >= 2 && row < m - 2 && apart(row, 2) &&
          std::none_of(tall_rows.begin() + std::ptrdiff_t(summits.size()), tall_rows.end(),
                       [&](int t) { return std::abs(t - row) < 3; }))
        candidates.push_back(mate);
    }
    if (candidates.empty()) break;
    const auto [row, t] = candidates[rng.below(int(candidates.size()))];
    double top = 0.0;
    for (PileIndex q = 0; q < d.piles.size(); ++q)
      if (q != t && length(d.piles[q].ground() - d.piles[t].ground()) <= kNearby)
        top = std::max(top, d.piles[q].height);
    const double raised = std::min(kRealTallTop, top + rng.uniform(0.5, 0.9));
    if (raised < top + kTallAbove || raised <= d.piles[t].height) break;
    d.piles[t].height = raised;
    lower_beside(t);
    tall_rows.push_back(row);
  }
  if (tall_rows.empty()) return {};  // no tall pole

  // The lion at the ends: the tail dancer on the first route pole, the head dancer on the
  // second, each with both feet on its plate; the same on the last two.
  d.start = Configuration{{route[1], route[1], route[0], route[0]}};
  d.goal = Configuration{{route[m - 1], route[m - 1], route[m - 2], route[m - 2]}};
  d.start_anchor = {0.5 * (xs[0] + xs[1]), 0.5 * (ys[0] + ys[1])};
  d.start_dir = unit(Vec2{xs[1] - xs[0], ys[1] - ys[0]});
  d.goal_anchor = {0.5 * (xs[m - 2] + xs[m - 1]), 0.5 * (ys[m - 2] + ys[m - 1])};
  d.goal_dir = unit(Vec2{xs[m - 1] - xs[m - 2], ys[m - 1] - ys[m - 2]});
  return d;
}

}  // namespace liondance::planner::layout_detail
