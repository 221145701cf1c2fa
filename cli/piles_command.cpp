#include <CLI/CLI.hpp>

#include "cli/commands.h"

namespace liondance::cli {

Runner add_piles_command(CLI::App& app) {
  app.add_subcommand("piles", "(not yet)");
  return [] { return kExitFailure; };
}

}  // namespace liondance::cli
