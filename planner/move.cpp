#include "planner/move.h"

#include <cmath>
#include <stdexcept>

#include "planner/legality.h"

namespace liondance::planner {

const char* move_kind_name(MoveKind k) {
  switch (k) {
    case MoveKind::kStep:
      return "step";
    case MoveKind::kJump:
      return "jump";
    case MoveKind::kLionJump:
      return "lion_jump";
    case MoveKind::kPivot:
      return "pivot";
  }
  return "unknown";
}

std::optional<MoveKind> move_kind_from_name(const std::string& name) {
  for (MoveKind k : {MoveKind::kStep, MoveKind::kJump, MoveKind::kLionJump, MoveKind::kPivot})
    if (name == move_kind_name(k)) return k;
  return std::nullopt;
}

std::optional<MoveKind> transition_kind(const Configuration& from, const Configuration& to) {
  bool moved[kLegCount];
  int count = 0;
  for (int k = 0; k < kLegCount; ++k)
    count += moved[k] = from[k] != to[k];
  if (count == 1) return MoveKind::kStep;
  if (count == kLegCount) return MoveKind::kLionJump;
  if (count == 2 && moved[kHeadLeft] == moved[kHeadRight]) return MoveKind::kJump;
  return std::nullopt;
}

double heading(const Piles& piles, const Configuration& q) {
  const Vec2 h = 0.5 * (piles[q[kHeadLeft]].ground() + piles[q[kHeadRight]].ground());
  const Vec2 t = 0.5 * (piles[q[kTailLeft]].ground() + piles[q[kTailRight]].ground());
  return std::atan2(h.y - t.y, h.x - t.x);
}

double heading_change(const Piles& piles, const Configuration& from, const Configuration& to) {
  double turn = heading(piles, to) - heading(piles, from);
  while (turn > std::numbers::pi)
    turn -= 2.0 * std::numbers::pi;
  while (turn <= -std::numbers::pi)
    turn += 2.0 * std::numbers::pi;
  return turn;
}

std::vector<Move> moves_of(const Piles& piles, const std::vector<Configuration>& configurations) {
  std::vector<Move> moves;
  for (const Configuration& q : configurations)
    for (int k = 0; k < kLegCount; ++k)
      if (q[k] >= piles.size())
        throw std::out_of_range("pile index " + std::to_string(q[k]) + " out of range (" +
                                std::to_string(piles.size()) + " piles)");
  for (std::size_t i = 0; i + 1 < configurations.size(); ++i) {
    const Configuration& from = configurations[i];
    const Configuration& to = configurations[i + 1];
    const std::optional<MoveKind> kind = transition_kind(from, to);
    if (!kind)
      throw std::invalid_argument("transition " + std::to_string(i) + " " + to_string(from) +
                                  " -> " + to_string(to) +
                                  " is no move: a move is one leg, both feet of one dancer, or "
                                  "all four feet");
    const double turn = heading_change(piles, from, to);
    if (std::abs(turn) >= kPivotTurn && *kind != MoveKind::kLionJump) {
      Move pivot{MoveKind::kPivot, i, {}, turn};
      for (int k = 0; k < kLegCount; ++k)
        if (from[k] == to[k]) pivot.legs.push_back({k, from[k], from[k], 0.0, 0.0});
      moves.push_back(std::move(pivot));
    }
    Move move{*kind, i, {}, turn};
    for (int k = 0; k < kLegCount; ++k)
      if (from[k] != to[k]) {
        const Pile& a = piles[from[k]];
        const Pile& b = piles[to[k]];
        move.legs.push_back(
            {k, from[k], to[k], length(b.ground() - a.ground()), b.height - a.height});
      }
    moves.push_back(std::move(move));
  }
  return moves;
}

bool jump_within_limits(const Pile& a, const Pile& b, const Limits& limits) {
  const double dz = b.height - a.height;
  return limits.jumps() && length(b.ground() - a.ground()) <= limits.max_jump &&
         dz <= limits.max_jump_up && -dz <= limits.max_jump_down;
}

void for_each_move(const Field& field, const Configuration& q, bool jumps,
                   const std::function<void(const Configuration& next, MoveKind kind)>& visit) {
  const Piles& piles = field.piles();
  const Limits& limits = field.limits();
  for (int leg = 0; leg < kLegCount; ++leg)
    for (PileIndex to : field.steps_from(q[leg])) {
      Configuration next = q;
      next[leg] = to;
      if (is_legal(piles, limits, next)) visit(next, MoveKind::kStep);
    }
  if (!jumps || !limits.jumps()) return;
  std::vector<Landing> landings[2];
  for (int dancer = 0; dancer < 2; ++dancer) {
    const int l = 2 * dancer, r = l + 1;
    field.landings(q[l], q[r], landings[dancer]);
    for (const Landing& at : landings[dancer]) {
      Configuration next = q;
      next[l] = at.left;
      next[r] = at.right;
      if (is_legal(piles, limits, next) && flight_is_legal(piles, limits, q, next))
        visit(next, MoveKind::kJump);
    }
  }
  // The dancers' separation first: it rejects most pairs without touching the legality test.
  const double min2 = limits.min_separation * limits.min_separation;
  const double max2 = limits.max_separation * limits.max_separation;
  std::vector<Vec2> tail_centres;
  for (const Landing& tail : landings[1])
    tail_centres.push_back(0.5 * (piles[tail.left].ground() + piles[tail.right].ground()));
  for (const Landing& head : landings[0]) {
    const Vec2 centre = 0.5 * (piles[head.left].ground() + piles[head.right].ground());
    for (std::size_t j = 0; j < landings[1].size(); ++j) {
      const Vec2 v = centre - tail_centres[j];
      const double sep2 = dot(v, v);
      if (!(sep2 >= min2) || sep2 > max2) continue;
      const Landing& tail = landings[1][j];
      const Configuration next{{head.left, head.right, tail.left, tail.right}};
      if (is_legal(piles, limits, next) && flight_is_legal(piles, limits, q, next))
        visit(next, MoveKind::kLionJump);
    }
  }
}

}  // namespace liondance::planner
