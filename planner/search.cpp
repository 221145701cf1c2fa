#include "planner/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "planner/legality.h"
#include "planner/move.h"
#include "planner/open_list.h"
#include "planner/text.h"

namespace liondance::planner {

namespace {
using search_detail::kNone;
using search_detail::NodeTable;
using search_detail::OpenEntry;
using search_detail::OpenOrder;
}  // namespace

struct Planner::Impl {
  Field field;
  CostWeights costs;
  std::vector<Vec2> ground;
  std::vector<double> height;

  // Search state, kept between plans to avoid reallocating.
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> parent;
  std::vector<double> g;
  std::vector<double> h;
  std::vector<char> closed;
  NodeTable table;
  std::vector<OpenEntry> open;
  std::vector<Landing> landing_scratch;

  // A dancer's landing pair with its share of a lion's jump's bound on f: the feet's effort
  // plus the weighted heuristic terms of the two legs.
  struct Pair {
    Landing at;
    Vec2 centre;
    double effort;
    double key;
  };
  std::vector<Pair> head_pairs, tail_pairs;

  Impl(Piles piles, const Limits& limits, const CostWeights& c)
      : field(std::move(piles), limits), costs(c) {
    for (const Pile& p : field.piles()) {
      ground.push_back(p.ground());
      height.push_back(p.height);
    }
  }

  // Per leg, the cheapest cost of moving that leg alone from each pile to its goal pile
  // (Dijkstra on the reversed step and jump graphs), each edge charged the least share of a
  // move's cost one foot can pay for it: its own effort plus the move's base divided among
  // the feet that move. Their sum never overestimates: an admissible, consistent heuristic.
  std::array<std::vector<double>, kLegCount> to_goal;
  std::optional<Configuration> tables_for;
  bool tables_jump = false;

  double leg_effort(PileIndex from, PileIndex to) const {
    const Vec2 v = ground[to] - ground[from];  // sqrt, not hypot: this is the hot path
    return costs.distance * std::sqrt(dot(v, v)) +
           costs.climb * std::abs(height[to] - height[from]);
  }
  double jump_share() const { return std::min(costs.jump / 2.0, costs.lion_jump / 4.0); }

  void prepare(const Configuration& goal, bool jumps) {
    if (tables_for == goal && tables_jump == jumps) return;
    using Item = std::pair<double, PileIndex>;
    std::vector<Item> heap;
    const double share = jump_share();
    for (int leg = 0; leg < kLegCount; ++leg) {
      std::vector<double>& dist = to_goal[leg];
      dist.assign(field.size(), std::numeric_limits<double>::infinity());
      dist[goal[leg]] = 0.0;
      heap.assign(1, {0.0, goal[leg]});
      auto relax = [&](PileIndex a, double nd) {
        if (nd < dist[a]) {
          dist[a] = nd;
          heap.push_back({nd, a});
          std::push_heap(heap.begin(), heap.end(), std::greater<>{});
        }
      };
      while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>{});
        auto [d, b] = heap.back();
        heap.pop_back();
        if (d > dist[b]) continue;
        for (PileIndex a : field.steps_to(b))
          relax(a, d + costs.step + leg_effort(a, b));
        if (jumps)
          for (PileIndex a : field.jumps_to(b))
            relax(a, d + share + leg_effort(a, b));
      }
    }
    tables_for = goal;
    tables_jump = jumps;
  }

  double heuristic(const Configuration& q) const {
    return to_goal[0][q[0]] + to_goal[1][q[1]] + to_goal[2][q[2]] + to_goal[3][q[3]];
  }

  // `base` plus the soft costs of standing in q, added in that order; the connection term only
  // when it is on.
  double plus_soft_costs(double base, const Configuration& q) const {
    double c = base + costs.posture * posture_cost(field.piles(), field.limits(), q);
    if (costs.connection != 0.0) c += costs.connection * connection_cost(field.piles(), q);
    return c;
  }

  double move_cost(const Configuration& from, const Configuration& to) const {
    const std::optional<MoveKind> kind = transition_kind(from, to);
    if (!kind) return 0.0;
    double base = *kind == MoveKind::kStep   ? costs.step
                  : *kind == MoveKind::kJump ? costs.jump
                                             : costs.lion_jump;
    for (int k = 0; k < kLegCount; ++k)
      if (from[k] != to[k]) base += leg_effort(from[k], to[k]);
    return plus_soft_costs(base, to);
  }

  std::uint32_t add_node(std::uint64_t key, std::uint32_t from, double cost, double estimate) {
    keys.push_back(key);
    parent.push_back(from);
    g.push_back(cost);
    h.push_back(estimate);
    closed.push_back(0);
    return std::uint32_t(keys.size() - 1);
  }

  void reset() {
    keys.clear();
    parent.clear();
    g.clear();
    h.clear();
    closed.clear();
    table.clear();
    open.clear();
  }

  std::vector<Configuration> trace(std::uint32_t node) const {
    std::vector<Configuration> path;
    for (std::uint32_t n = node; n != kNone; n = parent[n])
      path.push_back(Configuration::from_key(keys[n]));
    std::reverse(path.begin(), path.end());
    return path;
  }

  // One dancer's landing pairs out of q with finite heuristic terms, sorted by key.
  void pairs_of(const Configuration& q, int dancer, double weight, std::vector<Pair>& out) {
    const int l = 2 * dancer, r = l + 1;
    out.clear();
    landing_scratch.clear();
    field.landings(q[l], q[r], landing_scratch);
    for (const Landing& at : landing_scratch) {
      const double hl = to_goal[l][at.left], hr = to_goal[r][at.right];
      if (std::isinf(hl) || std::isinf(hr)) continue;
      const double effort = leg_effort(q[l], at.left) + leg_effort(q[r], at.right);
      out.push_back(
          {at, 0.5 * (ground[at.left] + ground[at.right]), effort, effort + weight * (hl + hr)});
    }
    std::sort(out.begin(), out.end(), [](const Pair& a, const Pair& b) {
      if (a.key != b.key) return a.key < b.key;
      return std::pair(a.at.left, a.at.right) < std::pair(b.at.left, b.at.right);
    });
  }

  Plan search(const Configuration& start, const Configuration& goal, const SearchOptions& o,
              const std::vector<Step>& avoid);
  std::string unreachable_leg(const Configuration& start, const Configuration& goal,
                              bool jumps) const;
  std::string blocked_from(const Configuration& q, const Configuration& goal) const;
};

Plan Planner::Impl::search(const Configuration& start, const Configuration& goal,
                           const SearchOptions& options, const std::vector<Step>& avoid) {
  Plan plan;
  plan.algorithm = options.algorithm;
  const bool greedy = options.algorithm == Algorithm::kBestFirst;
  const bool jumps = !greedy && field.limits().jumps();
  const double weight = options.algorithm == Algorithm::kAStar ? 1.0 : options.weight;
  plan.bound = greedy ? std::numeric_limits<double>::infinity() : weight;
  const Piles& piles = field.piles();
  const Limits& limits = field.limits();
  const std::uint64_t goal_key = goal.key();
  const double min_sep2 = limits.min_separation * limits.min_separation;
  const double max_sep2 = limits.max_separation * limits.max_separation;

  std::vector<std::pair<std::uint64_t, std::uint64_t>> avoid_steps;  // sorted keys
  for (const auto& [from, to] : avoid)
    avoid_steps.push_back({from.key(), to.key()});
  std::sort(avoid_steps.begin(), avoid_steps.end());

  reset();
  std::uint32_t root = add_node(start.key(), kNone, 0.0, heuristic(start));
  bool inserted = false;
  table.find_or_insert(start.key(), root, inserted, keys);
  auto priority = [&](std::uint32_t n) {
    // BFP orders by the paper's goodness: distance to the goal plus posture (its weights, 1
    // and 0.2), ignoring the past.
    if (greedy) {
      Configuration q = Configuration::from_key(keys[n]);
      return ground_distance(piles, q, goal) + 0.2 * posture_cost(piles, limits, q);
    }
    return g[n] + weight * h[n];
  };
  open.push_back({priority(root), 0.0, root});
  std::uint32_t closest = root;

  if (start == goal) {
    plan.status = PlanStatus::kFound;
    plan.configurations = {start};
    return plan;
  }

  std::optional<std::uint32_t> found;  // BFP: the goal, as soon as it is generated
  // Offers the successor `next` of node n reached for `cost`.
  auto offer = [&](std::uint32_t n, const Configuration& next, double cost) {
    const std::uint64_t key = next.key();
    if (!avoid_steps.empty() &&
        std::binary_search(avoid_steps.begin(), avoid_steps.end(), std::pair{keys[n], key}))
      return;
    std::uint32_t* slot = table.find_or_insert(key, std::uint32_t(keys.size()), inserted, keys);
    std::uint32_t m;
    if (inserted) {
      m = add_node(key, n, cost, heuristic(next));
      ++plan.generated;
    } else {
      m = *slot;
      if (closed[m] || cost >= g[m]) return;
      g[m] = cost;
      parent[m] = n;
    }
    if (greedy && key == goal_key) found = m;
    open.push_back({priority(m), g[m], m});
    std::push_heap(open.begin(), open.end(), OpenOrder{});
  };

  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), OpenOrder{});
    const OpenEntry top = open.back();
    open.pop_back();
    const std::uint32_t n = top.node;
    const bool resumed = std::isfinite(top.lion_done);
    if (top.g != g[n] || closed[n] != resumed) continue;  // a stale duplicate
    const Configuration q = Configuration::from_key(keys[n]);
    const double gn = g[n];
    if (!resumed) {
      if (keys[n] == goal_key) {  // A* variants stop when the goal is chosen
        plan.status = PlanStatus::kFound;
        plan.cost = gn;
        plan.configurations = trace(n);
        return plan;
      }
      closed[n] = 1;
      if (h[n] < h[closest]) closest = n;
      if (++plan.expanded > options.max_expansions) {
        plan.status = PlanStatus::kGaveUp;
        plan.closest = Configuration::from_key(keys[closest]);
        plan.reason = "gave up after " + std::to_string(options.max_expansions) +
                      " expansions (max_expansions); closest configuration reached " +
                      to_string(*plan.closest);
        return plan;
      }

      // Steps: one leg to any pile in its step list that keeps the lion legal.
      for (int leg = 0; leg < kLegCount; ++leg) {
        for (PileIndex to : field.steps_from(q[leg])) {
          Configuration next = q;
          next[leg] = to;
          if (std::isinf(to_goal[leg][to]) || !is_legal(piles, limits, next)) continue;
          offer(n, next, gn + plus_soft_costs(costs.step + leg_effort(q[leg], to), next));
          if (found) {  // BFP stops as soon as the goal is generated
            plan.status = PlanStatus::kFound;
            plan.cost = g[*found];
            plan.configurations = trace(*found);
            return plan;
          }
        }
      }
      // A dancer's jump: both feet of one dancer to a landing pair, the other dancer stays.
      if (jumps) {
        pairs_of(q, 0, weight, head_pairs);
        pairs_of(q, 1, weight, tail_pairs);
        for (int dancer = 0; dancer < 2; ++dancer) {
          const int l = 2 * dancer, r = l + 1;
          for (const Pair& p : dancer == 0 ? head_pairs : tail_pairs) {
            Configuration next = q;
            next[l] = p.at.left;
            next[r] = p.at.right;
            if (!is_legal(piles, limits, next) || !flight_is_legal(piles, limits, q, next))
              continue;
            offer(n, next, gn + plus_soft_costs(costs.jump + p.effort, next));
          }
        }
      }
    } else {
      pairs_of(q, 0, weight, head_pairs);
      pairs_of(q, 1, weight, tail_pairs);
    }
    if (!jumps) continue;

    // The lion's jump: every pair of landings, the head dancer's and the tail dancer's. Their
    // number is the product of the two dancers', so only those whose bound on f (base, effort
    // and weighted heuristic, all but the posture term) is within reach of the best open entry
    // are generated now; the node goes back on the open list for the rest, at their least
    // bound (partial expansion, docs/planner.md).
    if (head_pairs.empty() || tail_pairs.empty()) continue;
    const double fixed = gn + costs.lion_jump;
    const double best = open.empty() ? top.priority : std::max(top.priority, open.front().priority);
    // A tenth of a lion's jump beyond the best: bounds differ by the feet's small efforts, and
    // a band that takes only the very best would bring the node back for each of them.
    const double upto = best + 0.1 * weight * costs.lion_jump;
    double rest = std::numeric_limits<double>::infinity();
    for (const Pair& hp : head_pairs) {
      const double head_part = fixed + hp.key;
      if (head_part + tail_pairs.front().key > upto) {
        rest = std::min(rest, head_part + tail_pairs.front().key);
        break;
      }
      // Skip what an earlier round generated: f bounds at or below lion_done.
      auto first = tail_pairs.begin();
      if (resumed)
        first = std::partition_point(tail_pairs.begin(), tail_pairs.end(), [&](const Pair& p) {
          return head_part + p.key <= top.lion_done;
        });
      for (auto it = first; it != tail_pairs.end(); ++it) {
        const Pair& tp = *it;
        const double bound = head_part + tp.key;
        if (bound > upto) {
          rest = std::min(rest, bound);
          break;
        }
        const Vec2 facing = hp.centre - tp.centre;
        const double sep2 = dot(facing, facing);
        if (!(sep2 >= min_sep2) || sep2 > max_sep2) continue;
        const Configuration next{{hp.at.left, hp.at.right, tp.at.left, tp.at.right}};
        if (!is_legal(piles, limits, next) || !flight_is_legal(piles, limits, q, next)) continue;
        offer(n, next, gn + plus_soft_costs(costs.lion_jump + hp.effort + tp.effort, next));
      }
    }
    if (std::isfinite(rest)) {
      open.push_back({rest, gn, n, upto});
      std::push_heap(open.begin(), open.end(), OpenOrder{});
    }
  }

  plan.status = PlanStatus::kNoPath;
  plan.closest = Configuration::from_key(keys[closest]);
  plan.reason = "every configuration reachable from the start was tried (" +
                std::to_string(plan.expanded) + "); the closest to the goal is " +
                to_string(*plan.closest) + ". " + blocked_from(*plan.closest, goal);
  return plan;
}

// A leg whose goal pile lies outside the part of the step (and jump) graph its start pile
// reaches can never get there, whatever the other legs do: answer at once, without searching.
std::string Planner::Impl::unreachable_leg(const Configuration& start, const Configuration& goal,
                                           bool jumps) const {
  const std::size_t n = field.size();
  std::vector<char> seen(n);
  std::vector<PileIndex> stack;
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (std::isfinite(to_goal[leg][start[leg]])) continue;
    // Only to name the nearest pile the leg can reach: walk forward from its start.
    std::fill(seen.begin(), seen.end(), 0);
    stack.assign(1, start[leg]);
    seen[start[leg]] = 1;
    while (!stack.empty()) {
      PileIndex a = stack.back();
      stack.pop_back();
      auto visit = [&](PileIndex b) {
        if (!seen[b]) {
          seen[b] = 1;
          stack.push_back(b);
        }
      };
      for (PileIndex b : field.steps_from(a))
        visit(b);
      if (jumps)
        for (PileIndex b : field.jumps_from(a))
          visit(b);
    }
    if (seen[goal[leg]]) continue;
    PileIndex nearest = start[leg];
    for (std::size_t i = 0; i < n; ++i)
      if (seen[i] &&
          length(ground[i] - ground[goal[leg]]) < length(ground[nearest] - ground[goal[leg]]))
        nearest = PileIndex(i);
    const Limits& l = field.limits();
    std::string chain = "no chain of steps within max_step " + format_text("%.3g m", l.max_step) +
                        ", max_step_up " + format_text("%.3g m", l.max_step_up) +
                        " and max_step_down " + format_text("%.3g m", l.max_step_down);
    if (jumps)
      chain += ", or jumps within max_jump " + format_text("%.3g m", l.max_jump) +
               ", max_jump_up " + format_text("%.3g m", l.max_jump_up) + " and max_jump_down " +
               format_text("%.3g m", l.max_jump_down) + ",";
    return std::string("leg ") + std::to_string(leg + 1) + " (" + leg_name(leg) +
           ") can never reach its goal pile " + std::to_string(goal[leg]) + " from pile " +
           std::to_string(start[leg]) + ": " + chain +
           " leads there; the nearest it can get is pile " + std::to_string(nearest) + ", " +
           format_text("%.2f m", length(ground[nearest] - ground[goal[leg]])) + " from it";
  }
  return {};
}

// Why the lion is stuck at q: for each leg not on its goal, what stops each step that would
// bring it closer.
std::string Planner::Impl::blocked_from(const Configuration& q, const Configuration& goal) const {
  std::string out;
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (q[leg] == goal[leg]) continue;
    const double now = length(ground[goal[leg]] - ground[q[leg]]);
    std::string why;
    int options = 0;
    for (PileIndex to : field.steps_from(q[leg])) {
      if (length(ground[goal[leg]] - ground[to]) >= now) continue;
      Configuration next = q;
      next[leg] = to;
      auto violations = check_configuration(field.piles(), field.limits(), next);
      if (violations.empty()) continue;  // legal, but it led nowhere better
      if (++options <= 2)
        why += (why.empty() ? "" : "; ") + std::string("to pile ") + std::to_string(to) +
               " breaks " + describe({violations.front()});
    }
    out += std::string(out.empty() ? "" : " ") + "Leg " + std::to_string(leg + 1) + " (" +
           leg_name(leg) + "): ";
    out += options == 0 ? "no pile within one step brings it closer to its goal pile " +
                              std::to_string(goal[leg]) + "."
                        : why + ".";
  }
  return out;
}

Planner::Planner(Piles piles, const Limits& limits, const CostWeights& costs)
    : impl_(std::make_unique<Impl>(std::move(piles), limits, costs)) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const Field& Planner::field() const {
  return impl_->field;
}
const CostWeights& Planner::costs() const {
  return impl_->costs;
}

double Planner::move_cost(const Configuration& from, const Configuration& to) const {
  return impl_->move_cost(from, to);
}

double Planner::heuristic(const Configuration& q, const Configuration& goal) const {
  impl_->prepare(goal, impl_->field.limits().jumps());
  return impl_->heuristic(q);
}

Plan Planner::plan(const Configuration& start, const Configuration& goal,
                   const SearchOptions& options, const std::vector<Step>& avoid) {
  const auto t0 = std::chrono::steady_clock::now();
  auto finish = [&](Plan p) {
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return p;
  };
  Plan refused;
  refused.algorithm = options.algorithm;
  refused.status = PlanStatus::kNoPath;
  const Piles& piles = impl_->field.piles();
  for (const auto* q : {&start, &goal})
    for (int k = 0; k < kLegCount; ++k)
      if ((*q)[k] >= piles.size())
        throw std::out_of_range("pile index " + std::to_string((*q)[k]) + " out of range (" +
                                std::to_string(piles.size()) + " piles)");
  if (options.algorithm == Algorithm::kWeightedAStar && !(options.weight >= 1.0))
    throw std::invalid_argument("weighted A* needs a weight >= 1");

  for (const auto& [q, name] : {std::pair{&start, "start"}, std::pair{&goal, "goal"}}) {
    auto violations = check_configuration(piles, impl_->field.limits(), *q);
    if (!violations.empty()) {
      refused.reason = std::string("the ") + name + " configuration " + to_string(*q) +
                       " is itself illegal: " + describe(violations);
      return finish(refused);
    }
  }
  // BFP is the paper's planner: steps only.
  const bool jumps = options.algorithm != Algorithm::kBestFirst && impl_->field.limits().jumps();
  impl_->prepare(goal, jumps);
  if (std::string why = impl_->unreachable_leg(start, goal, jumps); !why.empty()) {
    refused.reason = why;
    return finish(refused);
  }
  return finish(impl_->search(start, goal, options, avoid));
}

}  // namespace liondance::planner
