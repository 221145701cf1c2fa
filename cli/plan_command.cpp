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

#include "anim/rehearsal.h"
#include "cli/commands.h"
#include "cli/number_arg.h"
#include "cli/rehearsal_summary.h"
#include "core/atomic_file.h"
#include "planner/connection_bound.h"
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
  bool no_rehearsal = false;
  CLI::Option* algorithm_option = nullptr;
  CLI::Option* weight_option = nullptr;
  CLI::Option* max_expansions_option = nullptr;
};

ordered_json configuration_json(const planner::Configuration& q) {
  return ordered_json::array({q[0], q[1], q[2], q[3]});
}

// How connected the plan keeps the lion against what the field allows (planner.md, Connection
// bound): the plan's widest reach and the least widest reach of any legal path.
struct Connection {
  planner::WidestReach widest;
  planner::ConnectionBound bound;
};

std::string connection_summary(const Connection& c) {
  std::string out =
      fmt::format("; widest reach {:.2f} m (configuration {})", c.widest.reach, c.widest.index);
  if (c.bound.status != planner::PlanStatus::kFound)
    return out + ", the field's least not found within the search limit";
  if (c.widest.reach <= c.bound.reach + 1e-9)
    return out +
           fmt::format(", the least the field allows ({})", planner::to_string(c.bound.widest));
  return out + fmt::format(", the field allows {:.2f} m", c.bound.reach);
}

ordered_json plan_json(const planner::Plan& plan, const std::string& shot_file,
                       const anim::Rehearsal* rehearsal, const Connection* connection) {
  ordered_json j;
  j["status"] = planner::status_name(plan.status);
  j["algorithm"] = planner::algorithm_name(plan.algorithm);
  if (plan.status == planner::PlanStatus::kFound) {
    ordered_json configurations = ordered_json::array();
    for (const planner::Configuration& q : plan.configurations)
      configurations.push_back(configuration_json(q));
    j["configurations"] = std::move(configurations);
    ordered_json footsteps = ordered_json::array();
    for (const planner::Footstep& f : plan.footsteps())
      footsteps.push_back({{"leg", f.leg + 1}, {"from", f.from}, {"to", f.to}});
    j["footsteps"] = std::move(footsteps);
    j["cost"] = plan.cost;
    // JSON has no infinity; an unbounded (greedy) result says null.
    j["bound"] = std::isfinite(plan.bound) ? ordered_json(plan.bound) : ordered_json(nullptr);
    if (connection) {
      ordered_json c = {{"widest_reach", connection->widest.reach},
                        {"widest_at", connection->widest.index}};
      const bool bounded = connection->bound.status == planner::PlanStatus::kFound;
      c["least_widest_reach"] = bounded ? ordered_json(connection->bound.reach) : nullptr;
      c["least_widest_configuration"] =
          bounded ? configuration_json(connection->bound.widest) : nullptr;
      j["connection"] = std::move(c);
    }
  } else {
    j["reason"] = plan.reason;
    if (plan.closest) j["closest"] = configuration_json(*plan.closest);
  }
  j["expanded"] = plan.expanded;
  j["generated"] = plan.generated;
  j["seconds"] = plan.seconds;
  if (rehearsal)
    j["rehearsal"] = {{"replans", rehearsal->rounds},
                      {"avoided_steps", rehearsal->avoided.size()},
                      {"unavoidable_steps", rehearsal->unavoidable.size()},
                      {"first_faulty_samples", rehearsal->first_faulty_samples},
                      {"faulty_samples", rehearsal->faulty_samples},
                      {"grip_replans", rehearsal->grip_rounds},
                      {"first_off_waist_samples", rehearsal->first_off_waist_samples},
                      {"off_waist_samples", rehearsal->off_waist_samples}};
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
    return fmt::format("{}: {} steps, cost {:.2f} ({})", name, plan.configurations.size() - 1,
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

  planner::Plan plan;
  std::optional<anim::Rehearsal> rehearsal;
  std::optional<Connection> connection;
  try {
    planner::Planner planner(input.piles, input.limits, input.costs);
    if (args.no_rehearsal) {
      plan = planner.plan(input.start, input.goal, options);
    } else {
      rehearsal = anim::rehearse(planner, input.start, input.goal, options, shot.animation.rhythm);
      plan = rehearsal->plan;
    }
    if (plan.status == planner::PlanStatus::kFound)
      connection = Connection{planner::widest_reach(input.piles, plan.configurations),
                              planner::connection_bound(planner.field(), input.start, input.goal,
                                                        options.max_expansions)};
  } catch (const std::invalid_argument& e) {
    // The planner rejects inputs the shot reader cannot judge alone (e.g. field size).
    return bad_input(shot.file + ": " + e.what());
  }

  const std::string text = format_json(plan_json(plan, shot.file, rehearsal ? &*rehearsal : nullptr,
                                                 connection ? &*connection : nullptr));
  if (!args.output.empty()) write_file_atomically(args.output, text);
  if (!args.svg.empty()) {
    std::vector<planner::Configuration> drawn;
    if (plan.status == planner::PlanStatus::kFound)
      drawn = plan.configurations;
    else if (plan.closest)
      drawn.push_back(*plan.closest);  // where the search got stuck
    planner::SvgOptions svg;
    svg.title = svg_title(shot.file, plan);
    write_file_atomically(args.svg, planner::plan_svg(input.piles, drawn, svg));
  }

  if (args.json) {
    std::cout << text;
  } else if (plan.status == planner::PlanStatus::kFound) {
    std::cout << fmt::format("{}: found, {} steps, cost {:.3f} ({}", shot.file,
                             plan.configurations.empty() ? 0 : plan.configurations.size() - 1,
                             plan.cost, planner::algorithm_name(plan.algorithm));
    if (std::isfinite(plan.bound)) std::cout << fmt::format(", within {:g}x optimal", plan.bound);
    std::cout << fmt::format("), expanded {}, generated {}, {:.3f} ms", plan.expanded,
                             plan.generated, 1e3 * plan.seconds);
    if (connection) std::cout << connection_summary(*connection);
    if (rehearsal) std::cout << rehearsal_summary(*rehearsal);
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
  sub->add_flag("--no-rehearsal", args->no_rehearsal,
                "The planner's own plan, not rehearsed by the animator (animate and render use "
                "the rehearsed one)");
  args->max_expansions_option =
      sub->add_option("--max-expansions", args->max_expansions,
                      fmt::format("Give up after expanding this many configurations (default {})",
                                  defaults.max_expansions))
          ->type_name("INT");
  return [args] { return run_plan(*args); };
}

}  // namespace liondance::cli
