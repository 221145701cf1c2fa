// liondance plan SHOT.json: plans the lion's footsteps from the shot's start to its goal.

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/number_arg.h"
#include "core/atomic_file.h"
#include "pipeline/planning.h"
#include "planner/move.h"
#include "planner/plan_svg.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::cli {

namespace {

using ordered_json = nlohmann::ordered_json;

struct PlanArgs {
  std::string shot;
  bool json = false;
  std::string output;
  std::string svg;
  std::string algorithm;
  double weight = 0.0;
  std::string max_expansions;
  CLI::Option* algorithm_option = nullptr;
  CLI::Option* weight_option = nullptr;
  CLI::Option* max_expansions_option = nullptr;
};

ordered_json configuration_json(const planner::Configuration& q) {
  return ordered_json::array({q[0], q[1], q[2], q[3]});
}

ordered_json moves_json(const std::vector<planner::Move>& moves) {
  ordered_json out = ordered_json::array();
  for (const planner::Move& m : moves) {
    ordered_json legs = ordered_json::array();
    for (const planner::LegMove& l : m.legs) {
      ordered_json leg = {{"leg", l.leg + 1}, {"from", l.from}, {"to", l.to}};
      if (m.kind != planner::MoveKind::kPivot) {
        leg["distance"] = std::round(l.distance * 1e3) / 1e3;
        leg["dz"] = std::round(l.dz * 1e3) / 1e3;
      }
      legs.push_back(std::move(leg));
    }
    out.push_back({{"kind", planner::move_kind_name(m.kind)},
                   {"configuration", m.from_configuration},
                   {"turn_degrees", std::round(m.turn * 1800.0 / M_PI) / 10.0},
                   {"legs", std::move(legs)}});
  }
  return out;
}

double rounded(double x) {
  return std::round(x * 1e3) / 1e3;
}

// The high stand after the last configuration, as one more move: the head dancer's feet from
// their plates onto the tail dancer's thighs.
ordered_json high_stand_json(const planner::HighStandPose& pose, const planner::Configuration& goal,
                             std::size_t configuration) {
  ordered_json legs = ordered_json::array();
  for (int side = 0; side < 2; ++side) {
    const planner::Point3& s = pose.head_sole[side];
    legs.push_back({{"leg", side + 1},
                    {"from", goal[side]},
                    {"onto", side == 0 ? "tail dancer's left thigh" : "tail dancer's right thigh"},
                    {"distance", rounded(pose.jump[side])},
                    {"dz", rounded(pose.climb[side])},
                    {"sole", {rounded(s.x), rounded(s.y), rounded(s.z)}}});
  }
  return {{"kind", "high_stand"},
          {"configuration", configuration},
          {"tail_hip_height", rounded(pose.tail_hip_height)},
          {"head_hip_height", rounded(pose.head_hip_height)},
          {"legs", std::move(legs)}};
}

// "14 steps, 3 jumps, 2 lion jumps, 1 pivot": the pivots come on top of the transitions.
std::string moves_summary(const std::vector<planner::Move>& moves) {
  int count[4] = {};
  for (const planner::Move& m : moves)
    ++count[int(m.kind)];
  static const char* const kNames[4][2] = {
      {"step", "steps"}, {"jump", "jumps"}, {"lion jump", "lion jumps"}, {"pivot", "pivots"}};
  std::string out;
  for (int k = 0; k < 4; ++k)
    if (count[k])
      out += fmt::format("{}{} {}", out.empty() ? "" : ", ", count[k], kNames[k][count[k] != 1]);
  return out;
}

ordered_json plan_json(const pipeline::ShotPlan& shot_plan, const std::string& shot_file) {
  const planner::Plan& plan = shot_plan.plan;
  ordered_json j;
  j["status"] = planner::status_name(plan.status);
  j["algorithm"] = planner::algorithm_name(plan.algorithm);
  if (plan.status == planner::PlanStatus::kFound) {
    ordered_json configurations = ordered_json::array();
    for (const planner::Configuration& q : plan.configurations)
      configurations.push_back(configuration_json(q));
    j["configurations"] = std::move(configurations);
    j["moves"] = moves_json(shot_plan.moves);
    if (shot_plan.high_stand)
      j["moves"].push_back(high_stand_json(*shot_plan.high_stand, plan.configurations.back(),
                                           plan.configurations.size() - 1));
    ordered_json footsteps = ordered_json::array();
    for (const planner::Footstep& f : plan.footsteps())
      footsteps.push_back({{"leg", f.leg + 1}, {"from", f.from}, {"to", f.to}});
    j["footsteps"] = std::move(footsteps);
    j["cost"] = plan.cost;
    // JSON has no infinity; an unbounded (greedy) result says null.
    j["bound"] = std::isfinite(plan.bound) ? ordered_json(plan.bound) : ordered_json(nullptr);
    if (std::isfinite(shot_plan.grip.metres))
      j["grip"] = {{"least_margin", shot_plan.grip.metres},
                   {"at_configuration", shot_plan.grip.configuration}};
  } else {
    j["reason"] = plan.reason;
    if (plan.closest) j["closest"] = configuration_json(*plan.closest);
  }
  j["expanded"] = plan.expanded;
  j["generated"] = plan.generated;
  j["seconds"] = plan.seconds;
  j["shot"] = shot_file;
  return j;
}

// Two-space indent with each configuration or footstep on one line: a plan stays scannable
// (nlohmann's pretty printer would spend six lines per configuration).
std::string format_json(const ordered_json& j) {
  std::string out = "{\n";
  bool first = true;
  for (const auto& item : j.items()) {
    if (!first) out += ",\n";
    first = false;
    out += "  " + ordered_json(item.key()).dump() + ": ";
    const ordered_json& value = item.value();
    if (value.is_array() && !value.empty() && value.front().is_structured()) {
      out += "[\n";
      for (std::size_t i = 0; i < value.size(); ++i)
        out += "    " + value[i].dump() + (i + 1 < value.size() ? ",\n" : "\n");
      out += "  ]";
    } else {
      out += value.dump();
    }
  }
  out += "\n}\n";
  return out;
}

std::string svg_title(const std::string& shot_file, const planner::Plan& plan) {
  std::string name = std::filesystem::path(shot_file).filename().string();
  if (plan.status == planner::PlanStatus::kFound)
    return fmt::format("{}: {} moves, cost {:.2f} ({})", name, plan.configurations.size() - 1,
                       plan.cost, planner::algorithm_name(plan.algorithm));
  return fmt::format("{}: {}", name, planner::status_name(plan.status));
}

int exit_code(planner::PlanStatus status) {
  switch (status) {
    case planner::PlanStatus::kFound:
      return kExitOk;
    case planner::PlanStatus::kNoPath:
      return kExitNoPath;
    case planner::PlanStatus::kGaveUp:
      return kExitGaveUp;
  }
  return kExitFailure;
}

int bad_input(const std::string& message) {
  std::cerr << "liondance plan: " << message << "\n";
  return kExitBadInput;
}

int run_plan(const PlanArgs& args) {
  planner::SearchOptions options;
  if (args.algorithm_option->count() > 0) {
    std::optional<planner::Algorithm> algorithm = planner::algorithm_from_name(args.algorithm);
    if (!algorithm)
      return bad_input("unknown --algorithm '" + args.algorithm + "' (use bfp, astar or weighted)");
    options.algorithm = *algorithm;
  }
  if (args.weight_option->count() > 0) {
    if (!(std::isfinite(args.weight) && args.weight >= 1.0))
      return bad_input(fmt::format("--weight must be a finite number >= 1, got {}", args.weight));
    if (options.algorithm != planner::Algorithm::kWeightedAStar)
      std::cerr << "liondance plan: --weight only applies to --algorithm weighted; ignored\n";
    options.weight = args.weight;
  }
  if (args.max_expansions_option->count() > 0) {
    std::optional<std::uint64_t> n = parse_count(args.max_expansions);
    if (!n || *n == 0)
      return bad_input("--max-expansions must be a positive whole number, got '" +
                       args.max_expansions + "'");
    options.max_expansions = static_cast<std::size_t>(*n);
  }

  shot::Shot shot;
  try {
    shot = shot::load_shot(args.shot);
  } catch (const shot::ShotError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const shot::PlannerInput& input = shot.planner;

  pipeline::ShotPlan shot_plan;
  try {
    shot_plan = pipeline::plan_shot(input, options);
  } catch (const std::invalid_argument& e) {
    // The planner rejects inputs the shot reader cannot judge alone (e.g. field size).
    return bad_input(shot.file + ": " + e.what());
  }
  const planner::Plan& plan = shot_plan.plan;

  const std::string text = format_json(plan_json(shot_plan, shot.file));
  if (!args.output.empty()) write_file_atomically(args.output, text);
  if (!args.svg.empty()) {
    std::vector<planner::Configuration> drawn;
    if (plan.status == planner::PlanStatus::kFound)
      drawn = plan.configurations;
    else if (plan.closest)
      drawn.push_back(*plan.closest);  // where the search got stuck
    planner::SvgOptions svg;
    svg.title = svg_title(shot.file, plan);
    if (shot_plan.high_stand)
      for (const planner::Point3& p : shot_plan.high_stand->head_sole)
        svg.high_stand.push_back({p.x, p.y});
    write_file_atomically(args.svg, planner::plan_svg(input.piles, drawn, svg));
  }

  if (args.json) {
    std::cout << text;
  } else if (plan.status == planner::PlanStatus::kFound) {
    std::cout << fmt::format(
        "{}: found, {} moves ({}), cost {:.3f} ({}", shot.file,
        plan.configurations.empty() ? 0 : plan.configurations.size() - 1,
        moves_summary(shot_plan.moves) + (shot_plan.high_stand ? ", then the high stand" : ""),
        plan.cost, planner::algorithm_name(plan.algorithm));
    if (std::isfinite(plan.bound)) std::cout << fmt::format(", within {:g}x optimal", plan.bound);
    std::cout << fmt::format("), expanded {}, generated {}, {:.3f} ms", plan.expanded,
                             plan.generated, 1e3 * plan.seconds);
    if (std::isfinite(shot_plan.grip.metres))
      std::cout << fmt::format("; grip margin {:.2f} m at its tightest (configuration {})",
                               shot_plan.grip.metres, shot_plan.grip.configuration);
    std::cout << "\n";
  } else {
    std::cout << fmt::format("{}: {} ({}), expanded {}, generated {}, {:.3f} ms\n", shot.file,
                             planner::status_name(plan.status),
                             planner::algorithm_name(plan.algorithm), plan.expanded, plan.generated,
                             1e3 * plan.seconds);
    std::cerr << "liondance plan: " << shot.file << ": "
              << (plan.status == planner::PlanStatus::kNoPath ? "no path" : "gave up") << ": "
              << (plan.reason.empty() ? "(no reason given)" : plan.reason) << "\n";
    if (plan.closest)
      std::cerr << "  closest configuration reached: " << planner::to_string(*plan.closest) << "\n";
  }
  return exit_code(plan.status);
}

}  // namespace

Runner add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub =
      app.add_subcommand("plan", "Plan the footsteps from the shot's start to its goal");
  sub->add_option("shot", args->shot, "Shot file (JSON)")->required();
  sub->add_flag("--json", args->json, "Print the plan as JSON on stdout");
  sub->add_option("-o,--output", args->output, "Write the plan JSON to this file");
  sub->add_option("--svg", args->svg, "Write a top view of the plan (SVG) to this file");
  const planner::SearchOptions defaults;
  args->algorithm_option =
      sub->add_option("--algorithm", args->algorithm,
                      fmt::format("bfp, astar or weighted (default {})",
                                  planner::algorithm_name(defaults.algorithm)));
  args->weight_option = sub->add_option(
      "--weight", args->weight,
      fmt::format("Weighted A*: cost within this factor of the optimum, >= 1 (default {:g})",
                  defaults.weight));
  args->max_expansions_option =
      sub->add_option("--max-expansions", args->max_expansions,
                      fmt::format("Give up after expanding this many configurations (default {})",
                                  defaults.max_expansions))
          ->type_name("INT");
  return [args] { return run_plan(*args); };
}

}  // namespace liondance::cli
