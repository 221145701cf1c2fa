#pragma once
// Reading glTF 2.0 assets (.glb binary or .gltf text) through tinygltf, every part the animator
// uses checked first: a malformed asset is an AssetError naming the file, the JSON path of
// the bad part and what is wrong, never a crash or a library's bare exception text.
// Writing is in anim/gltf_io.h.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "cast/character_asset.h"

namespace liondance::cast {

// what(): "FILE: POINTER: PROBLEM" (no pointer when the file as a whole is unreadable).
class AssetError : public std::runtime_error {
 public:
  AssetError(std::string file, std::string pointer, const std::string& problem);

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }  // RFC 6901, into the glTF JSON
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, pointer_, problem_;
};

// Counts of what a loaded asset holds; enough to check an asset before using it.
struct AssetSummary {
  int meshes = 0;
  int nodes = 0;
  int skins = 0;
  int animations = 0;
  int materials = 0;
};

// Throws AssetError when the file is missing or not valid glTF.
AssetSummary inspect_asset(const std::filesystem::path& path);

// Reads a rigged glTF (.glb or .gltf): the first skin, and every triangle primitive of every
// mesh on a node that uses that skin. Missing normals are computed, missing UVs are zero,
// JOINTS_0 / WEIGHTS_0 of any allowed component type are accepted and weights renormalised.
// Refused, each an AssetError: wrong JSON types, missing fields, indices out of range,
// accessors past their buffers, non-finite numbers (in the JSON or the binary data), positions
// and transforms beyond 1e6, transforms that cannot be inverted, factors outside [0, 1].
CharacterAsset read_character(const std::filesystem::path& path);
// The same from .glb bytes; `name` stands for the file in messages.
CharacterAsset read_character_glb_bytes(const std::string& bytes, const std::string& name);

}  // namespace liondance::cast
