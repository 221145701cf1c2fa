#include "planner/connection_bound.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "planner/legality.h"
#include "planner/move.h"

namespace liondance::planner {

// Dijkstra with max in place of +: a configuration's label is the least widest reach of any
// path to it found so far. Labels only grow along a path, so the first time the goal leaves
// the queue its label is optimal. Ties leave in key order, so the path is deterministic.
// With `enough`, labels are max(reach, enough), still a bottleneck measure; the configurations
// within it tie, and among them the one whose legs are nearest their goal piles leaves first,
// so a path within `enough` is found without labelling every configuration within it. The
// first label above `enough` to leave the queue answers no.
ConnectionBound connection_bound(const Field& field, const Configuration& start,
                                 const Configuration& goal, std::size_t max_expansions,
                                 double enough) {
  const Piles& piles = field.piles();
  const Limits& limits = field.limits();
  ConnectionBound out;
  if (!is_legal(piles, limits, start) || !is_legal(piles, limits, goal)) return out;

  struct Label {
    double reach;
    std::uint64_t parent;
    bool closed;
  };
  std::unordered_map<std::uint64_t, Label> labels;
  using Entry = std::tuple<double, double, std::uint64_t>;  // label, distance to goal, key
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  // The legs' ground distance to their goal piles, where the label is `enough` (0 elsewhere:
  // plain key order).
  auto to_goal = [&](const Configuration& q, double label) {
    return label > enough ? 0.0 : ground_distance(piles, q, goal);
  };
  const std::uint64_t start_key = start.key(), goal_key = goal.key();
  const double start_reach = std::max(enough, connection_reach(piles, start));
  labels[start_key] = {start_reach, start_key, false};
  open.emplace(start_reach, to_goal(start, start_reach), start_key);

  while (!open.empty()) {
    const auto [reach, unused, key] = open.top();
    open.pop();
    Label& label = labels[key];
    // A node's best entry leaves the queue before any worse one, so closed covers stale ones.
    if (label.closed) continue;
    label.closed = true;
    if (enough > 0.0 && reach > enough) {
      // Every configuration within `enough` is labelled and the goal is not among them.
      out.reach = reach;
      return out;
    }
    if (key == goal_key) {
      out.status = PlanStatus::kFound;
      for (std::uint64_t k = key;; k = labels[k].parent) {
        out.path.push_back(Configuration::from_key(k));
        if (k == start_key) break;
      }
      std::reverse(out.path.begin(), out.path.end());
      const WidestReach widest = widest_reach(piles, out.path);
      out.reach = widest.reach;
      out.widest = out.path[widest.index];
      return out;
    }
    if (++out.expanded > max_expansions) {
      out.status = PlanStatus::kGaveUp;
      return out;
    }
    const Configuration q = Configuration::from_key(key);
    for_each_move(field, q, true,
                  [&, reach = reach, key = key](const Configuration& next, MoveKind) {
                    const double r = std::max(reach, connection_reach(piles, next));
                    const std::uint64_t next_key = next.key();
                    auto [it, inserted] = labels.try_emplace(next_key, Label{r, key, false});
                    if (!inserted) {
                      if (it->second.closed || r >= it->second.reach) return;
                      it->second = {r, key, false};
                    }
                    open.emplace(r, to_goal(next, r), next_key);
                  });
  }
  return out;
}

WidestReach widest_reach(const Piles& piles, const std::vector<Configuration>& configurations) {
  WidestReach w;
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const double r = connection_reach(piles, configurations[i]);
    if (i == 0 || r > w.reach) w = {r, i};
  }
  return w;
}

}  // namespace liondance::planner
