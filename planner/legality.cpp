#include "planner/legality.h"

#include <algorithm>
#include <cmath>

#include "planner/text.h"

namespace liondance::planner {

const char* condition_id(Condition c) {
  switch (c) {
    case Condition::kDistinct:
      return "L1";
    case Condition::kTailBehind:
      return "L2";
    case Condition::kStep:
      return "L3";
    case Condition::kFeet:
      return "L4";
    case Condition::kSeparation:
      return "L5";
    case Condition::kUncrossed:
      return "L6";
  }
  return "L?";
}

const char* condition_name(Condition c) {
  switch (c) {
    case Condition::kDistinct:
      return "distinct piles";
    case Condition::kTailBehind:
      return "tail behind head";
    case Condition::kStep:
      return "one step within reach";
    case Condition::kFeet:
      return "dancer's feet";
    case Condition::kSeparation:
      return "dancers' separation";
    case Condition::kUncrossed:
      return "legs not crossed";
  }
  return "unknown";
}

namespace {

const char* dancer_name(int dancer) {
  return dancer == 0 ? "head dancer" : "tail dancer";
}

// Ground positions and heights of q's four plates, and the derived frame H, T, d.
struct Stance {
  Vec2 p[kLegCount];
  double z[kLegCount];
  Vec2 head, tail, facing;
  double separation2, separation;

  Stance(const Piles& piles, const Configuration& q) {
    for (int k = 0; k < kLegCount; ++k) {
      p[k] = piles[q[k]].ground();
      z[k] = piles[q[k]].height;
    }
    head = 0.5 * (p[kHeadLeft] + p[kHeadRight]);
    tail = 0.5 * (p[kTailLeft] + p[kTailRight]);
    separation2 = dot(head - tail, head - tail);
    separation = std::sqrt(separation2);
    facing = separation > 0.0 ? (1.0 / separation) * (head - tail) : Vec2{};
  }
};

bool distinct(const Configuration& q) {
  return q[0] != q[1] && q[0] != q[2] && q[0] != q[3] && q[1] != q[2] && q[1] != q[3] &&
         q[2] != q[3];
}

}  // namespace

std::vector<Violation> check_configuration(const Piles& piles, const Limits& limits,
                                           const Configuration& q) {
  std::vector<Violation> out;
  if (!distinct(q)) out.push_back({Condition::kDistinct, "two legs share a pile " + to_string(q)});

  const Stance s(piles, q);
  for (int b : {kTailLeft, kTailRight}) {
    for (int a : {kHeadLeft, kHeadRight}) {
      double ahead = dot(s.p[a] - s.p[b], s.facing);
      if (!(ahead > 0.0)) {
        out.push_back({Condition::kTailBehind,
                       std::string(leg_name(b)) + " foot is not behind " + leg_name(a) +
                           format_text(" (%.3f m ahead of it along the facing)", -ahead)});
      }
    }
  }

  for (int dancer = 0; dancer < 2; ++dancer) {
    int l = 2 * dancer, r = l + 1;
    Vec2 v = s.p[l] - s.p[r];
    double spread2 = dot(v, v), spread = std::sqrt(spread2);
    if (spread2 < limits.min_spread * limits.min_spread)
      out.push_back({Condition::kFeet, std::string(dancer_name(dancer)) +
                                           format_text("'s feet %.3f m apart (min_spread %.3g)",
                                                       spread, limits.min_spread)});
    if (spread2 > limits.max_spread * limits.max_spread)
      out.push_back({Condition::kFeet, std::string(dancer_name(dancer)) +
                                           format_text("'s feet %.3f m apart (max_spread %.3g)",
                                                       spread, limits.max_spread)});
    double gap = std::abs(s.z[l] - s.z[r]);
    if (gap > limits.max_height_gap)
      out.push_back({Condition::kFeet,
                     std::string(dancer_name(dancer)) +
                         format_text("'s feet differ by %.3f m in height (max_height_gap %.3g)",
                                     gap, limits.max_height_gap)});
  }

  if (!(s.separation2 >= limits.min_separation * limits.min_separation))
    out.push_back({Condition::kSeparation, format_text("dancers %.3f m apart (min_separation %.3g)",
                                                       s.separation, limits.min_separation)});
  if (s.separation2 > limits.max_separation * limits.max_separation)
    out.push_back({Condition::kSeparation, format_text("dancers %.3f m apart (max_separation %.3g)",
                                                       s.separation, limits.max_separation)});

  for (int dancer = 0; dancer < 2; ++dancer) {
    int l = 2 * dancer, r = l + 1;
    if (!(cross(s.facing, s.p[l] - s.p[r]) > 0.0))
      out.push_back({Condition::kUncrossed,
                     std::string(dancer_name(dancer)) + "'s left foot is not left of the right"});
  }

  std::stable_sort(out.begin(), out.end(), [](const Violation& a, const Violation& b) {
    return int(a.condition) < int(b.condition);
  });
  return out;
}

std::vector<Violation> check_transition(const Piles& piles, const Limits& limits,
                                        const Configuration& from, const Configuration& to) {
  std::vector<Violation> out;
  int moved = 0, leg = -1;
  for (int k = 0; k < kLegCount; ++k) {
    if (from[k] != to[k]) {
      ++moved;
      leg = k;
    }
  }
  if (moved != 1) {
    out.push_back({Condition::kStep, std::to_string(moved) + " legs move in one step (exactly 1)"});
  } else {
    const Pile& a = piles[from[leg]];
    const Pile& b = piles[to[leg]];
    double reach = length(b.ground() - a.ground());
    double dz = b.height - a.height;
    std::string who = std::string(leg_name(leg)) + " leg ";
    if (reach > limits.max_step)
      out.push_back({Condition::kStep,
                     who + format_text("steps %.3f m (max_step %.3g)", reach, limits.max_step)});
    if (dz > limits.max_step_up)
      out.push_back({Condition::kStep, who + format_text("climbs %.3f m (max_step_up %.3g)", dz,
                                                         limits.max_step_up)});
    if (-dz > limits.max_step_down)
      out.push_back({Condition::kStep, who + format_text("drops %.3f m (max_step_down %.3g)", -dz,
                                                         limits.max_step_down)});
  }
  for (Violation& v : check_configuration(piles, limits, to))
    out.push_back(std::move(v));
  std::stable_sort(out.begin(), out.end(), [](const Violation& a, const Violation& b) {
    return int(a.condition) < int(b.condition);
  });
  return out;
}

bool is_legal(const Piles& piles, const Limits& limits, const Configuration& q) {
  if (!distinct(q)) return false;
  // Squared lengths and the unnormalised facing H - T: the same decisions without a sqrt.
  const Pile& hl = piles[q[kHeadLeft]];
  const Pile& hr = piles[q[kHeadRight]];
  const Pile& tl = piles[q[kTailLeft]];
  const Pile& tr = piles[q[kTailRight]];
  const Vec2 p[kLegCount] = {hl.ground(), hr.ground(), tl.ground(), tr.ground()};
  const Vec2 facing = 0.5 * (p[0] + p[1]) - 0.5 * (p[2] + p[3]);
  const double separation2 = dot(facing, facing);
  if (!(separation2 >= limits.min_separation * limits.min_separation) ||
      separation2 > limits.max_separation * limits.max_separation)
    return false;
  if (std::abs(hl.height - hr.height) > limits.max_height_gap ||
      std::abs(tl.height - tr.height) > limits.max_height_gap)
    return false;
  const double min2 = limits.min_spread * limits.min_spread;
  const double max2 = limits.max_spread * limits.max_spread;
  for (int l : {kHeadLeft, kTailLeft}) {
    Vec2 v = p[l] - p[l + 1];
    double spread2 = dot(v, v);
    if (spread2 < min2 || spread2 > max2 || !(cross(facing, v) > 0.0)) return false;
  }
  for (int a : {kHeadLeft, kHeadRight})
    for (int b : {kTailLeft, kTailRight})
      if (!(dot(p[a] - p[b], facing) > 0.0)) return false;
  return true;
}

double posture_cost(const Piles& piles, const Limits& limits, const Configuration& q) {
  const Stance s(piles, q);
  // A comfortable spread sits a third of the way into the allowed range (about shoulder width
  // with the defaults); the comfortable separation in the middle of its range.
  auto squared_deviation = [](double value, double lo, double easy, double hi) {
    double t = value < easy ? (easy - value) / std::max(easy - lo, 1e-9)
                            : (value - easy) / std::max(hi - easy, 1e-9);
    t = std::min(t, 1.0);
    return t * t;
  };
  const double easy_spread = limits.min_spread + (limits.max_spread - limits.min_spread) / 3.0;
  const double easy_separation = 0.5 * (limits.min_separation + limits.max_separation);
  double cost = 0.0;
  for (int dancer = 0; dancer < 2; ++dancer) {
    int l = 2 * dancer, r = l + 1;
    cost += squared_deviation(length(s.p[l] - s.p[r]), limits.min_spread, easy_spread,
                              limits.max_spread);
    double gap = std::min(std::abs(s.z[l] - s.z[r]) / std::max(limits.max_height_gap, 1e-9), 1.0);
    cost += 0.5 * gap * gap;
  }
  cost += squared_deviation(s.separation, limits.min_separation, easy_separation,
                            limits.max_separation);
  return cost;
}

double connection_reach(const Piles& piles, const Configuration& q) {
  const Stance s(piles, q);
  const double dz = 0.5 * (s.z[kHeadLeft] + s.z[kHeadRight] - s.z[kTailLeft] - s.z[kTailRight]);
  return s.separation + std::max(0.0, -dz) + 0.2 * std::max(0.0, dz);
}

double ground_distance(const Piles& piles, const Configuration& a, const Configuration& b) {
  double sum = 0.0;
  for (int leg = 0; leg < kLegCount; ++leg)
    sum += length(piles[b[leg]].ground() - piles[a[leg]].ground());
  return sum;
}

double connection_cost(const Piles& piles, const Configuration& q) {
  const double over = std::max(0.0, connection_reach(piles, q) - 0.9) / 0.3;
  return over * over;
}

std::string describe(const std::vector<Violation>& violations) {
  std::string out;
  for (const Violation& v : violations) {
    if (!out.empty()) out += "; ";
    out += std::string(condition_id(v.condition)) + " (" + condition_name(v.condition) +
           "): " + v.detail;
  }
  return out;
}

}  // namespace liondance::planner
