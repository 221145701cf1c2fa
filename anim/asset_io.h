#pragma once
// glTF 2.0 binary (.glb) reading and writing through tinygltf: the animator's asset format.

#include <filesystem>
#include <string>

namespace liondance::anim {

// Counts of what a loaded asset holds; enough to check an asset before using it.
struct AssetSummary {
  int meshes = 0;
  int nodes = 0;
  int skins = 0;
  int animations = 0;
  int materials = 0;
};

// Throws std::runtime_error with tinygltf's message (and the path) when the file is missing
// or not valid glTF.
AssetSummary inspect_asset(const std::filesystem::path& path);

}  // namespace liondance::anim
