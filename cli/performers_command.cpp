// liondance performers: what the two dancers can hold, as the planner and the animator see it
// (planner/troupe.h): the grip's reach by height difference, the hip bands, the costume.

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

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

  if (args.json) {
    nlohmann::ordered_json j;
    j["head_height"] = troupe.head.height;
    j["tail_height"] = troupe.tail.height;
    j["head_hips"] = {planner::hip_low(troupe, 0), planner::hip_high(troupe, 0)};
    j["tail_hips"] = {planner::hip_low(troupe, 1), planner::hip_high(troupe, 1)};
    j["tail_lean_max_deg"] = troupe.lean_max * 180.0 / M_PI;
    j["costume_separation"] = costume_separation(troupe);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int i = -12; i <= 12; ++i) {
      const double dz = 0.1 * i;
      const double lo = grip.min_separation(dz), hi = grip.max_separation(dz);
      const bool any = lo <= hi;
      rows.push_back({{"dz", dz},
                      {"min_separation", any ? finite_or_null(lo) : nullptr},
                      {"max_separation", any ? finite_or_null(hi) : nullptr}});
    }
    j["grip"] = std::move(rows);
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << fmt::format(
      "performers: head dancer {:.2f} m (hips {:.2f}-{:.2f} m above its plates), tail dancer "
      "{:.2f} m (hips {:.2f}-{:.2f} m, leaning up to {:.0f} degrees); costume keeps the feet "
      "midpoints within {:.2f} m\n",
      troupe.head.height, planner::hip_low(troupe, 0), planner::hip_high(troupe, 0),
      troupe.tail.height, planner::hip_low(troupe, 1), planner::hip_high(troupe, 1),
      troupe.lean_max * 180.0 / M_PI, costume_separation(troupe));
  std::cout << "grip (L7): the feet midpoints' distance at which the tail dancer holds the belt\n";
  std::cout << "   dz (m)   separation (m)\n";
  for (int i = -12; i <= 12; i += 2) {
    const double dz = 0.1 * i;
    const double lo = grip.min_separation(dz), hi = grip.max_separation(dz);
    std::cout << fmt::format("  {:+5.2f}    ", dz)
              << (lo <= hi ? fmt::format("{:.2f} - {:.2f}", std::max(lo, 0.0), hi)
                           : std::string("cannot hold"))
              << "\n";
  }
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
