#pragma once
// An independent reading of the planner's rules (docs/planner.md, Legality, Moves, Cost),
// written from the spec for the brute-force tests: legal configurations, legal moves and
// their cost, with none of the planner's code but the grip table (planner/troupe.h).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <utility>
#include <vector>

#include "planner/flight.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace rules {

namespace lp = liondance::planner;

struct P {
  double x, y, z, r;
};
using Q = std::array<int, 4>;

inline std::vector<P> points(const lp::Piles& piles) {
  std::vector<P> out;
  for (const lp::Pile& p : piles)
    out.push_back({p.x, p.y, p.height, p.radius});
  return out;
}

struct Frame {
  double hx, hy, tx, ty, sep, dx, dy, dz;
};
// The dancers' feet midpoints H, T, their distance, the facing d and the head dancer's plates
// above the tail dancer's, from the four feet (x, y, z).
inline Frame frame(const std::array<std::array<double, 3>, 4>& f) {
  Frame s;
  s.hx = (f[0][0] + f[1][0]) / 2, s.hy = (f[0][1] + f[1][1]) / 2;
  s.tx = (f[2][0] + f[3][0]) / 2, s.ty = (f[2][1] + f[3][1]) / 2;
  s.sep = std::hypot(s.hx - s.tx, s.hy - s.ty);
  s.dx = s.sep > 0 ? (s.hx - s.tx) / s.sep : 0, s.dy = s.sep > 0 ? (s.hy - s.ty) / s.sep : 0;
  s.dz = (f[0][2] + f[1][2] - f[2][2] - f[3][2]) / 2;
  return s;
}
inline std::array<std::array<double, 3>, 4> feet(const std::vector<P>& p, const Q& q) {
  std::array<std::array<double, 3>, 4> f;
  for (int k = 0; k < 4; ++k)
    f[k] = {p[q[k]].x, p[q[k]].y, p[q[k]].z};
  return f;
}
// L2: both tail feet strictly behind both head feet along d.
inline bool tail_behind(const std::array<std::array<double, 3>, 4>& f, const Frame& s) {
  for (int a : {0, 1})
    for (int b : {2, 3})
      if ((f[a][0] - f[b][0]) * s.dx + (f[a][1] - f[b][1]) * s.dy <= 0) return false;
  return true;
}

inline bool legal(const std::vector<P>& p, const lp::Limits& l, const Q& q) {
  for (int a : {0, 1})
    for (int b : {2, 3})
      if (q[a] == q[b]) return false;  // never feet of both dancers on one plate
  for (int dancer : {0, 1})
    if (q[2 * dancer] == q[2 * dancer + 1] && p[q[2 * dancer]].r < l.shared_plate_radius)
      return false;
  const auto f = feet(p, q);
  const Frame s = frame(f);
  if (s.sep < l.min_separation || s.sep > l.max_separation) return false;
  if (!tail_behind(f, s)) return false;
  for (int dancer : {0, 1}) {
    const auto &left = f[2 * dancer], &right = f[2 * dancer + 1];
    if (q[2 * dancer] == q[2 * dancer + 1]) continue;  // one plate: spread and L6 waived
    const double spread = std::hypot(left[0] - right[0], left[1] - right[1]);
    if (spread < l.min_spread || spread > l.max_spread) return false;
    if (std::abs(left[2] - right[2]) > l.max_height_gap) return false;
    if (!l.legs.holds(dancer, spread, std::abs(left[2] - right[2]))) return false;
    if (s.dx * (left[1] - right[1]) - s.dy * (left[0] - right[0]) <= 0) return false;
  }
  if (l.grip.enabled() && !l.grip.holds(s.sep, s.dz)) return false;
  return true;
}

enum class Kind { kNone, kStep, kJump, kLion };

inline Kind kind_of(const Q& a, const Q& b) {
  bool moved[4];
  int count = 0;
  for (int k = 0; k < 4; ++k)
    count += moved[k] = a[k] != b[k];
  if (count == 1) return Kind::kStep;
  if (count == 4) return Kind::kLion;
  if (count == 2 && moved[0] == moved[1]) return Kind::kJump;
  return Kind::kNone;
}

inline bool foot_ok(const std::vector<P>& p, const lp::Limits& l, int from, int to, bool step) {
  const double d = std::hypot(p[to].x - p[from].x, p[to].y - p[from].y);
  const double dz = p[to].z - p[from].z;
  if (step) return d <= l.max_step && dz <= l.max_step_up && -dz <= l.max_step_down;
  return l.max_jump > 0 && d <= l.max_jump && dz <= l.max_jump_up && -dz <= l.max_jump_down;
}

// The lion's jump in flight (planner/flight.h): both dancers on parabolas of the longer one's
// airtime, the tail dancer `lag` of it behind; feet in straight lines over the ground; L2,
// L5's maximum and L7 at evenly spaced moments and where the tail dancer leaves and the head
// dancer lands.
inline bool flight_ok(const std::vector<P>& p, const lp::Limits& l, const Q& a, const Q& b) {
  const bool lion = a[0] != b[0] && a[2] != b[2];  // a dancer's jump flies one dancer, no lag
  const double lag = lion ? std::clamp(l.lion_jump_lag, 0.0, 1.0) : 0.0;
  double airtime = 0.0;
  for (int d = 0; d < 2; ++d) {
    const double dx = 0.5 * (p[b[2 * d]].x + p[b[2 * d + 1]].x - p[a[2 * d]].x - p[a[2 * d + 1]].x);
    const double dy = 0.5 * (p[b[2 * d]].y + p[b[2 * d + 1]].y - p[a[2 * d]].y - p[a[2 * d + 1]].y);
    const double dz = 0.5 * (p[b[2 * d]].z + p[b[2 * d + 1]].z - p[a[2 * d]].z - p[a[2 * d + 1]].z);
    airtime = std::max(airtime, lp::jump_airtime(std::hypot(dx, dy), dz));
  }
  std::vector<double> moments{0.5 * (1.0 + lag)};
  if (lag > 0.0) {
    moments.insert(moments.end(), {lag, 1.0});
    for (int i = 1; i <= lp::kFlightSamples; ++i)
      moments.push_back((1.0 + lag) * i / (lp::kFlightSamples + 1));
  }
  for (double t : moments) {
    std::array<std::array<double, 3>, 4> f;
    for (int k = 0; k < 4; ++k) {
      const double u = std::clamp(k < 2 ? t : t - lag, 0.0, 1.0);
      const P &from = p[a[k]], &to = p[b[k]];
      f[k] = {from.x + u * (to.x - from.x), from.y + u * (to.y - from.y),
              from.z + u * (to.z - from.z) +
                  (a[k] != b[k] ? 0.5 * 9.81 * airtime * airtime * u * (1.0 - u) : 0.0)};
    }
    const Frame s = frame(f);
    if (!tail_behind(f, s) || s.sep > l.max_separation) return false;
    if (l.grip.enabled() && !l.grip.holds(s.sep, s.dz)) return false;
  }
  return true;
}

// A legal move a -> b (b itself legal); `jumps` false allows steps only (BFP).
inline bool move_ok(const std::vector<P>& p, const lp::Limits& l, const Q& a, const Q& b,
                    bool jumps = true) {
  const Kind kind = kind_of(a, b);
  if (kind == Kind::kNone || (kind != Kind::kStep && !jumps)) return false;
  for (int k = 0; k < 4; ++k)
    if (a[k] != b[k] && !foot_ok(p, l, a[k], b[k], kind == Kind::kStep)) return false;
  if ((kind == Kind::kLion || kind == Kind::kJump) && !flight_ok(p, l, a, b)) return false;
  return legal(p, l, b);
}

inline double posture(const std::vector<P>& p, const lp::Limits& l, const Q& q) {
  auto dev = [](double v, double lo, double easy, double hi) {
    double t = v < easy ? (easy - v) / (easy - lo) : (v - easy) / (hi - easy);
    return std::min(t, 1.0) * std::min(t, 1.0);
  };
  const double easy_spread = l.min_spread + (l.max_spread - l.min_spread) / 3;
  const double easy_sep = (l.min_separation + l.max_separation) / 2;
  double cost = 0;
  for (int dancer = 0; dancer < 2; ++dancer) {
    const P &left = p[q[2 * dancer]], &right = p[q[2 * dancer + 1]];
    if (q[2 * dancer] != q[2 * dancer + 1])
      cost += dev(std::hypot(left.x - right.x, left.y - right.y), l.min_spread, easy_spread,
                  l.max_spread);
    const double gap = std::min(std::abs(left.z - right.z) / l.max_height_gap, 1.0);
    cost += 0.5 * gap * gap;
  }
  const Frame s = frame(feet(p, q));
  return cost + dev(s.sep, l.min_separation, easy_sep, l.max_separation);
}

// reach = |H - T| + max(0, -dz) + 0.2 max(0, dz); cost ((reach - 0.9) / 0.3)^2 beyond 0.9 m.
inline double reach(const std::vector<P>& p, const Q& q) {
  const Frame s = frame(feet(p, q));
  return s.sep + (s.dz < 0 ? -s.dz : 0.2 * s.dz);
}
inline double connection(const std::vector<P>& p, const Q& q) {
  const double r = reach(p, q);
  return r > 0.9 ? std::pow((r - 0.9) / 0.3, 2) : 0.0;
}

inline double move_cost(const std::vector<P>& p, const lp::Limits& l, const lp::CostWeights& w,
                        const Q& a, const Q& b) {
  const Kind kind = kind_of(a, b);
  double c = kind == Kind::kStep ? w.step : kind == Kind::kJump ? w.jump : w.lion_jump;
  for (int k = 0; k < 4; ++k)
    if (a[k] != b[k])
      c += w.distance * std::hypot(p[b[k]].x - p[a[k]].x, p[b[k]].y - p[a[k]].y) +
           w.climb * std::abs(p[b[k]].z - p[a[k]].z);
  return c + w.posture * posture(p, l, b) + w.connection * connection(p, b);
}

// Every legal configuration of a small field, by trying all n^4.
inline std::vector<Q> all_legal(const std::vector<P>& p, const lp::Limits& l) {
  std::vector<Q> out;
  const int n = int(p.size());
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c)
        for (int d = 0; d < n; ++d)
          if (legal(p, l, {a, b, c, d})) out.push_back({a, b, c, d});
  return out;
}

// Dijkstra over the legal configurations, every pair tried as a move: the optimum cost, or
// infinity when there is no path.
inline double brute_force(const std::vector<P>& p, const lp::Limits& l, const lp::CostWeights& w,
                          const std::vector<Q>& configurations, const Q& start, const Q& goal,
                          bool jumps = true) {
  std::map<Q, std::size_t> id;
  for (std::size_t i = 0; i < configurations.size(); ++i)
    id[configurations[i]] = i;
  std::vector<double> dist(configurations.size(), INFINITY);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[id.at(start)] = 0;
  open.push({0.0, id.at(start)});
  while (!open.empty()) {
    auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    if (configurations[i] == goal) return d;
    for (std::size_t j = 0; j < configurations.size(); ++j) {
      if (!move_ok(p, l, configurations[i], configurations[j], jumps)) continue;
      const double nd = d + move_cost(p, l, w, configurations[i], configurations[j]);
      if (nd < dist[j]) {
        dist[j] = nd;
        open.push({nd, j});
      }
    }
  }
  return INFINITY;
}

}  // namespace rules
