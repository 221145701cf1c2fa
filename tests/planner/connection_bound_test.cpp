// The connection bound (planner/connection_bound.h) against brute force over every legal move
// (tests/planner/rules.h): the least widest reach of any legal path, a path that attains it,
// no plan of the search ever narrower, and the yes-or-no answer with `enough` on either side.

#include "planner/connection_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "planner/legality.h"
#include "tests/planner/rules.h"

namespace lp = liondance::planner;

namespace {

double uniform(std::mt19937_64& rng) {
  return double(rng() >> 11) * 0x1.0p-53;
}

struct Instance {
  lp::Piles piles;
  std::vector<rules::P> p;
  std::vector<rules::Q> legal;
};

// n piles over a small patch, plates never closer than 0.4 m, two feet fitting on none.
Instance random_instance(std::mt19937_64& rng, int n, const lp::Limits& l) {
  Instance in;
  while (int(in.piles.size()) < n) {
    double x = 2.6 * uniform(rng), y = 1.3 * uniform(rng), z = 1.0 + 0.8 * uniform(rng);
    bool clear = true;
    for (const auto& q : in.piles)
      clear = clear && std::hypot(q.x - x, q.y - y) >= 0.4;
    if (clear) in.piles.push_back({x, y, z, 0.15});
  }
  in.p = rules::points(in.piles);
  in.legal = rules::all_legal(in.p, l);
  return in;
}

// The least widest reach of any path, by brute force: the smallest reach threshold (among the
// legal configurations' reaches) under which a breadth-first search through configurations
// within it still gets from start to goal. Infinity when there is no path at all.
double brute_force_bound(const Instance& in, const lp::Limits& l, const rules::Q& start,
                         const rules::Q& goal) {
  const std::size_t n = in.legal.size();
  std::vector<std::vector<std::size_t>> moves(n);  // every legal move, tried pair by pair
  std::vector<double> reach(n);
  std::size_t s = 0, g = 0;
  for (std::size_t a = 0; a < n; ++a) {
    reach[a] = rules::reach(in.p, in.legal[a]);
    if (in.legal[a] == start) s = a;
    if (in.legal[a] == goal) g = a;
    for (std::size_t b = 0; b < n; ++b)
      if (rules::move_ok(in.p, l, in.legal[a], in.legal[b])) moves[a].push_back(b);
  }
  auto connected = [&](double threshold) {
    if (reach[s] > threshold) return false;
    std::vector<char> seen(n);
    std::vector<std::size_t> frontier{s};
    seen[s] = 1;
    while (!frontier.empty()) {
      std::vector<std::size_t> next_frontier;
      for (std::size_t a : frontier) {
        if (a == g) return true;
        for (std::size_t b : moves[a])
          if (reach[b] <= threshold && !seen[b]) {
            seen[b] = 1;
            next_frontier.push_back(b);
          }
      }
      frontier = std::move(next_frontier);
    }
    return false;
  };
  std::vector<double> thresholds = reach;
  std::sort(thresholds.begin(), thresholds.end());
  if (!connected(thresholds.back())) return INFINITY;
  std::size_t lo = 0, hi = thresholds.size() - 1;  // connected(thresholds[hi]) holds
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (connected(thresholds[mid]))
      hi = mid;
    else
      lo = mid + 1;
  }
  return thresholds[hi];
}

lp::Configuration to_config(const rules::Q& a) {
  return {{lp::PileIndex(a[0]), lp::PileIndex(a[1]), lp::PileIndex(a[2]), lp::PileIndex(a[3])}};
}

// Every configuration legal and every transition a legal move, by the rules.
void expect_legal_path(const Instance& in, const lp::Limits& l,
                       const std::vector<lp::Configuration>& path, const rules::Q& start,
                       const rules::Q& goal) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), to_config(start));
  EXPECT_EQ(path.back(), to_config(goal));
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto& a = path[i - 1];
    const auto& b = path[i];
    EXPECT_TRUE(rules::move_ok(in.p, l, {int(a[0]), int(a[1]), int(a[2]), int(a[3])},
                               {int(b[0]), int(b[1]), int(b[2]), int(b[3])}))
        << "move " << i;
  }
}

}  // namespace

// Every other field with jumps off: jumps connect nearly every pair of stances on a patch this
// small, and the answer "no path" needs testing too.
TEST(ConnectionBound, MatchesBruteForceOnRandomFields) {
  std::mt19937_64 rng(20261220);
  int found = 0, no_path = 0, instances = 0, above = 0;
  while (instances < 240) {
    lp::Limits limits;
    if (instances % 2) limits.max_jump = 0.0;
    Instance in = random_instance(rng, 8 + int(rng() % 3), limits);
    if (in.legal.size() < 2) continue;
    ++instances;
    auto pick = [&] { return in.legal[rng() % in.legal.size()]; };
    auto s = pick(), g = pick();
    const double expected = brute_force_bound(in, limits, s, g);
    const lp::Field field(in.piles, limits);
    const lp::Configuration start = to_config(s), goal = to_config(g);
    SCOPED_TRACE("instance " + std::to_string(instances) + " start " + lp::to_string(start) +
                 " goal " + lp::to_string(goal));
    const lp::ConnectionBound bound = lp::connection_bound(field, start, goal);
    if (std::isinf(expected)) {
      ++no_path;
      EXPECT_EQ(bound.status, lp::PlanStatus::kNoPath);
      EXPECT_TRUE(bound.path.empty());
      EXPECT_EQ(lp::connection_bound(field, start, goal, 5'000'000, 10.0).status,
                lp::PlanStatus::kNoPath);
      continue;
    }
    ++found;
    ASSERT_EQ(bound.status, lp::PlanStatus::kFound);
    EXPECT_NEAR(bound.reach, expected, 1e-12);
    // The path is a legal sequence of moves whose widest stance is the bound.
    expect_legal_path(in, limits, bound.path, s, g);
    double widest = 0.0;
    for (const lp::Configuration& q : bound.path)
      widest = std::max(widest, rules::reach(in.p, {int(q[0]), int(q[1]), int(q[2]), int(q[3])}));
    EXPECT_NEAR(widest, bound.reach, 1e-12);
    EXPECT_NEAR(lp::connection_reach(in.piles, bound.widest), bound.reach, 1e-12);
    EXPECT_NEAR(lp::widest_reach(in.piles, bound.path).reach, bound.reach, 1e-12);
    // Asked only whether a path stays within `enough` (the layout generator): yes from the
    // bound up, with a legal path no wider than `enough`; no just below it, with a lower bound
    // between `enough` and the bound.
    for (double enough : {expected + 1e-9, expected + 0.3}) {
      const lp::ConnectionBound within =
          lp::connection_bound(field, start, goal, 5'000'000, enough);
      ASSERT_EQ(within.status, lp::PlanStatus::kFound);
      expect_legal_path(in, limits, within.path, s, g);
      EXPECT_LE(within.reach, enough);
      EXPECT_GE(within.reach, expected - 1e-12);
      EXPECT_EQ(lp::widest_reach(in.piles, within.path).reach, within.reach);
    }
    if (expected > 1e-3) {
      const double enough = expected - 1e-9;
      const lp::ConnectionBound short_of =
          lp::connection_bound(field, start, goal, 5'000'000, enough);
      EXPECT_EQ(short_of.status, lp::PlanStatus::kNoPath);
      EXPECT_TRUE(short_of.path.empty());
      EXPECT_GT(short_of.reach, enough);
      EXPECT_LE(short_of.reach, expected + 1e-12);
    }
    // No plan is narrower; the search's (which does not look at the reach) often is wider.
    const lp::Plan plan = lp::Planner(in.piles, limits).plan(start, goal);
    ASSERT_EQ(plan.status, lp::PlanStatus::kFound);
    const double plan_widest = lp::widest_reach(in.piles, plan.configurations).reach;
    EXPECT_GE(plan_widest, bound.reach - 1e-12);
    if (plan_widest > bound.reach + 1e-9) ++above;
  }
  std::printf(
      "connection bound: %d instances with a path (%d plans wider than the bound), %d "
      "without\n",
      found, above, no_path);
  EXPECT_GE(found, 60);
  EXPECT_GE(no_path, 40);
  EXPECT_GE(above, 3) << "the sample must hold plans the bound tells apart";
}

TEST(ConnectionBound, IllegalEndsHaveNoPathAndTheLimitGivesUp) {
  lp::Piles piles;
  for (int c = 0; c < 10; ++c)
    for (double y : {0.45, 0.0, -0.45})
      piles.push_back({0.6 * c, y, 1.5, 0.19});
  auto at = [](int column, int row) { return lp::PileIndex(3 * column + row); };
  const lp::Field field(piles, {});
  const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
  const lp::Configuration goal{{at(9, 0), at(9, 2), at(7, 0), at(7, 2)}};
  const lp::ConnectionBound bound = lp::connection_bound(field, start, goal, 5'000'000, 1.5);
  ASSERT_EQ(bound.status, lp::PlanStatus::kFound);
  EXPECT_GT(bound.expanded, 1u);
  EXPECT_EQ(lp::connection_bound(field, start, goal, 1).status, lp::PlanStatus::kGaveUp);
  const lp::Configuration crossed{{at(2, 2), at(2, 0), at(0, 0), at(0, 2)}};
  EXPECT_EQ(lp::connection_bound(field, crossed, goal).status, lp::PlanStatus::kNoPath);
  EXPECT_EQ(lp::connection_bound(field, start, crossed).status, lp::PlanStatus::kNoPath);
}
