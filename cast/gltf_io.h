#pragma once
// Character assets as glTF 2.0 binary (.glb): one skin, its joint nodes, and one mesh whose
// primitives are skinned to it. Files are y up (glTF); CharacterAsset is z up (liondance), the
// conversion is in anim/gltf_builder.h.

#include <filesystem>
#include <string>

#include "cast/asset_io.h"  // reading: read_character, read_character_glb_bytes
#include "cast/character_asset.h"

namespace liondance::cast {

// The asset as .glb bytes; the same asset gives the same bytes on every machine.
std::string character_glb_bytes(const CharacterAsset& asset);
// Writes atomically (temp file + rename). Throws std::runtime_error naming the path.
void write_character_glb(const CharacterAsset& asset, const std::filesystem::path& path);

}  // namespace liondance::cast
