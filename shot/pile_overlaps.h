#pragma once
// Whether any two pile plates overlap, in time about linear in the number of piles whatever
// their sizes and places (internal to the shot library).

#include <cstddef>
#include <optional>
#include <utility>

#include "planner/pile.h"

namespace liondance::shot::detail {

// The first pile (in file order) whose plate overlaps an earlier one, and the first such
// earlier one: (later, earlier). Plates may touch. Radii must be in [kMinPileRadius,
// kMaxPileRadius] and coordinates finite.
std::optional<std::pair<std::size_t, std::size_t>> first_overlap(const planner::Piles& piles);

// The plate sizes a shot may give: a millimetre to 100 m (the overlap check's levels span them).
inline constexpr double kMinPileRadius = 0.001;
inline constexpr double kMaxPileRadius = 100.0;

}  // namespace liondance::shot::detail
