// liondance performers: what the two dancers can hold, as the planner and the animator see it
// (planner/troupe.h): the grip's reach by height difference, the hip bands, the costume.

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "planner/reach_svg.h"
#include "planner/troupe.h"
#include "shot/shot.h"

namespace liondance::cli {

namespace {

struct PerformersArgs {
  bool json = false;
  std::string svg;
};

nlohmann::ordered_json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

int run_performers(const PerformersArgs& args) {
  const planner::Troupe troupe;
  const planner::GripReach grip(troupe);
  const planner::Limits limits = shot::shot_limits();
  if (!args.svg.empty()) write_file_atomically(args.svg, planner::reach_svg(troupe, limits));

  // The grip's interval every 0.1 m of dz (the text shows every other row), and the legs' span
  // every 0.25 m of spread.
  struct GripRow {
    double dz, lo, hi;
    bool any() const { return lo <= hi; }
  };
  std::vector<GripRow> grip_rows;
  for (int i = -12; i <= 12; ++i)
    grip_rows.push_back({0.1 * i, grip.min_separation(0.1 * i), grip.max_separation(0.1 * i)});
  const planner::LegReach& legs = limits.legs;
  const double deg = 180.0 / M_PI;

  if (args.json) {
    nlohmann::ordered_json j;
    j["head_height"] = troupe.head.height;
    j["tail_height"] = troupe.tail.height;
    j["head_hips"] = {planner::hip_low(troupe, 0), planner::hip_high(troupe, 0)};
    j["tail_hips"] = {planner::hip_low(troupe, 1), planner::hip_high(troupe, 1)};
    j["tail_lean_max_deg"] = troupe.lean_max * deg;
    j["costume_separation"] = costume_separation(troupe);
    j["knee_flexion_max_deg"] = troupe.knee_flexion_max * deg;
    j["ankle_deg"] = {{"dorsiflexion", troupe.ankle_dorsiflexion_max * deg},
                      {"plantarflexion", troupe.ankle_plantarflexion_max * deg},
                      {"inversion", troupe.ankle_inversion_max * deg},
                      {"eversion", troupe.ankle_eversion_max * deg}};
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const GripRow& r : grip_rows)
      rows.push_back({{"dz", r.dz},
                      {"min_separation", r.any() ? finite_or_null(r.lo) : nullptr},
                      {"max_separation", r.any() ? finite_or_null(r.hi) : nullptr}});
    j["grip"] = std::move(rows);
    nlohmann::ordered_json spans = nlohmann::ordered_json::array();
    for (int i = 0; i <= 4; ++i)
      spans.push_back({{"spread", 0.25 * i},
                       {"head_max_gap", finite_or_null(legs.max_gap(0, 0.25 * i))},
                       {"tail_max_gap", finite_or_null(legs.max_gap(1, 0.25 * i))}});
    j["legs"] = std::move(spans);
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << fmt::format(
      "performers: head dancer {:.2f} m (hips {:.2f}-{:.2f} m above its plates), tail dancer "
      "{:.2f} m (hips {:.2f}-{:.2f} m, leaning up to {:.0f} degrees); costume keeps the feet "
      "midpoints within {:.2f} m\n",
      troupe.head.height, planner::hip_low(troupe, 0), planner::hip_high(troupe, 0),
      troupe.tail.height, planner::hip_low(troupe, 1), planner::hip_high(troupe, 1),
      troupe.lean_max * deg, costume_separation(troupe));
  std::cout << "grip (L7): the feet midpoints' distance at which the tail dancer holds the belt\n";
  std::cout << "   dz (m)   separation (m)\n";
  for (std::size_t i = 0; i < grip_rows.size(); i += 2) {
    const GripRow& r = grip_rows[i];
    std::cout << fmt::format("  {:+5.2f}    ", r.dz)
              << (r.any() ? fmt::format("{:.2f} - {:.2f}", std::max(r.lo, 0.0), r.hi)
                          : std::string("cannot hold"))
              << "\n";
  }
  std::cout << fmt::format(
      "legs (L4): knee flexion up to {:.0f} degrees; one dancer's plates may differ in height by\n",
      troupe.knee_flexion_max * deg);
  for (int i = 0; i <= 4; ++i)
    std::cout << fmt::format("  {:.2f} m at a {:.2f} m spread (head dancer {:.2f} m)\n",
                             legs.max_gap(1, 0.25 * i), 0.25 * i, legs.max_gap(0, 0.25 * i));
  if (!args.svg.empty()) std::cout << "picture: " << args.svg << "\n";
  return kExitOk;
}

}  // namespace

Runner add_performers_command(CLI::App& app) {
  auto args = std::make_shared<PerformersArgs>();
  CLI::App* sub = app.add_subcommand(
      "performers", "Show what the two dancers can hold: the grip's reach, hips and costume");
  sub->add_flag("--json", args->json, "Print it as JSON");
  sub->add_option("--svg", args->svg, "Write a picture of the grip's reachable set (SVG)");
  return [args] { return run_performers(*args); };
}

}  // namespace liondance::cli
