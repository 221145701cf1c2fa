// liondance piles: generates a pole set with a legal, reachable start and goal as a shot file.

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "cli/number_arg.h"
#include "core/atomic_file.h"
#include "planner/layout.h"
#include "planner/plan_svg.h"
#include "shot/shot.h"

namespace liondance::cli {

namespace {

struct PilesArgs {
  std::string layout = "competition";
  std::string spacing = "close";
  std::string count = "0";
  std::string seed = "1";
  std::string tall = "0";
  std::string output;
  std::string svg;
};

int bad_input(const std::string& message) {
  std::cerr << "liondance piles: " << message << "\n";
  return kExitBadInput;
}

std::optional<int> parse_int_count(const std::string& text) {
  std::optional<std::uint64_t> n = parse_count(text);
  if (!n || *n > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) return std::nullopt;
  return static_cast<int>(*n);
}

int run_piles(const PilesArgs& args) {
  planner::LayoutOptions options;
  std::optional<planner::LayoutKind> kind = planner::layout_from_name(args.layout);
  if (!kind)
    return bad_input("unknown --layout '" + args.layout +
                     "' (use competition, grid, quincunx or random)");
  options.kind = *kind;
  std::optional<planner::LayoutSpacing> spacing = planner::spacing_from_name(args.spacing);
  if (!spacing) return bad_input("unknown --spacing '" + args.spacing + "' (use close or real)");
  options.spacing = *spacing;
  const bool real = options.spacing == planner::LayoutSpacing::kReal;
  std::optional<int> count = parse_int_count(args.count);
  if (!count) return bad_input("--count must be a whole number >= 0, got '" + args.count + "'");
  options.count = *count;
  std::optional<std::uint64_t> seed = parse_count(args.seed);
  if (!seed) return bad_input("--seed must be a whole number >= 0, got '" + args.seed + "'");
  options.seed = *seed;
  std::optional<int> tall = parse_int_count(args.tall);
  if (!tall) return bad_input("--tall must be a whole number >= 0, got '" + args.tall + "'");
  options.tall = *tall;

  const planner::Limits input_limits = shot::PlannerInput{}.limits;
  planner::Layout layout;
  try {
    // Checked with the limits the written shot plans with: what it writes, it can cross.
    layout = planner::generate_layout(options, input_limits);
  } catch (const std::invalid_argument& e) {
    return bad_input(e.what());
  }

  shot::PlannerInput input;
  input.piles = layout.piles;
  input.start = layout.start;
  input.goal = layout.goal;
  input.limits = input_limits;
  write_file_atomically(args.output, shot::planner_input_json(input));
  if (!args.svg.empty()) {
    // The field alone: the start and goal are drawn by `plan --svg`.
    planner::SvgOptions svg;
    svg.title = fmt::format("{} layout{}, seed {}, {} piles", planner::layout_name(options.kind),
                            real ? " (real spacing)" : "", options.seed, layout.piles.size());
    svg.raised = layout.raised;
    write_file_atomically(args.svg, planner::plan_svg(layout.piles, {}, svg));
  }

  if (int(layout.raised.size()) < options.tall)
    std::cerr << fmt::format(
        "liondance piles: note: only {} of the {} requested poles could be raised without "
        "making the field unsolvable\n",
        layout.raised.size(), options.tall);
  std::string raised;
  for (std::size_t i = 0; i < layout.raised.size(); ++i)
    raised += (i ? ", " : " (") + std::to_string(layout.raised[i]) +
              (i + 1 == layout.raised.size() ? ")" : "");
  std::cout << fmt::format("{}: {} layout{}, {} piles, seed {}, {} raised poles{}\n", args.output,
                           planner::layout_name(options.kind), real ? " (real spacing)" : "",
                           layout.piles.size(), options.seed, layout.raised.size(), raised);
  return kExitOk;
}

}  // namespace

Runner add_piles_command(CLI::App& app) {
  auto args = std::make_shared<PilesArgs>();
  CLI::App* sub = app.add_subcommand(
      "piles", "Generate a pole set with a reachable start and goal (a shot file)");
  sub->add_option("--layout", args->layout, "competition, grid, quincunx or random")
      ->capture_default_str();
  sub->add_option("--spacing", args->spacing,
                  "close (poles about 0.5-0.75 m apart, a foot to each) or real (competition "
                  "only: 1.2-1.8 m, a dancer's feet on one plate, crossed in lion's jumps along a "
                  "route within the performers' grip)")
      ->capture_default_str();
  sub->add_option("--count", args->count, "Number of piles (0: the layout's default)")
      ->type_name("INT")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "Random seed: the same seed gives the same layout")
      ->type_name("INT")
      ->capture_default_str();
  sub->add_option("--tall", args->tall, "Poles on the way raised into obstacles")
      ->type_name("INT")
      ->capture_default_str();
  sub->add_option("-o,--output", args->output, "Shot file to write")->required();
  sub->add_option("--svg", args->svg, "Also write a top view of the field (SVG)");
  return [args] { return run_piles(*args); };
}

}  // namespace liondance::cli
