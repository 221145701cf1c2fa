#pragma once
// The pile arrangement module: generated pole sets with a legal start and goal, always
// solvable (checked with the planner before they are returned).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/configuration.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::planner {

enum class LayoutKind { kCompetition, kGrid, kQuincunx, kRandom };

const char* layout_name(LayoutKind k);  // "competition", "grid", "quincunx", "random"
std::optional<LayoutKind> layout_from_name(const std::string& name);

// How far apart a competition set's poles stand. kClose: 0.56-0.75 m, a foot to each pole,
// crossable in single steps (the paper's model); kReal: 1.2-1.8 m as at competitions, a
// dancer's two feet on one plate, crossed only with jumps (Limits::max_jump) along a route laid
// within the performers' grip (L7). The other kinds have close spacing only.
enum class LayoutSpacing { kClose, kReal };

const char* spacing_name(LayoutSpacing s);  // "close", "real"
std::optional<LayoutSpacing> spacing_from_name(const std::string& name);

// What a kind generates at a spacing (docs/layouts.md has the geometry): its default and allowed
// counts and the range of its plate heights (poles raised by --tall excepted).
struct LayoutSpec {
  int default_count;
  int min_count;
  int max_count;
  double min_height;
  double max_height;
};
LayoutSpec layout_spec(LayoutKind k, LayoutSpacing spacing = LayoutSpacing::kClose);

struct LayoutOptions {
  LayoutKind kind = LayoutKind::kCompetition;
  int count = 0;           // number of piles; 0 takes the layout's default (competition: 21)
  std::uint64_t seed = 1;  // same seed, same layout, on every machine
  int tall = 0;            // poles on the way raised into obstacles (the paper's Figure 8)
  LayoutSpacing spacing = LayoutSpacing::kClose;  // kReal: competition only
};

struct Layout {
  Piles piles;
  Configuration start;
  Configuration goal;
  std::vector<PileIndex> raised;  // the piles --tall made into obstacles
  int attempt = 0;                // which attempt's field this is (0: the first drawn)
};

// Throws std::invalid_argument for impossible options (a count outside the layout's range, real
// spacing for a kind other than competition, with jumps off or with limits that hold no route
// jump 1.25 m long) and std::runtime_error if no
// solvable layout was found for this seed. The same options and limits give bitwise the same
// layout on every machine.
Layout generate_layout(const LayoutOptions& options, const Limits& limits = {});

}  // namespace liondance::planner
