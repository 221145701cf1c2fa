#pragma once
// The moves a plan is made of: one leg steps, one dancer jumps (both feet leave and land
// together), or the lion jumps (both dancers, the tail dancer a moment after the head dancer);
// and pivots, where the feet that stay planted turn on their balls before a move that turns
// the lion (docs/planner.md, "Moves").

#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "planner/configuration.h"
#include "planner/field.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::planner {

enum class MoveKind { kStep, kJump, kLionJump, kPivot };

const char* move_kind_name(MoveKind k);  // "step", "jump", "lion_jump", "pivot"
std::optional<MoveKind> move_kind_from_name(const std::string& name);

// One foot in a move. A pivot lists the planted feet that turn: from == to, distance and dz 0.
struct LegMove {
  int leg = 0;
  PileIndex from = 0;
  PileIndex to = 0;
  double distance = 0.0;  // horizontal, plate centre to plate centre
  double dz = 0.0;        // the landing plate's height minus the take-off plate's
};

struct Move {
  MoveKind kind = MoveKind::kStep;
  std::size_t from_configuration = 0;  // the transition configurations[i] -> [i + 1]
  std::vector<LegMove> legs;           // in leg order
  // The lion's heading (d = H - T) from configurations[i] to [i + 1], radians, counter-clockwise
  // positive, in (-pi, pi]. A pivot performs it; the move after it carries the same value.
  double turn = 0.0;
};

// A pivot comes before a step or a dancer's jump that turns the lion by at least this much
// (a lion's jump turns in the air).
inline constexpr double kPivotTurn = 30.0 * std::numbers::pi / 180.0;

// What kind of move from -> to is by which legs change pile: one leg a step, both legs of one
// dancer (and no other) a jump, all four a lion's jump; nullopt for anything else (no leg, three
// legs, one leg of each dancer). Limits are not checked (check_transition does).
std::optional<MoveKind> transition_kind(const Configuration& from, const Configuration& to);

// The lion's heading in q: the angle of H - T from +x, radians.
double heading(const Piles& piles, const Configuration& q);
// heading(to) - heading(from), wrapped to (-pi, pi].
double heading_change(const Piles& piles, const Configuration& from, const Configuration& to);

// The plan's moves in order: per transition a pivot where the heading turns by kPivotTurn or
// more and some foot stays planted, then the move itself. Throws std::invalid_argument for a
// transition that is none of the kinds, and std::out_of_range for a pile index past `piles`.
std::vector<Move> moves_of(const Piles& piles, const std::vector<Configuration>& configurations);

// True when a foot may jump from plate a to plate b (max_jump, max_jump_up, max_jump_down);
// false whenever jumps are off.
bool jump_within_limits(const Pile& a, const Pile& b, const Limits& limits);

// Every legal move out of q (check_transition's rules, swing clearance included): each step,
// and when the field's limits allow jumps and `jumps` is set, each dancer's jump and each
// lion's jump, in a fixed order. Every lion's jump is enumerated (the product of the two
// dancers' landings): fine for small fields and tests; the search generates them lazily.
void for_each_move(const Field& field, const Configuration& q, bool jumps,
                   const std::function<void(const Configuration& next, MoveKind kind)>& visit);

}  // namespace liondance::planner
