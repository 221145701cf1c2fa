// The search against an independent brute-force solver on many small random fields, and the
// paper's Figure 8 (a raised pile is walked around).

#include "planner/search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <queue>
#include <random>
#include <set>

#include "planner/connection_bound.h"
#include "planner/legality.h"

namespace lp = liondance::planner;

// A connection weight for the tests that plan with the term on (shot files use 3,
// shot/shot.h; the properties tested hold for any).
constexpr double kConnectionWeight = 3.0;

namespace {

// ---- An independent reading of the rules (docs/planner.md), written from the spec. ----

struct P {
  double x, y, z;
};

bool legal(const std::vector<P>& p, const lp::Limits& l, const std::array<int, 4>& q) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (q[i] == q[j]) return false;
  const P &a = p[q[0]], &b = p[q[1]], &c = p[q[2]], &d = p[q[3]];
  double hx = (a.x + b.x) / 2, hy = (a.y + b.y) / 2, tx = (c.x + d.x) / 2, ty = (c.y + d.y) / 2;
  double sep = std::hypot(hx - tx, hy - ty);
  if (sep < l.min_separation || sep > l.max_separation) return false;
  double dx = (hx - tx) / sep, dy = (hy - ty) / sep;
  for (const P* head : {&a, &b})
    for (const P* tail : {&c, &d})
      if ((head->x - tail->x) * dx + (head->y - tail->y) * dy <= 0) return false;
  for (auto [left, right] : {std::pair{&a, &b}, std::pair{&c, &d}}) {
    double spread = std::hypot(left->x - right->x, left->y - right->y);
    if (spread < l.min_spread || spread > l.max_spread) return false;
    if (std::abs(left->z - right->z) > l.max_height_gap) return false;
    if (dx * (left->y - right->y) - dy * (left->x - right->x) <= 0) return false;
  }
  return true;
}

bool step_ok(const std::vector<P>& p, const lp::Limits& l, int from, int to) {
  double reach = std::hypot(p[to].x - p[from].x, p[to].y - p[from].y);
  double dz = p[to].z - p[from].z;
  return reach <= l.max_step && dz <= l.max_step_up && -dz <= l.max_step_down;
}

double posture(const std::vector<P>& p, const lp::Limits& l, const std::array<int, 4>& q) {
  auto dev = [](double v, double lo, double easy, double hi) {
    double t = v < easy ? (easy - v) / (easy - lo) : (v - easy) / (hi - easy);
    return std::min(t, 1.0) * std::min(t, 1.0);
  };
  double easy_spread = l.min_spread + (l.max_spread - l.min_spread) / 3;
  double easy_sep = (l.min_separation + l.max_separation) / 2;
  double cost = 0;
  for (int dancer = 0; dancer < 2; ++dancer) {
    const P &left = p[q[2 * dancer]], &right = p[q[2 * dancer + 1]];
    cost += dev(std::hypot(left.x - right.x, left.y - right.y), l.min_spread, easy_spread,
                l.max_spread);
    double gap = std::min(std::abs(left.z - right.z) / l.max_height_gap, 1.0);
    cost += 0.5 * gap * gap;
  }
  double hx = (p[q[0]].x + p[q[1]].x) / 2, hy = (p[q[0]].y + p[q[1]].y) / 2;
  double tx = (p[q[2]].x + p[q[3]].x) / 2, ty = (p[q[2]].y + p[q[3]].y) / 2;
  return cost + dev(std::hypot(hx - tx, hy - ty), l.min_separation, easy_sep, l.max_separation);
}

// docs/planner.md: reach = |H - T| + max(0, -dz) + 0.2 max(0, dz), cost ((reach - 0.9) / 0.3)^2
// beyond 0.9 m.
double reach(const std::vector<P>& p, const std::array<int, 4>& q) {
  double hx = (p[q[0]].x + p[q[1]].x) / 2, hy = (p[q[0]].y + p[q[1]].y) / 2;
  double tx = (p[q[2]].x + p[q[3]].x) / 2, ty = (p[q[2]].y + p[q[3]].y) / 2;
  double dz = (p[q[0]].z + p[q[1]].z - p[q[2]].z - p[q[3]].z) / 2;
  return std::hypot(hx - tx, hy - ty) + (dz < 0 ? -dz : 0.2 * dz);
}
double connection(const std::vector<P>& p, const std::array<int, 4>& q) {
  const double r = reach(p, q);
  return r > 0.9 ? std::pow((r - 0.9) / 0.3, 2) : 0.0;
}

double step_cost(const std::vector<P>& p, const lp::Limits& l, const lp::CostWeights& w, int from,
                 int to, const std::array<int, 4>& next) {
  return w.step + w.distance * std::hypot(p[to].x - p[from].x, p[to].y - p[from].y) +
         w.climb * std::abs(p[to].z - p[from].z) + w.posture * posture(p, l, next) +
         w.connection * connection(p, next);
}

// Dijkstra over every configuration: the optimum, or infinity when there is no path.
double brute_force(const std::vector<P>& p, const lp::Limits& l, const lp::CostWeights& w,
                   std::array<int, 4> start, std::array<int, 4> goal) {
  const int n = int(p.size());
  auto index = [n](const std::array<int, 4>& q) {
    return ((q[0] * n + q[1]) * n + q[2]) * n + q[3];
  };
  std::vector<double> dist(std::size_t(n) * n * n * n, INFINITY);
  using Item = std::pair<double, std::array<int, 4>>;
  auto later = [](const Item& a, const Item& b) { return a.first > b.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> open(later);
  dist[index(start)] = 0;
  open.push({0.0, start});
  while (!open.empty()) {
    auto [d, q] = open.top();
    open.pop();
    if (d > dist[index(q)]) continue;
    if (q == goal) return d;
    for (int leg = 0; leg < 4; ++leg)
      for (int to = 0; to < n; ++to) {
        if (to == q[leg] || !step_ok(p, l, q[leg], to)) continue;
        auto next = q;
        next[leg] = to;
        if (!legal(p, l, next)) continue;
        double nd = d + step_cost(p, l, w, q[leg], to, next);
        if (nd < dist[index(next)]) {
          dist[index(next)] = nd;
          open.push({nd, next});
        }
      }
  }
  return INFINITY;
}

// Every configuration legal and every transition one legal step, by the rules above; returns
// the plan's cost under the documented cost.
double check_plan(const std::vector<P>& p, const lp::Limits& l, const lp::CostWeights& w,
                  const lp::Plan& plan, const lp::Configuration& start,
                  const lp::Configuration& goal) {
  auto arr = [](const lp::Configuration& c) {
    return std::array<int, 4>{int(c[0]), int(c[1]), int(c[2]), int(c[3])};
  };
  EXPECT_FALSE(plan.configurations.empty());
  if (plan.configurations.empty()) return INFINITY;
  EXPECT_EQ(plan.configurations.front(), start);
  EXPECT_EQ(plan.configurations.back(), goal);
  double cost = 0;
  for (std::size_t i = 0; i < plan.configurations.size(); ++i) {
    auto q = arr(plan.configurations[i]);
    EXPECT_TRUE(legal(p, l, q)) << "configuration " << i << " illegal";
    if (i == 0) continue;
    auto prev = arr(plan.configurations[i - 1]);
    int moved = 0, leg = 0;
    for (int k = 0; k < 4; ++k)
      if (prev[k] != q[k]) ++moved, leg = k;
    EXPECT_EQ(moved, 1) << "transition " << i;
    EXPECT_TRUE(step_ok(p, l, prev[leg], q[leg])) << "transition " << i;
    cost += step_cost(p, l, w, prev[leg], q[leg], q);
  }
  return cost;
}

double uniform(std::mt19937_64& rng) {
  return double(rng() >> 11) * 0x1.0p-53;
}

struct Instance {
  lp::Piles piles;
  std::vector<P> p;
  std::vector<std::array<int, 4>> legal_configurations;
};

// n piles scattered over a small patch, plates never closer than 0.4 m.
Instance random_instance(std::mt19937_64& rng, int n, const lp::Limits& l) {
  Instance in;
  while (int(in.piles.size()) < n) {
    double x = 2.6 * uniform(rng), y = 1.3 * uniform(rng), z = 1.0 + 0.8 * uniform(rng);
    bool clear = true;
    for (const auto& q : in.piles)
      clear = clear && std::hypot(q.x - x, q.y - y) >= 0.4;
    if (!clear) continue;
    in.piles.push_back({x, y, z, 0.15});
    in.p.push_back({x, y, z});
  }
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c)
        for (int d = 0; d < n; ++d)
          if (legal(in.p, l, {a, b, c, d})) in.legal_configurations.push_back({a, b, c, d});
  return in;
}

// The least widest reach of any path, by brute force: the smallest reach threshold (among the
// legal configurations' reaches) under which a breadth-first search through configurations
// within it still gets from start to goal. Infinity when there is no path at all.
double brute_force_bound(const Instance& in, const lp::Limits& l, std::array<int, 4> start,
                         std::array<int, 4> goal) {
  const int n = int(in.p.size());
  auto connected = [&](double threshold) {
    std::set<std::array<int, 4>> seen{start};
    std::vector<std::array<int, 4>> frontier{start};
    if (reach(in.p, start) > threshold) return false;
    while (!frontier.empty()) {
      std::vector<std::array<int, 4>> next_frontier;
      for (const auto& q : frontier) {
        if (q == goal) return true;
        for (int leg = 0; leg < 4; ++leg)
          for (int to = 0; to < n; ++to) {
            if (to == q[leg] || !step_ok(in.p, l, q[leg], to)) continue;
            auto next = q;
            next[leg] = to;
            if (!legal(in.p, l, next) || reach(in.p, next) > threshold) continue;
            if (seen.insert(next).second) next_frontier.push_back(next);
          }
      }
      frontier = std::move(next_frontier);
    }
    return false;
  };
  std::vector<double> thresholds;
  for (const auto& q : in.legal_configurations)
    thresholds.push_back(reach(in.p, q));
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

lp::Configuration to_config(const std::array<int, 4>& a) {
  return {{lp::PileIndex(a[0]), lp::PileIndex(a[1]), lp::PileIndex(a[2]), lp::PileIndex(a[3])}};
}

}  // namespace

TEST(Search, MatchesBruteForceOnRandomFields) {
  const lp::Limits limits;
  std::mt19937_64 rng(20261212);
  int found = 0, no_path = 0, instances = 0;
  std::size_t longest = 0;
  while (instances < 300) {
    Instance in = random_instance(rng, 9 + int(rng() % 4), limits);
    if (in.legal_configurations.size() < 2) continue;
    ++instances;
    // Every other instance with the connection term on (what shot files plan with).
    lp::CostWeights weights;
    if (instances % 2) weights.connection = kConnectionWeight;
    auto pick = [&] { return in.legal_configurations[rng() % in.legal_configurations.size()]; };
    auto s = pick(), g = pick();
    double optimum = brute_force(in.p, limits, weights, s, g);
    lp::Planner planner(in.piles, limits, weights);
    const lp::Configuration start = to_config(s), goal = to_config(g);
    SCOPED_TRACE("instance " + std::to_string(instances) + " start " + lp::to_string(start) +
                 " goal " + lp::to_string(goal));

    lp::Plan astar = planner.plan(start, goal, {lp::Algorithm::kAStar});
    lp::Plan weighted = planner.plan(start, goal, {lp::Algorithm::kWeightedAStar, 1.5});
    lp::Plan bfp = planner.plan(start, goal, {lp::Algorithm::kBestFirst});
    if (std::isinf(optimum)) {
      ++no_path;
      for (const lp::Plan* plan : {&astar, &weighted, &bfp}) {
        EXPECT_EQ(plan->status, lp::PlanStatus::kNoPath) << lp::algorithm_name(plan->algorithm);
        EXPECT_FALSE(plan->reason.empty());
      }
      continue;
    }
    ++found;
    ASSERT_EQ(astar.status, lp::PlanStatus::kFound);
    longest = std::max(longest, astar.configurations.size());
    EXPECT_NEAR(check_plan(in.p, limits, weights, astar, start, goal), optimum, 1e-9);
    EXPECT_NEAR(astar.cost, optimum, 1e-9);
    ASSERT_EQ(weighted.status, lp::PlanStatus::kFound);
    double wc = check_plan(in.p, limits, weights, weighted, start, goal);
    EXPECT_NEAR(weighted.cost, wc, 1e-9);
    EXPECT_LE(wc, 1.5 * optimum + 1e-9);
    EXPECT_GE(wc, optimum - 1e-9);
    ASSERT_EQ(bfp.status, lp::PlanStatus::kFound);
    EXPECT_NEAR(bfp.cost, check_plan(in.p, limits, weights, bfp, start, goal), 1e-9);
  }
  RecordProperty("found", found);
  RecordProperty("no_path", no_path);
  std::printf("brute force: %d instances with a path (longest %zu configurations), %d without\n",
              found, longest, no_path);
  // The sample must exercise both answers, or the comparison proves little.
  EXPECT_GE(found, 60);
  EXPECT_GE(no_path, 20);
  EXPECT_GE(longest, 6u);
}

TEST(Search, HeuristicIsAdmissibleAndConsistentAlongOptimalPlans) {
  const lp::Limits limits;
  std::mt19937_64 rng(7);
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    Instance in = random_instance(rng, 9, limits);
    if (in.legal_configurations.size() < 2) continue;
    auto s = in.legal_configurations[rng() % in.legal_configurations.size()];
    auto g = in.legal_configurations[rng() % in.legal_configurations.size()];
    lp::Planner planner(in.piles, limits);
    lp::Plan plan = planner.plan(to_config(s), to_config(g), {lp::Algorithm::kAStar});
    if (plan.status != lp::PlanStatus::kFound) continue;
    const auto& c = plan.configurations;
    double to_go = plan.cost;
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      double step = planner.step_cost(c[k], c[k + 1]);
      EXPECT_LE(planner.heuristic(c[k], to_config(g)), to_go + 1e-9);
      EXPECT_LE(planner.heuristic(c[k], to_config(g)),
                step + planner.heuristic(c[k + 1], to_config(g)) + 1e-9);
      to_go -= step;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

namespace {

// A lane three plates wide along +x, 0.6 m between columns, all plates at 1.5 m.
lp::Piles lane(int columns) {
  lp::Piles piles;
  for (int c = 0; c < columns; ++c)
    for (double y : {0.45, 0.0, -0.45})
      piles.push_back({0.6 * c, y, 1.5, 0.19});
  return piles;
}
lp::PileIndex at(int column, int row) {
  return lp::PileIndex(3 * column + row);
}

}  // namespace

TEST(Search, RaisedPileOnThePlanIsWalkedAround) {
  lp::Piles piles = lane(10);
  // Head feet on column 2, tail feet on column 0; rows 0 (left, +y) and 2 (right).
  const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
  const lp::Configuration goal{{at(9, 0), at(9, 2), at(7, 0), at(7, 2)}};
  lp::Planner first(piles, {});
  lp::Plan before = first.plan(start, goal, {lp::Algorithm::kAStar});
  ASSERT_EQ(before.status, lp::PlanStatus::kFound);

  // Raise a pile the plan stands on (not a start or goal pile) far beyond max_step_up.
  lp::PileIndex raised = lp::PileIndex(-1);
  for (const auto& q : before.configurations)
    for (int k = 0; k < 4; ++k) {
      bool endpoint = std::count(start.legs.begin(), start.legs.end(), q[k]) ||
                      std::count(goal.legs.begin(), goal.legs.end(), q[k]);
      if (!endpoint && raised == lp::PileIndex(-1)) raised = q[k];
    }
  ASSERT_NE(raised, lp::PileIndex(-1));
  piles[raised].height += 1.2;

  lp::Planner second(piles, {});
  lp::Plan after = second.plan(start, goal, {lp::Algorithm::kAStar});
  ASSERT_EQ(after.status, lp::PlanStatus::kFound) << after.reason;
  for (std::size_t i = 0; i < after.configurations.size(); ++i) {
    const auto& q = after.configurations[i];
    EXPECT_EQ(std::count(q.legs.begin(), q.legs.end(), raised), 0) << "step " << i;
    EXPECT_TRUE(lp::check_configuration(piles, {}, q).empty());
    if (i > 0) {
      EXPECT_TRUE(lp::check_transition(piles, {}, after.configurations[i - 1], q).empty());
    }
  }
  EXPECT_GE(after.cost, before.cost);
}

TEST(Search, IllegalStartOrGoalIsReportedWithTheFailingCondition) {
  lp::Piles piles = lane(6);
  lp::Planner planner(piles, {});
  // Head feet swapped: L6.
  lp::Plan p = planner.plan({{at(2, 2), at(2, 0), at(0, 0), at(0, 2)}},
                            {{at(5, 0), at(5, 2), at(3, 0), at(3, 2)}});
  EXPECT_EQ(p.status, lp::PlanStatus::kNoPath);
  EXPECT_NE(p.reason.find("start"), std::string::npos) << p.reason;
  EXPECT_NE(p.reason.find("L6"), std::string::npos) << p.reason;
  EXPECT_EQ(p.expanded, 0u);
  // Goal with the dancers 3 m apart: L5.
  p = planner.plan({{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}},
                   {{at(5, 0), at(5, 2), at(0, 0), at(0, 2)}});
  EXPECT_NE(p.reason.find("goal"), std::string::npos) << p.reason;
  EXPECT_NE(p.reason.find("L5"), std::string::npos) << p.reason;
}

TEST(Search, UnreachableGoalPileEndsAtOnceNamingTheLeg) {
  lp::Piles piles = lane(6);
  // A second lane 3 m further on: nothing joins the two.
  for (int c = 0; c < 3; ++c)
    for (double y : {0.45, 0.0, -0.45})
      piles.push_back({6.0 + 0.6 * c, y, 1.5, 0.19});
  lp::Planner planner(piles, {});
  lp::Plan p = planner.plan({{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}},
                            {{at(8, 0), at(8, 2), at(6, 0), at(6, 2)}});
  EXPECT_EQ(p.status, lp::PlanStatus::kNoPath);
  EXPECT_EQ(p.expanded, 0u);
  EXPECT_NE(p.reason.find("leg 1 (head-left) can never reach"), std::string::npos) << p.reason;
}

TEST(Search, ExhaustedSearchNamesTheClosestConfigurationAndWhatBlocksIt) {
  // Two wide ends joined by a single file of plates: every foot can walk the file alone, but
  // a dancer's two feet on one line are always crossed (L6), so the lion cannot pass.
  lp::Piles piles;
  for (int c = 0; c < 3; ++c)
    for (double y : {0.3, -0.3})
      piles.push_back({0.6 * c, y, 1.5, 0.19});
  for (int c = 3; c < 7; ++c)
    piles.push_back({0.6 * c, 0.0, 1.5, 0.19});
  for (int c = 7; c < 10; ++c)
    for (double y : {0.3, -0.3})
      piles.push_back({0.6 * c, y, 1.5, 0.19});
  const lp::Configuration start{{4, 5, 0, 1}};
  const lp::PileIndex g0 = lp::PileIndex(piles.size() - 6);
  const lp::Configuration goal{{g0 + 4, g0 + 5, g0 + 0, g0 + 1}};
  ASSERT_TRUE(lp::is_legal(piles, {}, start));
  ASSERT_TRUE(lp::is_legal(piles, {}, goal));
  for (auto algorithm : {lp::Algorithm::kBestFirst, lp::Algorithm::kAStar}) {
    lp::Planner planner(piles, {});
    lp::Plan p = planner.plan(start, goal, {algorithm});
    EXPECT_EQ(p.status, lp::PlanStatus::kNoPath);
    ASSERT_TRUE(p.closest.has_value());
    EXPECT_TRUE(lp::is_legal(piles, {}, *p.closest));
    EXPECT_LT(p.expanded, 1000u);
    EXPECT_NE(p.reason.find("closest"), std::string::npos) << p.reason;
    EXPECT_NE(p.reason.find("Leg 1 (head-left)"), std::string::npos) << p.reason;
  }
}

TEST(Search, GivesUpAtTheExpansionLimit) {
  lp::Piles piles = lane(10);
  lp::Planner planner(piles, {});
  lp::SearchOptions options{lp::Algorithm::kAStar};
  options.max_expansions = 3;
  lp::Plan p = planner.plan({{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}},
                            {{at(9, 0), at(9, 2), at(7, 0), at(7, 2)}}, options);
  EXPECT_EQ(p.status, lp::PlanStatus::kGaveUp);
  EXPECT_NE(p.reason.find("max_expansions"), std::string::npos);
}

TEST(Search, SamePlanEveryTimeAndFromAReusedPlanner) {
  lp::Piles piles = lane(10);
  lp::Planner planner(piles, {});
  const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
  const lp::Configuration goal{{at(9, 0), at(9, 2), at(7, 0), at(7, 2)}};
  for (auto algorithm :
       {lp::Algorithm::kBestFirst, lp::Algorithm::kAStar, lp::Algorithm::kWeightedAStar}) {
    lp::Plan a = planner.plan(start, goal, {algorithm});
    lp::Plan b = planner.plan(start, goal, {algorithm});
    lp::Plan c = lp::Planner(piles, {}).plan(start, goal, {algorithm});
    EXPECT_EQ(a.configurations, b.configurations);
    EXPECT_EQ(a.configurations, c.configurations);
    EXPECT_EQ(a.expanded, c.expanded);
  }
}

// Steps another stage asks to avoid are never taken: the plan goes round them at a cost no
// lower than before, and a step every plan needs leaves no path.
TEST(Search, AvoidedStepsAreNeverTaken) {
  lp::Piles piles = lane(10);
  lp::Planner planner(piles, {});
  const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
  const lp::Configuration goal{{at(9, 0), at(9, 2), at(7, 0), at(7, 2)}};
  const lp::Plan first = planner.plan(start, goal, {lp::Algorithm::kAStar});
  ASSERT_EQ(first.status, lp::PlanStatus::kFound);
  ASSERT_GE(first.configurations.size(), 4u);
  std::vector<lp::Step> avoid;
  for (std::size_t i : {std::size_t(1), first.configurations.size() / 2})
    avoid.push_back({first.configurations[i], first.configurations[i + 1]});
  const lp::Plan round = planner.plan(start, goal, {lp::Algorithm::kAStar}, avoid);
  ASSERT_EQ(round.status, lp::PlanStatus::kFound);
  for (std::size_t i = 0; i + 1 < round.configurations.size(); ++i)
    for (const lp::Step& s : avoid)
      EXPECT_FALSE(round.configurations[i] == s.first && round.configurations[i + 1] == s.second)
          << "step " << i << " was to be avoided";
  EXPECT_GE(round.cost, first.cost - 1e-12) << "A* was optimal before";
  EXPECT_EQ(planner.plan(start, goal, {lp::Algorithm::kAStar}).configurations, first.configurations)
      << "nothing of the avoided steps stays with the planner";

  // Every step out of the start avoided: no path.
  std::vector<lp::Step> all;
  for (int leg = 0; leg < lp::kLegCount; ++leg)
    for (lp::PileIndex to = 0; to < piles.size(); ++to) {
      lp::Configuration next = start;
      next[leg] = to;
      if (next != start) all.push_back({start, next});
    }
  EXPECT_EQ(planner.plan(start, goal, {lp::Algorithm::kAStar}, all).status,
            lp::PlanStatus::kNoPath);
}

// The connection bound (planner/connection_bound.h) against brute force: the least widest reach
// of any legal path, a path that attains it, no plan of the search ever narrower, and the
// yes-or-no answer with `enough` on either side of it.
TEST(ConnectionBound, MatchesBruteForceOnRandomFields) {
  const lp::Limits limits;
  std::mt19937_64 rng(20261220);
  int found = 0, no_path = 0, instances = 0, above = 0;
  while (instances < 400) {
    Instance in = random_instance(rng, 9 + int(rng() % 4), limits);
    if (in.legal_configurations.size() < 2) continue;
    ++instances;
    auto pick = [&] { return in.legal_configurations[rng() % in.legal_configurations.size()]; };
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
    // The path is a legal sequence of single steps whose widest stance is the bound.
    lp::Plan as_plan;
    as_plan.configurations = bound.path;
    check_plan(in.p, limits, {}, as_plan, start, goal);
    double widest = 0.0;
    for (const lp::Configuration& q : bound.path)
      widest = std::max(widest, reach(in.p, {int(q[0]), int(q[1]), int(q[2]), int(q[3])}));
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
      as_plan.configurations = within.path;
      check_plan(in.p, limits, {}, as_plan, start, goal);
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
    // The cheapest plan (connection term on) is never narrower; often it is wider.
    lp::CostWeights weights;
    weights.connection = kConnectionWeight;
    const lp::Plan plan = lp::Planner(in.piles, limits, weights).plan(start, goal);
    ASSERT_EQ(plan.status, lp::PlanStatus::kFound);
    const double plan_widest = lp::widest_reach(in.piles, plan.configurations).reach;
    EXPECT_GE(plan_widest, bound.reach - 1e-12);
    if (plan_widest > bound.reach + 1e-9) ++above;
  }
  std::printf(
      "connection bound: %d instances with a path (%d plans wider than the bound), %d "
      "without\n",
      found, above, no_path);
  EXPECT_GE(found, 100);
  EXPECT_GE(no_path, 100);
  EXPECT_GE(above, 5) << "the sample must hold plans the bound tells apart";
}

TEST(ConnectionBound, IllegalEndsHaveNoPathAndTheLimitGivesUp) {
  lp::Piles piles = lane(10);
  const lp::Field field(piles, {});
  const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
  const lp::Configuration goal{{at(9, 0), at(9, 2), at(7, 0), at(7, 2)}};
  const lp::ConnectionBound bound = lp::connection_bound(field, start, goal);
  ASSERT_EQ(bound.status, lp::PlanStatus::kFound);
  EXPECT_GT(bound.expanded, 1u);
  EXPECT_EQ(lp::connection_bound(field, start, goal, 1).status, lp::PlanStatus::kGaveUp);
  const lp::Configuration crossed{{at(2, 2), at(2, 0), at(0, 0), at(0, 2)}};
  EXPECT_EQ(lp::connection_bound(field, crossed, goal).status, lp::PlanStatus::kNoPath);
  EXPECT_EQ(lp::connection_bound(field, start, crossed).status, lp::PlanStatus::kNoPath);
}
