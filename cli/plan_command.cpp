#include <CLI/CLI.hpp>

#include "cli/commands.h"

namespace liondance::cli {

Runner add_plan_command(CLI::App& app) {
  app.add_subcommand("plan", "(not yet)");
  return [] { return kExitFailure; };
}

}  // namespace liondance::cli
