#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.h"
#include "render/library_versions.h"

namespace liondance::cli {

Runner add_version_command(CLI::App& app) {
  app.add_subcommand("version", "Print the versions of liondance and the libraries it runs with");
  return [] {
    std::cout << "liondance " << LIONDANCE_VERSION << "\n";
    for (const auto& [name, version] : render::library_versions())
      std::cout << "  " << name << " " << version << "\n";
    return kExitOk;
  };
}

}  // namespace liondance::cli
