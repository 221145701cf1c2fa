// The search against an independent brute-force solver (tests/planner/rules.h) on many small
// random fields, jumps, shared plates and the grip included; the heuristic's admissibility and
// consistency over every legal configuration; the paper's Figure 8 (a raised pile is walked
// around); the answers when there is no path.

#include "planner/search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <random>

#include "planner/legality.h"
#include "planner/move.h"
#include "tests/planner/rules.h"

namespace lp = liondance::planner;

namespace {

double uniform(std::mt19937_64& rng) {
  return double(rng() >> 11) * 0x1.0p-53;
}

struct Instance {
  lp::Piles piles;
  std::vector<rules::P> p;
  lp::Limits limits;
  std::vector<rules::Q> legal;
};

// The rules the instances are drawn under, in turn: the library's defaults (jumps, shared
// plates, no grip), the grip on with the dancers closer (as shot files plan), jumps off (the
// paper's moves), and the grip with a tail dancer that leaves only once the head dancer has
// landed (lion_jump_lag 1).
lp::Limits variant(int i) {
  lp::Limits l;
  switch (i % 4) {
    case 1:
      l.min_separation = 0.6;
      l.grip = lp::GripReach(lp::Troupe{});
      break;
    case 2:
      l.max_jump = 0.0;
      break;
    case 3:
      l.min_separation = 0.6;
      l.grip = lp::GripReach(lp::Troupe{});
      l.lion_jump_lag = 1.0;
      break;
  }
  return l;
}

// n piles scattered over a small patch, plates never closer than 0.4 m, heights 1.0-1.9 m (so
// some climbs are too high to step and some to jump); plates of radius 0.19 (a dancer's two
// feet fit on one) or 0.15 (they do not).
Instance random_instance(std::mt19937_64& rng, int n, const lp::Limits& limits) {
  Instance in;
  in.limits = limits;
  const double radius = rng() % 2 ? 0.19 : 0.15;
  while (int(in.piles.size()) < n) {
    double x = 3.0 * uniform(rng), y = 1.4 * uniform(rng), z = 1.0 + 0.9 * uniform(rng);
    bool clear = true;
    for (const auto& q : in.piles)
      clear = clear && std::hypot(q.x - x, q.y - y) >= 0.4;
    if (clear) in.piles.push_back({x, y, z, radius});
  }
  in.p = rules::points(in.piles);
  in.legal = rules::all_legal(in.p, limits);
  return in;
}

lp::Configuration to_config(const rules::Q& a) {
  return {{lp::PileIndex(a[0]), lp::PileIndex(a[1]), lp::PileIndex(a[2]), lp::PileIndex(a[3])}};
}
rules::Q to_q(const lp::Configuration& c) {
  return {int(c[0]), int(c[1]), int(c[2]), int(c[3])};
}

// Every configuration legal and every transition one legal move by the rules (steps only
// unless `jumps`), moves_of naming its kind; returns the plan's cost under the documented cost.
double check_plan(const Instance& in, const lp::CostWeights& w, const lp::Plan& plan,
                  const lp::Configuration& start, const lp::Configuration& goal,
                  bool jumps = true) {
  EXPECT_FALSE(plan.configurations.empty());
  if (plan.configurations.empty()) return INFINITY;
  EXPECT_EQ(plan.configurations.front(), start);
  EXPECT_EQ(plan.configurations.back(), goal);
  const std::vector<lp::Move> moves = lp::moves_of(in.piles, plan.configurations);
  std::size_t m = 0;
  double cost = 0;
  for (std::size_t i = 0; i < plan.configurations.size(); ++i) {
    const rules::Q q = to_q(plan.configurations[i]);
    EXPECT_TRUE(rules::legal(in.p, in.limits, q)) << "configuration " << i << " illegal";
    if (i == 0) continue;
    const rules::Q prev = to_q(plan.configurations[i - 1]);
    EXPECT_TRUE(rules::move_ok(in.p, in.limits, prev, q, jumps)) << "transition " << i;
    EXPECT_TRUE(lp::check_transition(in.piles, in.limits, plan.configurations[i - 1],
                                     plan.configurations[i])
                    .empty())
        << "transition " << i;
    while (m < moves.size() && moves[m].kind == lp::MoveKind::kPivot)
      ++m;
    const rules::Kind kind = rules::kind_of(prev, q);
    const lp::MoveKind expected = kind == rules::Kind::kStep   ? lp::MoveKind::kStep
                                  : kind == rules::Kind::kJump ? lp::MoveKind::kJump
                                                               : lp::MoveKind::kLionJump;
    EXPECT_TRUE(m < moves.size() && moves[m].kind == expected &&
                moves[m].from_configuration == i - 1)
        << "transition " << i;
    ++m;
    cost += rules::move_cost(in.p, in.limits, w, prev, q);
  }
  return cost;
}

// Costs the instances plan with, in turn: the defaults (a move's base dominates), the
// connection term on, and weights where a foot's effort and the posture matter as much as
// the move (so the heuristic's shares are tested where they are tight).
lp::CostWeights weights(int i) {
  lp::CostWeights w;
  if (i % 3 == 1) w.connection = 3.0;
  if (i % 3 == 2) {
    w.step = 0.1;
    w.jump = 0.3;
    w.lion_jump = 0.5;
    w.distance = 1.0;
    w.climb = 0.5;
    w.posture = 0.2;
  }
  return w;
}

}  // namespace

TEST(Search, MatchesBruteForceOnRandomFieldsWithJumps) {
  std::mt19937_64 rng(20261221);
  int found = 0, no_path = 0, instances = 0, with_jumps = 0, steps_only_none = 0;
  std::size_t longest = 0;
  while (instances < 240) {
    Instance in = random_instance(rng, 8 + int(rng() % 4), variant(instances));
    if (in.legal.size() < 2) continue;
    const lp::CostWeights w = weights(instances);
    ++instances;
    auto pick = [&] { return in.legal[rng() % in.legal.size()]; };
    const rules::Q s = pick(), g = pick();
    const double optimum = rules::brute_force(in.p, in.limits, w, in.legal, s, g);
    const double steps_only = rules::brute_force(in.p, in.limits, w, in.legal, s, g, false);
    lp::Planner planner(in.piles, in.limits, w);
    const lp::Configuration start = to_config(s), goal = to_config(g);
    SCOPED_TRACE("instance " + std::to_string(instances) + " start " + lp::to_string(start) +
                 " goal " + lp::to_string(goal));

    const lp::Plan astar = planner.plan(start, goal, {lp::Algorithm::kAStar});
    const lp::Plan weighted = planner.plan(start, goal);  // the default: w = 1.1
    const lp::Plan loose = planner.plan(start, goal, {lp::Algorithm::kWeightedAStar, 1.5});
    const lp::Plan bfp = planner.plan(start, goal, {lp::Algorithm::kBestFirst});
    // BFP is the paper's planner: steps only, a path exactly when steps alone find one.
    if (std::isinf(steps_only)) {
      EXPECT_EQ(bfp.status, lp::PlanStatus::kNoPath);
      EXPECT_FALSE(bfp.reason.empty());
      ++steps_only_none;
    } else {
      EXPECT_EQ(bfp.status, lp::PlanStatus::kFound) << bfp.reason;
      if (bfp.status == lp::PlanStatus::kFound) {
        EXPECT_NEAR(bfp.cost, check_plan(in, w, bfp, start, goal, false), 1e-9);
      }
    }
    if (std::isinf(optimum)) {
      ++no_path;
      for (const lp::Plan* plan : {&astar, &weighted, &loose}) {
        EXPECT_EQ(plan->status, lp::PlanStatus::kNoPath) << lp::algorithm_name(plan->algorithm);
        EXPECT_FALSE(plan->reason.empty());
      }
      continue;
    }
    ++found;
    ASSERT_EQ(astar.status, lp::PlanStatus::kFound) << astar.reason;
    longest = std::max(longest, astar.configurations.size());
    EXPECT_NEAR(check_plan(in, w, astar, start, goal), optimum, 1e-9);
    EXPECT_NEAR(astar.cost, optimum, 1e-9);
    EXPECT_LE(optimum, steps_only + 1e-9);
    if (optimum < steps_only - 1e-9) ++with_jumps;
    for (const auto& [plan, bound] : {std::pair{&weighted, 1.1}, std::pair{&loose, 1.5}}) {
      ASSERT_EQ(plan->status, lp::PlanStatus::kFound);
      const double c = check_plan(in, w, *plan, start, goal);
      EXPECT_NEAR(plan->cost, c, 1e-9);
      EXPECT_LE(c, bound * optimum + 1e-9);
      EXPECT_GE(c, optimum - 1e-9);
    }
  }
  std::printf(
      "brute force: %d instances with a path (longest %zu configurations, %d cheaper with "
      "jumps), %d without; %d without a path of steps\n",
      found, longest, with_jumps, no_path, steps_only_none);
  // The sample must exercise every answer, or the comparison proves little.
  EXPECT_GE(found, 60);
  EXPECT_GE(no_path, 20);
  EXPECT_GE(with_jumps, 30);
  EXPECT_GT(steps_only_none, no_path) << "some fields only jumps cross";
  EXPECT_GE(longest, 5u);
}

// h(q) <= the cheapest cost from q to the goal (admissible) and h(q) <= c(q, q') + h(q') for
// every legal move (consistent), over every legal configuration of each field: the cost to go
// by a Dijkstra search backwards over the brute-force moves.
TEST(Search, HeuristicIsAdmissibleAndConsistentEverywhere) {
  std::mt19937_64 rng(7);
  int fields = 0, finite = 0;
  for (int i = 0; fields < 40 && i < 400; ++i) {
    Instance in = random_instance(rng, 8 + int(rng() % 3), variant(i));
    if (in.legal.size() < 2) continue;
    ++fields;
    const lp::CostWeights w = weights(i);
    const rules::Q goal = in.legal[rng() % in.legal.size()];
    lp::Planner planner(in.piles, in.limits, w);
    const std::size_t n = in.legal.size();
    std::vector<std::vector<std::pair<std::size_t, double>>> into(n);  // moves j -> i, cost
    std::size_t goal_id = 0;
    for (std::size_t a = 0; a < n; ++a) {
      if (in.legal[a] == goal) goal_id = a;
      for (std::size_t b = 0; b < n; ++b)
        if (rules::move_ok(in.p, in.limits, in.legal[a], in.legal[b]))
          into[b].push_back({a, rules::move_cost(in.p, in.limits, w, in.legal[a], in.legal[b])});
    }
    std::vector<double> to_go(n, INFINITY);
    std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t>>,
                        std::greater<>>
        open;
    to_go[goal_id] = 0;
    open.push({0.0, goal_id});
    while (!open.empty()) {
      auto [d, b] = open.top();
      open.pop();
      if (d > to_go[b]) continue;
      for (auto [a, c] : into[b])
        if (d + c < to_go[a]) open.push({to_go[a] = d + c, a});
    }
    for (std::size_t b = 0; b < n; ++b) {
      const double hb = planner.heuristic(to_config(in.legal[b]), to_config(goal));
      if (std::isfinite(to_go[b])) {
        ++finite;
        EXPECT_LE(hb, to_go[b] + 1e-9) << lp::to_string(to_config(in.legal[b]));
      }
      for (auto [a, c] : into[b]) {
        const double ha = planner.heuristic(to_config(in.legal[a]), to_config(goal));
        EXPECT_LE(ha, c + hb + 1e-9) << "move " << lp::to_string(to_config(in.legal[a])) << " -> "
                                     << lp::to_string(to_config(in.legal[b]));
        EXPECT_NEAR(c, planner.move_cost(to_config(in.legal[a]), to_config(in.legal[b])), 1e-9);
      }
    }
  }
  EXPECT_EQ(fields, 40);
  EXPECT_GT(finite, 1000);
}

// The most moves a plan of the default search can take, relative to the fewest, by design.
TEST(Search, MovesBoundOfTheDefaultCostIsWithinAQuarter) {
  const lp::SearchOptions defaults;
  lp::Limits shot;
  shot.min_separation = 0.6;
  shot.grip = lp::GripReach(lp::Troupe{});
  for (const lp::Limits& limits : {lp::Limits{}, shot})
    EXPECT_LE(lp::moves_bound(limits, {}, defaults.weight), 1.25);
  lp::CostWeights connected;
  connected.connection = 1.0;
  EXPECT_TRUE(std::isinf(lp::moves_bound({}, connected, 1.1)));
  EXPECT_DOUBLE_EQ(lp::moves_bound({}, {}, 1.0) * 1.5, lp::moves_bound({}, {}, 1.5));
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

// The paper's Figure 8: BFP walks round a pile raised on its way; A*, with jumps, never lands
// on it either.
TEST(Search, RaisedPileOnThePlanIsWalkedAround) {
  lp::Piles piles = lane(10);
  // Head feet on column 2, tail feet on column 0; rows 0 (left, +y) and 2 (right).
  const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
  const lp::Configuration goal{{at(9, 0), at(9, 2), at(7, 0), at(7, 2)}};
  for (auto algorithm : {lp::Algorithm::kBestFirst, lp::Algorithm::kAStar}) {
    SCOPED_TRACE(lp::algorithm_name(algorithm));
    lp::Plan before = lp::Planner(piles, {}).plan(start, goal, {algorithm});
    ASSERT_EQ(before.status, lp::PlanStatus::kFound);
    // Raise a pile the plan stands on (not a start or goal pile) far beyond any climb.
    lp::PileIndex raised = lp::PileIndex(-1);
    for (const auto& q : before.configurations)
      for (int k = 0; k < 4; ++k) {
        bool endpoint = std::count(start.legs.begin(), start.legs.end(), q[k]) ||
                        std::count(goal.legs.begin(), goal.legs.end(), q[k]);
        if (!endpoint && raised == lp::PileIndex(-1)) raised = q[k];
      }
    ASSERT_NE(raised, lp::PileIndex(-1));
    lp::Piles tall = piles;
    tall[raised].height += 1.3;
    lp::Plan after = lp::Planner(tall, {}).plan(start, goal, {algorithm});
    ASSERT_EQ(after.status, lp::PlanStatus::kFound) << after.reason;
    for (std::size_t i = 0; i < after.configurations.size(); ++i) {
      const auto& q = after.configurations[i];
      EXPECT_EQ(std::count(q.legs.begin(), q.legs.end(), raised), 0) << "configuration " << i;
      if (i > 0) {
        EXPECT_TRUE(lp::check_transition(tall, {}, after.configurations[i - 1], q).empty());
      }
    }
    if (algorithm == lp::Algorithm::kBestFirst) {
      for (const lp::Move& m : lp::moves_of(tall, after.configurations))
        EXPECT_TRUE(m.kind == lp::MoveKind::kStep || m.kind == lp::MoveKind::kPivot);
    } else {
      EXPECT_GE(after.cost, before.cost);
    }
  }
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
  // With the grip on, a goal whose head dancer stands 0.9 m higher: the tail dancer cannot
  // hold the belt 1.2 m ahead (L7).
  lp::Limits grip;
  grip.grip = lp::GripReach(lp::Troupe{});
  for (int row : {0, 2})
    piles[at(5, row)].height += 0.9;
  p = lp::Planner(piles, grip)
          .plan({{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}},
                {{at(5, 0), at(5, 2), at(3, 0), at(3, 2)}});
  EXPECT_NE(p.reason.find("goal"), std::string::npos) << p.reason;
  EXPECT_NE(p.reason.find("L7"), std::string::npos) << p.reason;
}

// A second lane beyond any step and any jump: the leg that can never get there is named at
// once, with the jump limits it would need; with the lanes a jump apart, jumps cross and BFP,
// which only steps, still cannot.
TEST(Search, UnreachableGoalPileEndsAtOnceNamingTheLeg) {
  for (double gap : {3.0, 1.5}) {
    lp::Piles piles = lane(6);
    for (int c = 0; c < 3; ++c)
      for (double y : {0.45, 0.0, -0.45})
        piles.push_back({3.0 + gap + 0.6 * c, y, 1.5, 0.19});
    lp::Planner planner(piles, {});
    const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
    const lp::Configuration goal{{at(8, 0), at(8, 2), at(6, 0), at(6, 2)}};
    const lp::Plan bfp = planner.plan(start, goal, {lp::Algorithm::kBestFirst});
    EXPECT_EQ(bfp.status, lp::PlanStatus::kNoPath);
    EXPECT_EQ(bfp.expanded, 0u);
    EXPECT_NE(bfp.reason.find("leg 1 (head-left) can never reach"), std::string::npos)
        << bfp.reason;
    const lp::Plan p = planner.plan(start, goal);
    if (gap > 1.9) {
      EXPECT_EQ(p.status, lp::PlanStatus::kNoPath);
      EXPECT_EQ(p.expanded, 0u);
      EXPECT_NE(p.reason.find("leg 1 (head-left) can never reach"), std::string::npos) << p.reason;
      EXPECT_NE(p.reason.find("max_jump 1.9"), std::string::npos) << p.reason;
    } else {
      EXPECT_EQ(p.status, lp::PlanStatus::kFound) << p.reason;
    }
  }
}

TEST(Search, ExhaustedSearchNamesTheClosestConfigurationAndWhatBlocksIt) {
  // Two wide ends joined by a single file of plates too small for two feet: every foot can
  // walk the file alone, but a dancer's two feet on one line are always crossed (L6), so the
  // lion cannot pass by steps. (Lion's jumps pass: a lion standing askew keeps both dancers'
  // feet uncrossed on the file; this is the paper's model, jumps off.)
  lp::Limits steps_only;
  steps_only.max_jump = 0.0;
  lp::Piles piles;
  for (int c = 0; c < 3; ++c)
    for (double y : {0.3, -0.3})
      piles.push_back({0.6 * c, y, 1.5, 0.15});
  for (int c = 3; c < 8; ++c)
    piles.push_back({0.6 * c, 0.0, 1.5, 0.15});
  for (int c = 8; c < 11; ++c)
    for (double y : {0.3, -0.3})
      piles.push_back({0.6 * c, y, 1.5, 0.15});
  const lp::Configuration start{{4, 5, 0, 1}};
  const lp::PileIndex g0 = lp::PileIndex(piles.size() - 6);
  const lp::Configuration goal{{g0 + 4, g0 + 5, g0 + 0, g0 + 1}};
  ASSERT_TRUE(lp::is_legal(piles, steps_only, start));
  ASSERT_TRUE(lp::is_legal(piles, steps_only, goal));
  for (auto algorithm : {lp::Algorithm::kBestFirst, lp::Algorithm::kAStar}) {
    lp::Planner planner(piles, steps_only);
    lp::Plan p = planner.plan(start, goal, {algorithm});
    EXPECT_EQ(p.status, lp::PlanStatus::kNoPath);
    ASSERT_TRUE(p.closest.has_value());
    EXPECT_TRUE(lp::is_legal(piles, steps_only, *p.closest));
    EXPECT_LT(p.expanded, 1000u);
    EXPECT_NE(p.reason.find("closest"), std::string::npos) << p.reason;
    EXPECT_NE(p.reason.find("Leg 1 (head-left)"), std::string::npos) << p.reason;
  }
}

TEST(Search, GivesUpAtTheExpansionLimit) {
  lp::Piles piles = lane(10);
  lp::Planner planner(piles, {});
  lp::SearchOptions options{lp::Algorithm::kAStar};
  options.max_expansions = 1;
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
    EXPECT_EQ(a.generated, c.generated);
  }
}

// Moves another stage asks to avoid are never taken: the plan goes round them at a cost no
// lower than before, and avoiding every move out of the start leaves no path.
TEST(Search, AvoidedStepsAreNeverTaken) {
  lp::Piles piles = lane(14);
  lp::Planner planner(piles, {});
  const lp::Configuration start{{at(2, 0), at(2, 2), at(0, 0), at(0, 2)}};
  const lp::Configuration goal{{at(13, 0), at(13, 2), at(11, 0), at(11, 2)}};
  const lp::Plan first = planner.plan(start, goal, {lp::Algorithm::kAStar});
  ASSERT_EQ(first.status, lp::PlanStatus::kFound);
  ASSERT_GE(first.configurations.size(), 4u);
  std::vector<lp::Step> avoid;
  for (std::size_t i : {std::size_t(0), first.configurations.size() / 2})
    avoid.push_back({first.configurations[i], first.configurations[i + 1]});
  const lp::Plan round = planner.plan(start, goal, {lp::Algorithm::kAStar}, avoid);
  ASSERT_EQ(round.status, lp::PlanStatus::kFound);
  for (std::size_t i = 0; i + 1 < round.configurations.size(); ++i)
    for (const lp::Step& s : avoid)
      EXPECT_FALSE(round.configurations[i] == s.first && round.configurations[i + 1] == s.second)
          << "move " << i << " was to be avoided";
  EXPECT_GE(round.cost, first.cost - 1e-12) << "A* was optimal before";
  EXPECT_EQ(planner.plan(start, goal, {lp::Algorithm::kAStar}).configurations, first.configurations)
      << "nothing of the avoided moves stays with the planner";

  // Every move out of the start avoided: no path.
  std::vector<lp::Step> all;
  lp::for_each_move(planner.field(), start, true, [&](const lp::Configuration& next, lp::MoveKind) {
    all.push_back({start, next});
  });
  EXPECT_GT(all.size(), 20u);
  EXPECT_EQ(planner.plan(start, goal, {lp::Algorithm::kAStar}, all).status,
            lp::PlanStatus::kNoPath);
}
