// The pile arrangement module: generated pole sets, each with a legal start and goal, checked
// solvable with the planner before it is returned. The geometry of every kind, the start and
// goal, the checks and --tall are in docs/layouts.md; the kinds' drafts are in
// planner/layout_competition.cpp and planner/layout_fields.cpp.

#include "planner/layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "planner/connection_bound.h"
#include "planner/layout_draft.h"
#include "planner/legality.h"
#include "planner/search.h"
#include "planner/text.h"

namespace liondance::planner {

const char* layout_name(LayoutKind k) {
  switch (k) {
    case LayoutKind::kCompetition:
      return "competition";
    case LayoutKind::kGrid:
      return "grid";
    case LayoutKind::kQuincunx:
      return "quincunx";
    case LayoutKind::kRandom:
      return "random";
  }
  return "unknown";
}

std::optional<LayoutKind> layout_from_name(const std::string& name) {
  for (LayoutKind k :
       {LayoutKind::kCompetition, LayoutKind::kGrid, LayoutKind::kQuincunx, LayoutKind::kRandom})
    if (name == layout_name(k)) return k;
  return std::nullopt;
}

const char* spacing_name(LayoutSpacing s) {
  return s == LayoutSpacing::kReal ? "real" : "close";
}

std::optional<LayoutSpacing> spacing_from_name(const std::string& name) {
  for (LayoutSpacing s : {LayoutSpacing::kClose, LayoutSpacing::kReal})
    if (name == spacing_name(s)) return s;
  return std::nullopt;
}

LayoutSpec layout_spec(LayoutKind k, LayoutSpacing spacing) {
  switch (k) {
    case LayoutKind::kCompetition:
      return spacing == LayoutSpacing::kReal ? LayoutSpec{21, 12, 400, 0.8, 3.0}
                                             : LayoutSpec{21, 12, 400, 1.2, 2.5};
    case LayoutKind::kGrid:
      return {24, 12, int(kMaxPiles), 0.8, 2.0};
    case LayoutKind::kQuincunx:
      return {23, 12, int(kMaxPiles), 0.8, 2.0};
    case LayoutKind::kRandom:
      return {60, 12, int(kMaxPiles), 0.6, 2.0};
  }
  throw std::invalid_argument("layout: unknown kind");
}

namespace {

using namespace layout_detail;

// Close sets: plates at least 0.10 m apart. Real sets: poles as far apart as at competitions.
constexpr double kMinCentreDistance = 0.48;
constexpr double kRealMinCentreDistance = 1.2;
constexpr double kRealMaxNearest = 1.8;
constexpr int kAttempts = 16;
constexpr std::size_t kMaxExpansions = 2'000'000;
constexpr double kTallCap = 3.5;
constexpr double kTallMargin = 0.4;
// A field's --tall pass gives up after this many raises that left it unsolvable: on a big field
// each costs a search that proves there is no path.
constexpr int kRaiseFailures = 8;
// Start and goal: connection_cost up to this is left to the natural-stance terms (reach(q) up to
// 1.5 m). Scoring all of it moved most layouts' stances, and the paper's-cost plans from them
// brought the animator joint-limit and body-contact faults it has no answer for yet.
constexpr double kStanceReachFree = 4.0;
// Crossable connected: some legal path from start to goal keeps connection_reach within this
// (connection_cost 4), the reach at which the tail dancer's hands still find the head
// dancer's waist standing (anim.md, Status). A field that forces more makes the dancers let go.
constexpr double kConnectedReach = 1.5;

std::uint64_t attempt_seed(LayoutKind kind, LayoutSpacing spacing, std::uint64_t seed,
                           int attempt) {
  std::uint64_t s = seed ^ (std::uint64_t(int(kind) + 1) << 56) ^
                    (spacing == LayoutSpacing::kReal ? std::uint64_t(1) << 48 : 0);
  std::uint64_t a = splitmix64(s);
  s = a ^ std::uint64_t(attempt) * 0xd1b54a32d192ed03ull;
  return splitmix64(s);
}

// Checks and stances ------------------------------------------------------------------------

bool plates_apart(const Piles& piles) {
  bool apart = true;
  for_each_pair_within(piles, 1.0, [&](std::size_t i, std::size_t j, double d) {
    apart = apart && d >= std::max(kMinCentreDistance, piles[i].radius + piles[j].radius + 0.10);
  });
  return apart;
}

// Real spacing: no two poles closer than 1.2 m, and each one's nearest neighbour within 1.8 m.
bool real_spacing(const Piles& piles) {
  std::vector<double> nearest(piles.size(), std::numeric_limits<double>::infinity());
  for_each_pair_within(piles, kRealMaxNearest, [&](std::size_t i, std::size_t j, double d) {
    nearest[i] = std::min(nearest[i], d);
    nearest[j] = std::min(nearest[j], d);
  });
  return std::all_of(nearest.begin(), nearest.end(),
                     [](double d) { return d >= kRealMinCentreDistance && d <= kRealMaxNearest; });
}

// `shared`: a dancer may stand with both feet on one plate (real spacing: its only way to
// stand). Close sets keep each foot on a pole of its own, as they always have.
std::optional<Configuration> pick_stance(const Piles& piles, const Limits& limits, Vec2 anchor,
                                         Vec2 dir, const std::vector<PileIndex>& exclude,
                                         bool shared) {
  // The 14 piles nearest the anchor (ties by index), minus the excluded ones.
  std::vector<PileIndex> near;
  for (PileIndex i = 0; i < piles.size(); ++i)
    if (std::find(exclude.begin(), exclude.end(), i) == exclude.end()) near.push_back(i);
  auto dist2 = [&](PileIndex i) {
    Vec2 v = piles[i].ground() - anchor;
    return dot(v, v);
  };
  std::stable_sort(near.begin(), near.end(),
                   [&](PileIndex a, PileIndex b) { return dist2(a) < dist2(b); });
  if (near.size() > 14) near.resize(14);

  // How far a dancer's feet line is from square across the facing (0 on one plate).
  auto askew = [&](PileIndex l, PileIndex r, Vec2 facing) {
    return l == r ? 0.0 : std::abs(dot(unit(piles[l].ground() - piles[r].ground()), facing));
  };
  std::optional<Configuration> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (PileIndex a : near)
    for (PileIndex b : near)
      for (PileIndex c : near)
        for (PileIndex e : near) {
          Configuration q{{a, b, c, e}};
          if ((!shared && (a == b || c == e)) || !is_legal(piles, limits, q)) continue;
          Vec2 head = 0.5 * (piles[a].ground() + piles[b].ground());
          Vec2 tail = 0.5 * (piles[c].ground() + piles[e].ground());
          Vec2 centre = 0.5 * (head + tail) - anchor;
          Vec2 facing = unit(head - tail);
          // Natural stances: facing along the lane, each dancer's feet side by side across it,
          // the dancers within reach of each other. A real set's two end poles stand in line
          // for the lion whatever their gap (which the reach term would count against them:
          // every gap there is beyond the soft reach; the grip, when on, is L7's).
          const double reach =
              shared ? 0.0 : std::max(0.0, connection_cost(piles, q) - kStanceReachFree);
          double score = posture_cost(piles, limits, q) + reach + 4.0 * (1.0 - dot(facing, dir)) +
                         askew(a, b, facing) + askew(c, e, facing) + std::sqrt(dot(centre, centre));
          if (score < best_score) {
            best_score = score;
            best = q;
          }
        }
  return best;
}

SearchOptions check_options() {
  SearchOptions o;
  o.max_expansions = kMaxExpansions;
  return o;
}

// Solvable, and crossable without the dancers letting go: a plan exists and, with `connected`,
// some path keeps the tail dancer's reach of the head dancer's waist within kConnectedReach.
// That bound is searched in single steps (a path of steps is one with jumps allowed too, and
// the steps' search stays cheap on big fields); a real set, whose poles no step joins, asks for
// the plan alone, and so does a field checked with the grip (L7), which holds the dancers
// together on every legal path. The plan, else nothing with the reason in `why`.
std::optional<Plan> solve(const Piles& piles, const Limits& limits, const Configuration& start,
                          const Configuration& goal, bool connected, std::string* why = nullptr) {
  Planner planner(piles, limits);
  Plan plan = planner.plan(start, goal, check_options());
  if (plan.status != PlanStatus::kFound) {
    if (why) *why = "no plan from start to goal (" + std::string(status_name(plan.status)) + ")";
    return std::nullopt;
  }
  if (!connected || limits.grip.enabled()) return plan;
  Limits steps = limits;
  steps.max_jump = 0.0;
  const ConnectionBound bound =
      connection_bound(Field(piles, steps), start, goal, kMaxExpansions, kConnectedReach);
  if (bound.status == PlanStatus::kFound) return plan;
  if (why)
    *why = bound.status == PlanStatus::kNoPath
               ? "every path of steps makes the tail dancer reach more than " +
                     format_text("%.2f m", kConnectedReach) +
                     " for the head dancer's waist (at least " +
                     format_text("%.3f m", bound.reach) + ")"
               : "the connection bound gave up";
  return std::nullopt;
}

// The --tall pass (docs/layouts.md, --tall): candidates from the current plan, nearest its
// middle first, each raised so that no foot can climb or jump onto it, raised poles further
// apart than that reach; as many as are still wanted are raised together and the field is
// checked once, half as many after a failure, a single pole given up after its own failure.
void raise_tall(Layout& layout, const Limits& limits, Plan plan, int tall, bool connected) {
  const Piles base = layout.piles;
  const std::size_t n = base.size();
  const double reach =
      limits.jumps() ? std::max(limits.max_step, limits.max_jump) : limits.max_step;
  const double climb =
      limits.jumps() ? std::max(limits.max_step_up, limits.max_jump_up) : limits.max_step_up;
  // Tallest neighbour within reach, on the base heights so that raised poles do not push each
  // other up.
  std::vector<double> top(n, 0.0);
  for_each_pair_within(base, reach, [&](std::size_t i, std::size_t j, double) {
    top[i] = std::max(top[i], base[j].height);
    top[j] = std::max(top[j], base[i].height);
  });
  auto raised_height = [&](PileIndex p) {
    return std::min(kTallCap, top[p] + climb + kTallMargin);
  };

  std::vector<bool> tried(n, false);
  for (int k = 0; k < kLegCount; ++k)
    tried[layout.start[k]] = tried[layout.goal[k]] = true;
  for (PileIndex p = 0; p < n; ++p) {
    const double h = raised_height(p);
    if (!(h > top[p] + climb + 0.05) || !(h > base[p].height)) tried[p] = true;
  }
  auto apart = [&](PileIndex p, const std::vector<PileIndex>& others) {
    for (PileIndex o : others)
      if (length(base[o].ground() - base[p].ground()) <= limits.max_step) return false;
    return true;
  };

  int failures = 0;
  std::size_t batch = std::size_t(tall);
  while (int(layout.raised.size()) < tall && failures < kRaiseFailures) {
    // Candidates: piles the current plan steps on, nearest the plan's middle first.
    const int steps = int(plan.configurations.size());
    std::vector<std::pair<int, PileIndex>> candidates;  // (distance from the middle, pile)
    std::vector<bool> listed(n, false);
    for (int i = 0; i < steps; ++i)
      for (int k = 0; k < kLegCount; ++k) {
        PileIndex p = plan.configurations[i][k];
        if (tried[p] || listed[p]) continue;
        listed[p] = true;
        candidates.push_back({std::abs(2 * i - steps), p});
      }
    std::stable_sort(candidates.begin(), candidates.end());
    const std::size_t want = std::min(batch, std::size_t(tall) - layout.raised.size());
    std::vector<PileIndex> picked;
    for (auto [unused, p] : candidates) {
      if (picked.size() == want) break;
      if (apart(p, layout.raised) && apart(p, picked)) picked.push_back(p);
    }
    if (picked.empty()) break;

    for (PileIndex p : picked)
      layout.piles[p].height = raised_height(p);
    std::optional<Plan> next = solve(layout.piles, limits, layout.start, layout.goal, connected);
    if (next) {
      layout.raised.insert(layout.raised.end(), picked.begin(), picked.end());
      plan = *std::move(next);
      continue;
    }
    for (PileIndex p : picked)
      layout.piles[p].height = base[p].height;
    ++failures;
    if (picked.size() == 1)
      tried[picked[0]] = true;
    else
      batch = (picked.size() + 1) / 2;
  }
}

Draft draft(LayoutKind kind, LayoutSpacing spacing, int n, Rng& rng, const Limits& limits) {
  switch (kind) {
    case LayoutKind::kCompetition:
      return spacing == LayoutSpacing::kReal ? competition_real(n, rng, limits)
                                             : competition_close(n, rng);
    case LayoutKind::kGrid:
      return grid(n, rng);
    case LayoutKind::kQuincunx:
      return quincunx(n, rng);
    case LayoutKind::kRandom:
      return random_field(n, rng);
  }
  return {};
}

}  // namespace

Layout generate_layout(const LayoutOptions& options, const Limits& limits) {
  const LayoutKind kind = options.kind;
  const bool real = options.spacing == LayoutSpacing::kReal;
  if (real && kind != LayoutKind::kCompetition)
    throw std::invalid_argument(std::string("layout ") + layout_name(kind) +
                                ": real spacing is for competition sets only");
  if (real && !limits.jumps())
    throw std::invalid_argument(
        "layout competition: real spacing needs jumps (max_jump > 0): no step reaches the next "
        "pole");
  if (real)
    if (const std::string why_not = real_route_refusal(limits); !why_not.empty())
      throw std::invalid_argument("layout competition: " + why_not);
  const LayoutSpec spec = layout_spec(kind, options.spacing);
  const int n = options.count == 0 ? spec.default_count : options.count;
  if (n < spec.min_count || n > spec.max_count)
    throw std::invalid_argument(
        std::string("layout ") + layout_name(kind) + ": count " + std::to_string(n) +
        " is outside " + std::to_string(spec.min_count) + ".." + std::to_string(spec.max_count));
  if (options.tall < 0)
    throw std::invalid_argument("layout: tall must be >= 0, got " + std::to_string(options.tall));

  std::string why = "no attempt produced a field";
  std::optional<Layout> best_tall;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Rng rng(attempt_seed(kind, options.spacing, options.seed, attempt));
    Draft d = draft(kind, options.spacing, n, rng, limits);
    if (int(d.piles.size()) != n) {
      why = "the attempt drew no field of " + std::to_string(n) + " poles";
      continue;
    }
    if (!plates_apart(d.piles)) {
      why = "the generated field had overlapping plates";
      continue;
    }
    if (real && !real_spacing(d.piles)) {
      why = "the generated field's poles were not 1.2-1.8 m from their nearest neighbours";
      continue;
    }
    // A designed route's own stances where the limits allow them, else the best near the ends.
    auto designed = [&](const std::optional<Configuration>& q) {
      return q && is_legal(d.piles, limits, *q) ? q : std::nullopt;
    };
    auto start = designed(d.start);
    if (!start) start = pick_stance(d.piles, limits, d.start_anchor, d.start_dir, {}, real);
    if (!start) {
      why = "no legal start stance near the start end";
      continue;
    }
    std::vector<PileIndex> used(start->legs.begin(), start->legs.end());
    auto goal = designed(d.goal);
    if (goal && std::any_of(goal->legs.begin(), goal->legs.end(), [&](PileIndex p) {
          return std::find(used.begin(), used.end(), p) != used.end();
        }))
      goal.reset();
    if (!goal) goal = pick_stance(d.piles, limits, d.goal_anchor, d.goal_dir, used, real);
    if (!goal) {
      why = "no legal goal stance near the goal end";
      continue;
    }
    std::optional<Plan> plan = solve(d.piles, limits, *start, *goal, !real, &why);
    if (!plan) continue;
    Layout layout{std::move(d.piles), *start, *goal, {}, attempt};
    if (options.tall == 0) return layout;
    // A narrow lane may have no pole that can be raised without cutting it: try the next
    // attempt's field, keeping the one with the most raised poles.
    raise_tall(layout, limits, *std::move(plan), options.tall, !real);
    if (int(layout.raised.size()) == options.tall) return layout;
    if (!best_tall || layout.raised.size() > best_tall->raised.size())
      best_tall = std::move(layout);
  }
  if (best_tall) return *std::move(best_tall);
  throw std::runtime_error(std::string("layout ") + layout_name(kind) + " seed " +
                           std::to_string(options.seed) + ": no solvable layout in " +
                           std::to_string(kAttempts) + " attempts; last: " + why);
}

}  // namespace liondance::planner
