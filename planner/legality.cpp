#include "planner/legality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/flight.h"
#include "planner/move.h"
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
    case Condition::kGrip:
      return "L7";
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
      return "one move within reach";
    case Condition::kFeet:
      return "dancer's feet";
    case Condition::kSeparation:
      return "dancers' separation";
    case Condition::kUncrossed:
      return "legs not crossed";
    case Condition::kGrip:
      return "grip";
  }
  return "unknown";
}

namespace {

// |v| by sqrt, not hypot: posture_cost and ground_distance run for every node the search makes.
double norm(Vec2 v) {
  return std::sqrt(dot(v, v));
}

const char* dancer_name(int dancer) {
  return dancer == 0 ? "head dancer" : "tail dancer";
}

// Ground positions and heights of q's four plates, and the derived frame H, T, d.
struct Stance {
  Vec2 p[kLegCount];
  double z[kLegCount];
  Vec2 head, tail, facing;
  double separation2, separation, dz;

  Stance(const Piles& piles, const Configuration& q) {
    for (int k = 0; k < kLegCount; ++k) {
      p[k] = piles[q[k]].ground();
      z[k] = piles[q[k]].height;
    }
    frame();
  }
  Stance() = default;

  void frame() {
    head = 0.5 * (p[kHeadLeft] + p[kHeadRight]);
    tail = 0.5 * (p[kTailLeft] + p[kTailRight]);
    separation2 = dot(head - tail, head - tail);
    separation = std::sqrt(separation2);
    facing = separation > 0.0 ? (1.0 / separation) * (head - tail) : Vec2{};
    dz = 0.5 * (z[kHeadLeft] + z[kHeadRight] - z[kTailLeft] - z[kTailRight]);
  }
};

bool shared(const Configuration& q, int dancer) {
  return q[2 * dancer] == q[2 * dancer + 1];
}

std::string grip_detail(const GripReach& grip, double separation, double dz) {
  const std::string where = format_text(" with the head dancer's plates %.3f m ", std::abs(dz)) +
                            (dz >= 0.0 ? "higher" : "lower");
  const double lo = grip.min_separation(dz), hi = grip.max_separation(dz);
  if (!(lo <= hi))
    return format_text("dancers %.3f m apart", separation) + where +
           ": at no separation do the tail dancer's hands hold the belt";
  return format_text("dancers %.3f m apart", separation) + where +
         format_text(": the tail dancer's hands hold the belt from %.3f to %.3f m", lo, hi);
}

// The lion's jump at moment s (airtimes from the head dancer's take-off; planner/flight.h):
// each foot on its straight line over the ground, at its plates' height in proportion plus
// its dancer's rise on the parabola.
Stance in_flight(const Piles& piles, const Configuration& from, const Configuration& to,
                 const LionFlight& flight, double s_time) {
  Stance s;
  for (int k = 0; k < kLegCount; ++k) {
    const double u = k < kTailLeft ? flight.head_phase(s_time) : flight.tail_phase(s_time);
    const Pile& a = piles[from[k]];
    const Pile& b = piles[to[k]];
    s.p[k] = a.ground() + u * (b.ground() - a.ground());
    s.z[k] = a.height + u * (b.height - a.height);
    if (from[k] != to[k]) s.z[k] += flight_bump(flight.airtime, u);
  }
  s.frame();
  return s;
}

// The flight's conditions at one moment, with or without messages.
bool flight_moment(const Stance& s, const Limits& limits, const std::string& when,
                   std::vector<Violation>* out) {
  bool ok = true;
  for (int b : {kTailLeft, kTailRight})
    for (int a : {kHeadLeft, kHeadRight}) {
      const double ahead = dot(s.p[a] - s.p[b], s.facing);
      if (ahead > 0.0) continue;
      ok = false;
      if (out)
        out->push_back({Condition::kTailBehind,
                        when + ": " + leg_name(b) + " foot is not behind " + leg_name(a) +
                            format_text(" (%.3f m ahead of it along the facing)", -ahead)});
    }
  if (s.separation2 > limits.max_separation * limits.max_separation) {
    ok = false;
    if (out)
      out->push_back({Condition::kSeparation,
                      when + format_text(": dancers %.3f m apart (max_separation %.3g)",
                                         s.separation, limits.max_separation)});
  }
  if (limits.grip.enabled() && !limits.grip.holds(s.separation, s.dz)) {
    ok = false;
    if (out)
      out->push_back(
          {Condition::kGrip, when + ": " + grip_detail(limits.grip, s.separation, s.dz)});
  }
  return ok;
}

std::string moment_name(const LionFlight& f, double s) {
  if (s == 1.0 && f.lag > 0.0) return "as the head dancer lands";
  if (s == f.lag && f.lag > 0.0) return "as the tail dancer leaves";
  if (s == 0.5 * f.span()) return "at mid-flight";
  return format_text("%.2f s into the flight", s * f.airtime);
}

bool flight(const Piles& piles, const Limits& limits, const Configuration& from,
            const Configuration& to, std::vector<Violation>* out) {
  // The lag is the lion's jump's: a dancer's jump flies one dancer, its partner standing.
  const bool both = from[kHeadLeft] != to[kHeadLeft] && from[kTailLeft] != to[kTailLeft];
  const LionFlight f = lion_flight(piles, from, to, both ? limits.lion_jump_lag : 0.0);
  bool ok = true;
  for (double s : flight_moments(f)) {
    const Stance at = in_flight(piles, from, to, f, s);
    if (out) {
      std::vector<Violation> here;
      if (!flight_moment(at, limits, moment_name(f, s), &here) && ok) {
        ok = false;
        for (Violation& v : here)
          out->push_back(std::move(v));  // the first failing moment
      }
    } else if (!flight_moment(at, limits, std::string(), nullptr)) {
      return false;
    }
  }
  return ok;
}

void sort_by_condition(std::vector<Violation>& v) {
  std::stable_sort(v.begin(), v.end(), [](const Violation& a, const Violation& b) {
    return int(a.condition) < int(b.condition);
  });
}

}  // namespace

std::vector<Violation> check_configuration(const Piles& piles, const Limits& limits,
                                           const Configuration& q) {
  std::vector<Violation> out;
  for (int a : {kHeadLeft, kHeadRight})
    for (int b : {kTailLeft, kTailRight})
      if (q[a] == q[b])
        out.push_back({Condition::kDistinct, std::string(leg_name(a)) + " and " + leg_name(b) +
                                                 " share pile " + std::to_string(q[a]) +
                                                 " (never feet of both dancers)"});
  for (int dancer = 0; dancer < 2; ++dancer)
    if (shared(q, dancer) && !holds_both_feet(piles[q[2 * dancer]], limits))
      out.push_back({Condition::kDistinct,
                     std::string(dancer_name(dancer)) + "'s feet share pile " +
                         std::to_string(q[2 * dancer]) +
                         format_text(", a plate of radius %.3f m (shared_plate_radius %.3g)",
                                     piles[q[2 * dancer]].radius, limits.shared_plate_radius)});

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
    if (shared(q, dancer)) continue;  // one plate: no spread, no height gap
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
    if (!limits.legs.holds(dancer, spread, gap))
      out.push_back(
          {Condition::kFeet,
           std::string(dancer_name(dancer)) +
               format_text("'s feet differ by %.3f m in height at a %.3f m spread", gap, spread) +
               format_text(": its legs span at most %.3f m there",
                           limits.legs.max_gap(dancer, spread), 0.0) +
               format_text(" (hip to ankle from %.3f m, the knee folded to its range, to %.3f m "
                           "standing)",
                           limits.legs.shortest(dancer), limits.legs.longest(dancer))});
  }

  if (!(s.separation2 >= limits.min_separation * limits.min_separation))
    out.push_back({Condition::kSeparation, format_text("dancers %.3f m apart (min_separation %.3g)",
                                                       s.separation, limits.min_separation)});
  if (s.separation2 > limits.max_separation * limits.max_separation)
    out.push_back({Condition::kSeparation, format_text("dancers %.3f m apart (max_separation %.3g)",
                                                       s.separation, limits.max_separation)});

  for (int dancer = 0; dancer < 2; ++dancer) {
    int l = 2 * dancer, r = l + 1;
    if (shared(q, dancer)) continue;
    if (!(cross(s.facing, s.p[l] - s.p[r]) > 0.0))
      out.push_back({Condition::kUncrossed,
                     std::string(dancer_name(dancer)) + "'s left foot is not left of the right"});
  }

  if (limits.grip.enabled() && !limits.grip.holds(s.separation, s.dz))
    out.push_back({Condition::kGrip, grip_detail(limits.grip, s.separation, s.dz)});

  sort_by_condition(out);
  return out;
}

std::vector<Violation> check_transition(const Piles& piles, const Limits& limits,
                                        const Configuration& from, const Configuration& to) {
  std::vector<Violation> out;
  const std::optional<MoveKind> kind = transition_kind(from, to);
  int moved = 0;
  for (int k = 0; k < kLegCount; ++k)
    moved += from[k] != to[k];
  if (!kind) {
    out.push_back({Condition::kStep,
                   std::to_string(moved) +
                       " legs move in one move (a move is one leg, both feet of one dancer, or "
                       "all four feet)"});
  } else if (*kind != MoveKind::kStep && !limits.jumps()) {
    out.push_back({Condition::kStep, std::string(move_kind_name(*kind)) +
                                         ": jumps are off (max_jump " +
                                         shortest_text(limits.max_jump) + ")"});
  } else {
    const bool step = *kind == MoveKind::kStep;
    const double reach = step ? limits.max_step : limits.max_jump;
    const double up = step ? limits.max_step_up : limits.max_jump_up;
    const double down = step ? limits.max_step_down : limits.max_jump_down;
    const char* verb = step ? "steps" : "jumps";
    const char* name = step ? "step" : "jump";
    for (int leg = 0; leg < kLegCount; ++leg) {
      if (from[leg] == to[leg]) continue;
      const Pile& a = piles[from[leg]];
      const Pile& b = piles[to[leg]];
      const double d = length(b.ground() - a.ground());
      const double dz = b.height - a.height;
      const std::string who = std::string(leg_name(leg)) + " leg ";
      if (d > reach)
        out.push_back({Condition::kStep, who + verb + format_text(" %.3f m", d) + " (max_" + name +
                                             " " + shortest_text(reach) + ")"});
      if (dz > up)
        out.push_back({Condition::kStep, who + format_text("climbs %.3f m", dz) + " (max_" + name +
                                             "_up " + shortest_text(up) + ")"});
      if (-dz > down)
        out.push_back({Condition::kStep, who + format_text("drops %.3f m", -dz) + " (max_" + name +
                                             "_down " + shortest_text(down) + ")"});
    }
    if (*kind == MoveKind::kLionJump || *kind == MoveKind::kJump)
      flight(piles, limits, from, to, &out);
  }
  for (Violation& v : check_configuration(piles, limits, to))
    out.push_back(std::move(v));
  sort_by_condition(out);
  return out;
}

bool flight_is_legal(const Piles& piles, const Limits& limits, const Configuration& from,
                     const Configuration& to) {
  return flight(piles, limits, from, to, nullptr);
}

std::vector<Violation> check_flight(const Piles& piles, const Limits& limits,
                                    const Configuration& from, const Configuration& to) {
  std::vector<Violation> out;
  flight(piles, limits, from, to, &out);
  sort_by_condition(out);
  return out;
}

bool is_legal(const Piles& piles, const Limits& limits, const Configuration& q) {
  if (q[0] == q[2] || q[0] == q[3] || q[1] == q[2] || q[1] == q[3]) return false;
  const Pile& hl = piles[q[kHeadLeft]];
  const Pile& hr = piles[q[kHeadRight]];
  const Pile& tl = piles[q[kTailLeft]];
  const Pile& tr = piles[q[kTailRight]];
  const bool head_shared = q[0] == q[1], tail_shared = q[2] == q[3];
  if ((head_shared && !holds_both_feet(hl, limits)) ||
      (tail_shared && !holds_both_feet(tl, limits)))
    return false;
  // Squared lengths and the unnormalised facing H - T: the same decisions without a sqrt.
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
    if (q[l] == q[l + 1]) continue;
    Vec2 v = p[l] - p[l + 1];
    double spread2 = dot(v, v);
    if (spread2 < min2 || spread2 > max2 || !(cross(facing, v) > 0.0)) return false;
    if (limits.legs.enabled() &&
        !limits.legs.holds(l / 2, std::sqrt(spread2),
                           std::abs(piles[q[l]].height - piles[q[l + 1]].height)))
      return false;
  }
  for (int a : {kHeadLeft, kHeadRight})
    for (int b : {kTailLeft, kTailRight})
      if (!(dot(p[a] - p[b], facing) > 0.0)) return false;
  if (limits.grip.enabled()) {
    const double dz = 0.5 * (hl.height + hr.height - tl.height - tr.height);
    if (!limits.grip.holds(std::sqrt(separation2), dz)) return false;
  }
  return true;
}

double dancers_dz(const Piles& piles, const Configuration& q) {
  return 0.5 * (piles[q[kHeadLeft]].height + piles[q[kHeadRight]].height -
                piles[q[kTailLeft]].height - piles[q[kTailRight]].height);
}

double grip_margin(const Piles& piles, const Limits& limits, const Configuration& q) {
  if (!limits.grip.enabled()) return std::numeric_limits<double>::infinity();
  const Stance s(piles, q);
  return std::min(limits.grip.max_separation(s.dz) - s.separation,
                  s.separation - limits.grip.min_separation(s.dz));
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
    if (!shared(q, dancer))  // both feet on one plate: an easy stance on a pole
      cost += squared_deviation(norm(s.p[l] - s.p[r]), limits.min_spread, easy_spread,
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
  return s.separation + std::max(0.0, -s.dz) + 0.2 * std::max(0.0, s.dz);
}

double ground_distance(const Piles& piles, const Configuration& a, const Configuration& b) {
  double sum = 0.0;
  for (int leg = 0; leg < kLegCount; ++leg)
    sum += norm(piles[b[leg]].ground() - piles[a[leg]].ground());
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
