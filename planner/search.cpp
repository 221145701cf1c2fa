#include "planner/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "planner/legality.h"
#include "planner/text.h"

namespace liondance::planner {

const char* algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::kBestFirst:
      return "bfp";
    case Algorithm::kAStar:
      return "astar";
    case Algorithm::kWeightedAStar:
      return "weighted";
  }
  return "unknown";
}

std::optional<Algorithm> algorithm_from_name(const std::string& name) {
  for (Algorithm a : {Algorithm::kBestFirst, Algorithm::kAStar, Algorithm::kWeightedAStar})
    if (name == algorithm_name(a)) return a;
  return std::nullopt;
}

const char* status_name(PlanStatus s) {
  switch (s) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kGaveUp:
      return "gave_up";
  }
  return "unknown";
}

std::vector<Footstep> Plan::footsteps() const {
  std::vector<Footstep> steps;
  for (std::size_t i = 1; i < configurations.size(); ++i)
    for (int k = 0; k < kLegCount; ++k)
      if (configurations[i - 1][k] != configurations[i][k])
        steps.push_back({k, configurations[i - 1][k], configurations[i][k]});
  return steps;
}

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// Open-addressing map from configuration keys to node indices. Cleared by forgetting only
// the slots a search touched, so small searches stay cheap on a big table.
class NodeTable {
 public:
  std::uint32_t* find_or_insert(std::uint64_t key, std::uint32_t value, bool& inserted,
                                const std::vector<std::uint64_t>& keys) {
    if ((used_.size() + 1) * 2 > slots_.size()) grow(keys);
    std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == kNone) {
        slots_[i] = value;
        used_.push_back(std::uint32_t(i));
        inserted = true;
        return &slots_[i];
      }
      if (keys[slots_[i]] == key) {
        inserted = false;
        return &slots_[i];
      }
    }
  }

  void clear() {
    for (std::uint32_t i : used_)
      slots_[i] = kNone;
    used_.clear();
  }

 private:
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return std::size_t(k);
  }

  void grow(const std::vector<std::uint64_t>& keys) {
    std::vector<std::uint32_t> old;
    for (std::uint32_t i : used_)
      old.push_back(slots_[i]);
    slots_.assign(std::max<std::size_t>(1024, slots_.size() * 2), kNone);
    used_.clear();
    std::size_t mask = slots_.size() - 1;
    for (std::uint32_t v : old) {
      std::size_t i = hash(keys[v]) & mask;
      while (slots_[i] != kNone)
        i = (i + 1) & mask;
      slots_[i] = v;
      used_.push_back(std::uint32_t(i));
    }
  }

  std::vector<std::uint32_t> slots_;
  std::vector<std::uint32_t> used_;
};

struct OpenEntry {
  double priority;
  double g;
  std::uint32_t node;
};

// Lowest priority first; among equals the deeper node (larger g), then the older node, so
// the order (and the plan) is the same on every run and machine.
struct OpenOrder {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.priority != b.priority) return a.priority > b.priority;
    if (a.g != b.g) return a.g < b.g;
    return a.node > b.node;
  }
};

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

  Impl(Piles piles, const Limits& limits, const CostWeights& c)
      : field(std::move(piles), limits), costs(c) {
    for (const Pile& p : field.piles()) {
      ground.push_back(p.ground());
      height.push_back(p.height);
    }
  }

  // Per leg, the cheapest cost of walking that leg alone from each pile to its goal pile over
  // the step graph (Dijkstra on the reversed graph). Their sum ignores how the legs constrain
  // each other, so it never overestimates: an admissible, consistent heuristic.
  std::array<std::vector<double>, kLegCount> to_goal;
  std::optional<Configuration> tables_for;

  double edge_cost(PileIndex from, PileIndex to) const {
    return costs.step + costs.distance * length(ground[to] - ground[from]) +
           costs.climb * std::abs(height[to] - height[from]);
  }

  void prepare(const Configuration& goal) {
    if (tables_for == goal) return;
    using Item = std::pair<double, PileIndex>;
    std::vector<Item> heap;
    for (int leg = 0; leg < kLegCount; ++leg) {
      std::vector<double>& dist = to_goal[leg];
      dist.assign(field.size(), std::numeric_limits<double>::infinity());
      dist[goal[leg]] = 0.0;
      heap.assign(1, {0.0, goal[leg]});
      while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>{});
        auto [d, b] = heap.back();
        heap.pop_back();
        if (d > dist[b]) continue;
        for (PileIndex a : field.steps_to(b)) {
          double nd = d + edge_cost(a, b);
          if (nd < dist[a]) {
            dist[a] = nd;
            heap.push_back({nd, a});
            std::push_heap(heap.begin(), heap.end(), std::greater<>{});
          }
        }
      }
    }
    tables_for = goal;
  }

  double heuristic(const Configuration& q) const {
    return to_goal[0][q[0]] + to_goal[1][q[1]] + to_goal[2][q[2]] + to_goal[3][q[3]];
  }

  // `base` plus the soft costs of standing in q, added in that order; the connection term only
  // when it is on (the paper's cost pays nothing for it in the hot path).
  double plus_soft_costs(double base, const Configuration& q) const {
    double c = base + costs.posture * posture_cost(field.piles(), field.limits(), q);
    if (costs.connection != 0.0) c += costs.connection * connection_cost(field.piles(), q);
    return c;
  }

  double move_cost(PileIndex from, PileIndex to, const Configuration& next) const {
    return plus_soft_costs(edge_cost(from, to), next);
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

  Plan search(const Configuration& start, const Configuration& goal, const SearchOptions& o,
              const std::vector<Step>& avoid);
  std::string unreachable_leg(const Configuration& start, const Configuration& goal) const;
  std::string blocked_from(const Configuration& q, const Configuration& goal) const;
};

Plan Planner::Impl::search(const Configuration& start, const Configuration& goal,
                           const SearchOptions& options, const std::vector<Step>& avoid) {
  Plan plan;
  plan.algorithm = options.algorithm;
  const bool greedy = options.algorithm == Algorithm::kBestFirst;
  const double weight = options.algorithm == Algorithm::kAStar ? 1.0 : options.weight;
  plan.bound = greedy ? std::numeric_limits<double>::infinity() : weight;
  const Piles& piles = field.piles();
  const Limits& limits = field.limits();
  const std::uint64_t goal_key = goal.key();

  std::vector<std::pair<std::uint64_t, std::uint64_t>> avoid_steps;  // sorted keys
  for (const auto& [from, to] : avoid)
    avoid_steps.push_back({from.key(), to.key()});
  std::sort(avoid_steps.begin(), avoid_steps.end());

  reset();
  std::uint32_t root = add_node(start.key(), kNone, 0.0, heuristic(start));
  bool inserted = false;
  table.find_or_insert(start.key(), root, inserted, keys);
  auto priority = [&](std::uint32_t n) {
    // BFP orders by the paper's goodness: distance to the goal plus posture, ignoring the past.
    if (greedy) {
      Configuration q = Configuration::from_key(keys[n]);
      return plus_soft_costs(costs.distance * ground_distance(field.piles(), q, goal), q);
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

  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), OpenOrder{});
    OpenEntry top = open.back();
    open.pop_back();
    const std::uint32_t n = top.node;
    if (closed[n] || top.g != g[n]) continue;  // a stale duplicate
    if (keys[n] == goal_key) {                 // A* variants stop when the goal is chosen
      plan.status = PlanStatus::kFound;
      plan.cost = g[n];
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

    // Expand: move one leg to any pile in its step list that keeps the lion legal.
    const Configuration q = Configuration::from_key(keys[n]);
    const double gn = g[n];
    for (int leg = 0; leg < kLegCount; ++leg) {
      for (PileIndex to : field.steps_from(q[leg])) {
        Configuration next = q;
        next[leg] = to;
        if (std::isinf(to_goal[leg][to]) || !is_legal(piles, limits, next)) continue;
        const std::uint64_t key = next.key();
        if (!avoid_steps.empty() &&
            std::binary_search(avoid_steps.begin(), avoid_steps.end(), std::pair{keys[n], key}))
          continue;
        const double cost = gn + move_cost(q[leg], to, next);
        std::uint32_t* slot = table.find_or_insert(key, std::uint32_t(keys.size()), inserted, keys);
        std::uint32_t m;
        if (inserted) {
          m = add_node(key, n, cost, heuristic(next));
          ++plan.generated;
        } else {
          m = *slot;
          if (closed[m] || cost >= g[m]) continue;
          g[m] = cost;
          parent[m] = n;
        }
        if (greedy && key == goal_key) {  // BFP stops as soon as the goal is generated
          plan.status = PlanStatus::kFound;
          plan.cost = g[m];
          plan.configurations = trace(m);
          return plan;
        }
        open.push_back({priority(m), g[m], m});
        std::push_heap(open.begin(), open.end(), OpenOrder{});
      }
    }
  }

  plan.status = PlanStatus::kNoPath;
  plan.closest = Configuration::from_key(keys[closest]);
  plan.reason = "every configuration reachable from the start was tried (" +
                std::to_string(plan.expanded) + "); the closest to the goal is " +
                to_string(*plan.closest) + ". " + blocked_from(*plan.closest, goal);
  return plan;
}

// A leg whose goal pile lies outside the part of the step graph its start pile reaches can
// never get there, whatever the other legs do: answer at once, without searching.
std::string Planner::Impl::unreachable_leg(const Configuration& start,
                                           const Configuration& goal) const {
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
      for (PileIndex b : field.steps_from(a))
        if (!seen[b]) {
          seen[b] = 1;
          stack.push_back(b);
        }
    }
    if (seen[goal[leg]]) continue;
    PileIndex nearest = start[leg];
    for (std::size_t i = 0; i < n; ++i)
      if (seen[i] &&
          length(ground[i] - ground[goal[leg]]) < length(ground[nearest] - ground[goal[leg]]))
        nearest = PileIndex(i);
    const Limits& l = field.limits();
    return std::string("leg ") + std::to_string(leg + 1) + " (" + leg_name(leg) +
           ") can never reach its goal pile " + std::to_string(goal[leg]) + " from pile " +
           std::to_string(start[leg]) + ": no chain of steps within max_step " +
           format_text("%.3g m", l.max_step) + ", max_step_up " +
           format_text("%.3g m", l.max_step_up) + " and max_step_down " +
           format_text("%.3g m", l.max_step_down) +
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

double Planner::step_cost(const Configuration& from, const Configuration& to) const {
  for (int k = 0; k < kLegCount; ++k)
    if (from[k] != to[k]) return impl_->move_cost(from[k], to[k], to);
  return 0.0;
}

double Planner::heuristic(const Configuration& q, const Configuration& goal) const {
  impl_->prepare(goal);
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
  impl_->prepare(goal);
  if (std::string why = impl_->unreachable_leg(start, goal); !why.empty()) {
    refused.reason = why;
    return finish(refused);
  }
  return finish(impl_->search(start, goal, options, avoid));
}

}  // namespace liondance::planner
