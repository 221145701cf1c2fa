// liondance assets --out DIR: writes the procedural character assets (dancer.glb,
// lion_costume.glb) that shots use unless they name their own.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cast/asset_generator.h"
#include "cast/gltf_io.h"
#include "cli/commands.h"

namespace liondance::cli {

namespace {

struct AssetsArgs {
  std::string out = "scenes/assets";
};

int run_assets(const AssetsArgs& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec) {
    std::cerr << "liondance assets: cannot create " << args.out << ": " << ec.message() << "\n";
    return kExitFailure;
  }
  const struct {
    const char* file;
    cast::CharacterAsset asset;
  } assets[] = {{cast::kDancerAssetFile, cast::default_dancer_asset()},
                {cast::kCostumeAssetFile, cast::default_costume_asset()}};
  for (const auto& a : assets) {
    const fs::path path = fs::path(args.out) / a.file;
    cast::write_character_glb(a.asset, path);
    std::size_t vertices = 0, triangles = 0;
    for (const cast::SkinPrimitive& p : a.asset.primitives) {
      vertices += p.vertex_count();
      triangles += p.indices.size() / 3;
    }
    std::cout << path.string() << ": " << a.asset.joints.size() << " joints, "
              << a.asset.primitives.size() << " primitives, " << vertices << " vertices, "
              << triangles << " triangles\n";
  }
  return kExitOk;
}

}  // namespace

Runner add_assets_command(CLI::App& app) {
  auto args = std::make_shared<AssetsArgs>();
  CLI::App* sub = app.add_subcommand(
      "assets", "Write the procedural dancer and lion costume assets (glTF binary)");
  sub->add_option("--out", args->out, "Directory to write into")->capture_default_str();
  return [args] { return run_assets(*args); };
}

}  // namespace liondance::cli
