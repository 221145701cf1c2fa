// liondance: a thin command line over the stage libraries.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <map>

#include "cli/commands.h"

int main(int argc, char** argv) {
  namespace cli = liondance::cli;
  CLI::App app{"liondance: plans, animates and renders a lion dance on poles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "liondance " LIONDANCE_VERSION);

  std::map<const CLI::App*, cli::Runner> runners;
  auto add = [&](cli::Runner (*adder)(CLI::App&)) {
    std::size_t before = app.get_subcommands({}).size();
    cli::Runner run = adder(app);
    runners[app.get_subcommands({}).at(before)] = std::move(run);
  };
  add(cli::add_plan_command);
  add(cli::add_piles_command);
  add(cli::add_version_command);
  add(cli::add_render_gltf_command);
  add(cli::add_assets_command);
  add(cli::add_animate_command);
  add(cli::add_compare_command);
  add(cli::add_render_command);
  add(cli::add_farm_command);
  add(cli::add_performers_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : cli::kExitBadInput;
  }
  try {
    for (const CLI::App* sub : app.get_subcommands())
      return runners.at(sub)();
  } catch (const std::exception& e) {
    std::cerr << "liondance: " << e.what() << "\n";
    return cli::kExitFailure;
  }
  return cli::kExitFailure;
}
