// Moves: what moves_of names a plan's transitions, the field's landing pairs against brute
// force, and plans that cross every generated layout in few moves (within 1.25 times the
// fewest, found by a breadth-first search over the rules of tests/planner/rules.h).

#include "planner/move.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

#include "planner/layout.h"
#include "planner/legality.h"
#include "planner/search.h"
#include "tests/planner/rules.h"

namespace lp = liondance::planner;

namespace {

// A lion facing +x: head feet at x = 1.0, tail feet at x = 0.0, left feet at y = +0.25; then
// the same four plates 1.5 m further along (4-7), and one plate holding both feet (8).
lp::Piles field() {
  lp::Piles piles;
  for (double dx : {0.0, 1.5})
    for (auto [x, y] : {std::pair{1.0, 0.25}, {1.0, -0.25}, {0.0, 0.25}, {0.0, -0.25}})
      piles.push_back({x + dx, y, 1.5, 0.19});
  piles.push_back({3.0, 0.0, 1.5, 0.19});
  return piles;
}

}  // namespace

TEST(Moves, TransitionsAreNamedByTheLegsThatMove) {
  const lp::Configuration q{{0, 1, 2, 3}};
  EXPECT_EQ(lp::transition_kind(q, {{4, 1, 2, 3}}), lp::MoveKind::kStep);
  EXPECT_EQ(lp::transition_kind(q, {{0, 1, 2, 7}}), lp::MoveKind::kStep);
  EXPECT_EQ(lp::transition_kind(q, {{4, 5, 2, 3}}), lp::MoveKind::kJump);
  EXPECT_EQ(lp::transition_kind(q, {{0, 1, 6, 7}}), lp::MoveKind::kJump);
  EXPECT_EQ(lp::transition_kind(q, {{4, 5, 0, 1}}), lp::MoveKind::kLionJump);
  EXPECT_FALSE(lp::transition_kind(q, q));
  EXPECT_FALSE(lp::transition_kind(q, {{4, 1, 6, 3}}));  // one foot of each dancer
  EXPECT_FALSE(lp::transition_kind(q, {{4, 5, 6, 3}}));  // three feet
  for (lp::MoveKind k :
       {lp::MoveKind::kStep, lp::MoveKind::kJump, lp::MoveKind::kLionJump, lp::MoveKind::kPivot})
    EXPECT_EQ(lp::move_kind_from_name(lp::move_kind_name(k)), k);
  EXPECT_STREQ(lp::move_kind_name(lp::MoveKind::kLionJump), "lion_jump");
}

TEST(Moves, MovesOfListsEachFootAndThrowsForNoMove) {
  const lp::Piles piles = field();
  // A lion's jump 1.5 m ahead, then the head dancer jumps onto one plate.
  const std::vector<lp::Configuration> plan{{{0, 1, 2, 3}}, {{4, 5, 6, 7}}, {{8, 8, 6, 7}}};
  const std::vector<lp::Move> moves = lp::moves_of(piles, plan);
  ASSERT_EQ(moves.size(), 2u);
  EXPECT_EQ(moves[0].kind, lp::MoveKind::kLionJump);
  EXPECT_EQ(moves[0].from_configuration, 0u);
  ASSERT_EQ(moves[0].legs.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(moves[0].legs[k].leg, k);
    EXPECT_EQ(moves[0].legs[k].from, plan[0][k]);
    EXPECT_EQ(moves[0].legs[k].to, plan[1][k]);
    EXPECT_NEAR(moves[0].legs[k].distance, 1.5, 1e-12);
    EXPECT_EQ(moves[0].legs[k].dz, 0.0);
  }
  EXPECT_NEAR(moves[0].turn, 0.0, 1e-12);
  EXPECT_EQ(moves[1].kind, lp::MoveKind::kJump);
  EXPECT_EQ(moves[1].from_configuration, 1u);
  ASSERT_EQ(moves[1].legs.size(), 2u);
  EXPECT_NEAR(moves[1].legs[0].distance, std::hypot(0.5, 0.25), 1e-12);
  EXPECT_TRUE(lp::check_transition(piles, {}, plan[0], plan[1]).empty());
  EXPECT_TRUE(lp::check_transition(piles, {}, plan[1], plan[2]).empty());

  EXPECT_THROW(lp::moves_of(piles, {plan[0], plan[0]}), std::invalid_argument);
  EXPECT_THROW(lp::moves_of(piles, {plan[0], {{4, 5, 6, 3}}}), std::invalid_argument);
  EXPECT_THROW(lp::moves_of(piles, {plan[0], {{99, 1, 2, 3}}}), std::out_of_range);
  EXPECT_TRUE(lp::moves_of(piles, {plan[0]}).empty());
}

// The head dancer steps sideways so the heading turns: below 30 degrees no pivot, from 30 on a
// pivot of the three planted feet comes first; a lion's jump turns in the air, without one.
TEST(Moves, APivotComesBeforeAMoveThatTurnsTheLionThirtyDegrees) {
  for (double degrees : {29.0, 31.0, -45.0}) {
    SCOPED_TRACE(degrees);
    // Tail at T = (0, 0); the head dancer's left foot moves so that its feet midpoint goes from
    // (1, 0) to 1 m at `degrees`, the right foot R staying: L' = 2 H' - R.
    const double a = degrees * std::numbers::pi / 180.0;
    const double hx = std::cos(a), hy = std::sin(a);
    lp::Piles piles{{1.0, 0.25, 1.5, 0.19},
                    {1.0, -0.25, 1.5, 0.19},
                    {0.0, 0.25, 1.5, 0.19},
                    {0.0, -0.25, 1.5, 0.19},
                    {2 * hx - 1.0, 2 * hy + 0.25, 1.5, 0.19}};
    const std::vector<lp::Configuration> plan{{{0, 1, 2, 3}}, {{4, 1, 2, 3}}};
    const std::vector<lp::Move> moves = lp::moves_of(piles, plan);
    const bool pivot = std::abs(degrees) >= 30.0;
    ASSERT_EQ(moves.size(), pivot ? 2u : 1u);
    if (pivot) {
      EXPECT_EQ(moves[0].kind, lp::MoveKind::kPivot);
      EXPECT_EQ(moves[0].from_configuration, 0u);
      ASSERT_EQ(moves[0].legs.size(), 3u);
      for (const lp::LegMove& f : moves[0].legs) {
        EXPECT_NE(f.leg, 0);
        EXPECT_EQ(f.from, f.to);
      }
      EXPECT_NEAR(moves[0].turn, a, 1e-9);
    }
    EXPECT_EQ(moves.back().kind, lp::MoveKind::kStep);
    EXPECT_NEAR(moves.back().turn, a, 1e-9);
  }
  // The whole lion jumps and lands turned 90 degrees: no pivot.
  lp::Piles piles{{1.0, 0.25, 1.5, 0.19},  {1.0, -0.25, 1.5, 0.19}, {0.0, 0.25, 1.5, 0.19},
                  {0.0, -0.25, 1.5, 0.19}, {0.75, 1.5, 1.5, 0.19},  {1.25, 1.5, 1.5, 0.19},
                  {0.75, 0.5, 1.5, 0.19},  {1.25, 0.5, 1.5, 0.19}};
  const auto moves = lp::moves_of(piles, {{{0, 1, 2, 3}}, {{4, 5, 6, 7}}});
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].kind, lp::MoveKind::kLionJump);
  EXPECT_NEAR(moves[0].turn, std::numbers::pi / 2, 1e-9);
}

// Field::landings lists exactly the pairs the rules allow a dancer's jump to land on (both
// feet leave, each within its jump limits, one shared plate or an L4 pair); jumps_from exactly
// the piles in jump limits; partners exactly L4's pairs.
TEST(Moves, LandingPairsMatchBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int pairs = 0, shared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    lp::Limits limits;
    if (trial % 3 == 2) limits.max_jump = 0.0;
    lp::Piles piles;
    while (piles.size() < 25) {
      lp::Pile p{4.0 * u(rng), 3.0 * u(rng), 0.8 + 1.5 * u(rng), u(rng) < 0.5 ? 0.15 : 0.2};
      bool clear = true;
      for (const lp::Pile& o : piles)
        clear = clear && std::hypot(o.x - p.x, o.y - p.y) >= 0.4;
      if (clear) piles.push_back(p);
    }
    const std::vector<rules::P> p = rules::points(piles);
    const lp::Field field(piles, limits);
    for (lp::PileIndex a = 0; a < piles.size(); ++a) {
      std::vector<lp::PileIndex> jumps, partners;
      for (lp::PileIndex b = 0; b < piles.size(); ++b) {
        if (b == a) continue;
        if (rules::foot_ok(p, limits, int(a), int(b), false)) jumps.push_back(b);
        const double spread = std::hypot(p[a].x - p[b].x, p[a].y - p[b].y);
        if (spread >= limits.min_spread && spread <= limits.max_spread &&
            std::abs(p[a].z - p[b].z) <= limits.max_height_gap)
          partners.push_back(b);
      }
      auto list = [](std::span<const lp::PileIndex> s) {
        return std::vector<lp::PileIndex>(s.begin(), s.end());
      };
      EXPECT_EQ(list(field.jumps_from(a)), jumps);
      EXPECT_EQ(list(field.partners(a)), partners);
      EXPECT_EQ(field.shareable(a), piles[a].radius >= limits.shared_plate_radius);
    }
    for (int k = 0; k < 20; ++k) {
      const lp::PileIndex left = lp::PileIndex(rng() % piles.size());
      const lp::PileIndex right = lp::PileIndex(rng() % piles.size());
      std::vector<std::pair<lp::PileIndex, lp::PileIndex>> expected, got;
      for (lp::PileIndex a = 0; a < piles.size(); ++a)
        for (lp::PileIndex b = 0; b < piles.size(); ++b) {
          if (a == left || b == right) continue;
          if (!rules::foot_ok(p, limits, int(left), int(a), false) ||
              !rules::foot_ok(p, limits, int(right), int(b), false))
            continue;
          const double spread = std::hypot(p[a].x - p[b].x, p[a].y - p[b].y);
          const bool together = a == b && piles[a].radius >= limits.shared_plate_radius;
          const bool apart = a != b && spread >= limits.min_spread && spread <= limits.max_spread &&
                             std::abs(p[a].z - p[b].z) <= limits.max_height_gap;
          if (together || apart) expected.push_back({a, b});
          shared += together;
        }
      std::vector<lp::Landing> landings;
      field.landings(left, right, landings);
      for (const lp::Landing& l : landings)
        got.push_back({l.left, l.right});
      EXPECT_EQ(got, expected);
      pairs += int(expected.size());
    }
  }
  EXPECT_GT(pairs, 1000);
  EXPECT_GT(shared, 50);
}

// for_each_move (what the connection bound and the avoid lists walk) yields exactly the moves
// the rules allow, each once, named by its kind; steps only when asked.
TEST(Moves, ForEachMoveYieldsExactlyTheLegalMoves) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t moves = 0, lion = 0;
  for (int trial = 0; trial < 12; ++trial) {
    lp::Limits limits;
    if (trial % 2) {
      limits.min_separation = 0.6;
      limits.grip = lp::GripReach(lp::Troupe{});
    }
    lp::Piles piles;
    while (piles.size() < 9) {
      lp::Pile p{2.8 * u(rng), 1.4 * u(rng), 1.0 + 0.8 * u(rng), trial % 3 ? 0.19 : 0.15};
      bool clear = true;
      for (const lp::Pile& o : piles)
        clear = clear && std::hypot(o.x - p.x, o.y - p.y) >= 0.4;
      if (clear) piles.push_back(p);
    }
    const std::vector<rules::P> p = rules::points(piles);
    const std::vector<rules::Q> legal = rules::all_legal(p, limits);
    const lp::Field field(piles, limits);
    for (const rules::Q& q : legal) {
      for (bool jumps : {true, false}) {
        std::vector<std::pair<rules::Q, lp::MoveKind>> got, expected;
        lp::for_each_move(
            field,
            {{lp::PileIndex(q[0]), lp::PileIndex(q[1]), lp::PileIndex(q[2]), lp::PileIndex(q[3])}},
            jumps, [&](const lp::Configuration& next, lp::MoveKind kind) {
              got.push_back({{int(next[0]), int(next[1]), int(next[2]), int(next[3])}, kind});
            });
        for (const rules::Q& next : legal)
          if (rules::move_ok(p, limits, q, next, jumps)) {
            const rules::Kind k = rules::kind_of(q, next);
            expected.push_back({next, k == rules::Kind::kStep   ? lp::MoveKind::kStep
                                      : k == rules::Kind::kJump ? lp::MoveKind::kJump
                                                                : lp::MoveKind::kLionJump});
            lion += k == rules::Kind::kLion;
          }
        std::sort(got.begin(), got.end());
        std::sort(expected.begin(), expected.end());
        EXPECT_EQ(got, expected);
        moves += expected.size();
      }
    }
  }
  EXPECT_GT(moves, 2000u);
  EXPECT_GT(lion, 200u);
}

namespace {

// The fewest moves from start to goal by breadth-first search over the rules: the legal
// configurations as pairs of dancer stances, each configuration's moves found among those
// sharing its head stance (the tail dancer moves), its tail stance (the head dancer moves), or
// neither (a lion's jump: both stances within a jump of the old ones). -1 when there is none.
int fewest_moves(const lp::Piles& piles, const lp::Limits& l, const lp::Configuration& start,
                 const lp::Configuration& goal) {
  const std::vector<rules::P> p = rules::points(piles);
  const int n = int(p.size());
  std::vector<std::pair<int, int>> stances;  // one dancer's (left, right)
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double spread = std::hypot(p[a].x - p[b].x, p[a].y - p[b].y);
      if ((a == b && p[a].r >= l.shared_plate_radius) ||
          (a != b && spread >= l.min_spread && spread <= l.max_spread &&
           std::abs(p[a].z - p[b].z) <= l.max_height_gap))
        stances.push_back({a, b});
    }
  const int m = int(stances.size());
  std::vector<std::vector<int>> by_head(m), by_tail(m);  // configuration ids
  std::vector<std::pair<int, int>> config;               // (head stance, tail stance)
  std::map<rules::Q, int> id;
  for (int h = 0; h < m; ++h)
    for (int t = 0; t < m; ++t) {
      const rules::Q q{stances[h].first, stances[h].second, stances[t].first, stances[t].second};
      if (!rules::legal(p, l, q)) continue;
      id[q] = int(config.size());
      by_head[h].push_back(int(config.size()));
      by_tail[t].push_back(int(config.size()));
      config.push_back({h, t});
    }
  auto q_of = [&](int c) {
    const auto& [h, t] = config[c];
    return rules::Q{stances[h].first, stances[h].second, stances[t].first, stances[t].second};
  };
  auto jumpable = [&](int from, int to) {
    const auto &a = stances[from], &b = stances[to];
    return a.first != b.first && a.second != b.second &&
           rules::foot_ok(p, l, a.first, b.first, false) &&
           rules::foot_ok(p, l, a.second, b.second, false);
  };
  const rules::Q s{int(start[0]), int(start[1]), int(start[2]), int(start[3])};
  const rules::Q g{int(goal[0]), int(goal[1]), int(goal[2]), int(goal[3])};
  if (!id.count(s) || !id.count(g)) return -1;
  std::vector<int> depth(config.size(), -1);
  std::vector<int> frontier{id[s]};
  depth[id[s]] = 0;
  for (int d = 0; !frontier.empty(); ++d) {
    std::vector<int> next;
    for (int c : frontier) {
      if (c == id[g]) return d;
      const rules::Q q = q_of(c);
      auto visit = [&](int e) {
        if (depth[e] < 0 && rules::move_ok(p, l, q, q_of(e))) {
          depth[e] = d + 1;
          next.push_back(e);
        }
      };
      for (int e : by_tail[config[c].second])
        visit(e);
      for (int e : by_head[config[c].first])
        visit(e);
      for (int h = 0; h < m; ++h)
        if (jumpable(config[c].first, h))
          for (int e : by_head[h])
            if (jumpable(config[c].second, config[e].second)) visit(e);
    }
    frontier = std::move(next);
  }
  return -1;
}

// Shot files' limits (shot/shot.h, which the planner library does not link): the grip on, the
// dancers closer, the costume's length.
lp::Limits shot_like() {
  lp::Limits l;
  const lp::Troupe troupe;
  l.min_separation = 0.6;
  l.max_separation = lp::costume_separation(troupe);
  l.grip = lp::GripReach(troupe);
  return l;
}

}  // namespace

// On every generated layout (four kinds, seeds 1-6) the default search's plan takes at most
// 1.25 times the fewest moves: by design (moves_bound), checked against breadth-first search;
// and it costs at most the weight times A*'s.
TEST(Moves, PlansCrossEveryGeneratedLayoutWithinAQuarterOfTheFewestMoves) {
  const lp::Limits limits = shot_like();
  const lp::SearchOptions defaults;
  const double bound = lp::moves_bound(limits, {}, defaults.weight);
  ASSERT_LE(bound, 1.25);
  int layouts = 0, jumped = 0, total_moves = 0, total_fewest = 0;
  for (lp::LayoutKind kind : {lp::LayoutKind::kCompetition, lp::LayoutKind::kGrid,
                              lp::LayoutKind::kQuincunx, lp::LayoutKind::kRandom})
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      SCOPED_TRACE(std::string(lp::layout_name(kind)) + " seed " + std::to_string(seed));
      const lp::Layout layout = lp::generate_layout({kind, 0, seed}, limits);
      lp::Planner planner(layout.piles, limits);
      const lp::Plan plan = planner.plan(layout.start, layout.goal);
      ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << plan.reason;
      const lp::Plan optimal = planner.plan(layout.start, layout.goal, {lp::Algorithm::kAStar});
      ASSERT_EQ(optimal.status, lp::PlanStatus::kFound) << optimal.reason;
      EXPECT_LE(plan.cost, defaults.weight * optimal.cost + 1e-9);
      EXPECT_GE(plan.cost, optimal.cost - 1e-9);
      const int moves = int(plan.configurations.size()) - 1;
      const int fewest = fewest_moves(layout.piles, limits, layout.start, layout.goal);
      ASSERT_GT(fewest, 0);
      EXPECT_LE(moves, bound * fewest) << moves << " moves, the fewest " << fewest;
      EXPECT_GE(moves, fewest);
      for (const lp::Move& m : lp::moves_of(layout.piles, plan.configurations))
        jumped += m.kind == lp::MoveKind::kJump || m.kind == lp::MoveKind::kLionJump;
      total_moves += moves;
      total_fewest += fewest;
      ++layouts;
    }
  std::printf("%d layouts: %d moves in all (the fewest %d), %d of them jumps\n", layouts,
              total_moves, total_fewest, jumped);
  EXPECT_GT(jumped, layouts) << "generated layouts are crossed with jumps";
}

// Competition sets at real spacing (poles 1.25-1.6 m apart, each dancer on one plate): only
// jumps cross them; the default plan takes the fewest moves and A* the optimal cost (brute
// force). Shot limits, the grip on.
TEST(Moves, RealSpacingSetsAreCrossedWithJumpsInTheFewestMoves) {
  const lp::Limits limits = shot_like();
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    lp::LayoutOptions options{lp::LayoutKind::kCompetition, 0, seed};
    options.spacing = lp::LayoutSpacing::kReal;
    const lp::Layout layout = lp::generate_layout(options, limits);
    lp::Planner planner(layout.piles, limits);
    const lp::Plan plan = planner.plan(layout.start, layout.goal);
    ASSERT_EQ(plan.status, lp::PlanStatus::kFound) << plan.reason;
    EXPECT_EQ(int(plan.configurations.size()) - 1,
              fewest_moves(layout.piles, limits, layout.start, layout.goal));
    for (const lp::Move& m : lp::moves_of(layout.piles, plan.configurations))
      EXPECT_NE(m.kind, lp::MoveKind::kStep);
    const std::vector<rules::P> p = rules::points(layout.piles);
    const auto q = [](const lp::Configuration& c) {
      return rules::Q{int(c[0]), int(c[1]), int(c[2]), int(c[3])};
    };
    const double optimum = rules::brute_force(p, limits, {}, rules::all_legal(p, limits),
                                              q(layout.start), q(layout.goal));
    EXPECT_NEAR(planner.plan(layout.start, layout.goal, {lp::Algorithm::kAStar}).cost, optimum,
                1e-9);
    EXPECT_EQ(planner.plan(layout.start, layout.goal, {lp::Algorithm::kBestFirst}).status,
              lp::PlanStatus::kNoPath);
  }
}
