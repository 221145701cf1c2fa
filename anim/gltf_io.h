#pragma once
// Character assets as glTF 2.0 binary (.glb): one skin, its joint nodes, and one mesh whose
// primitives are skinned to it. Files are y up (glTF); CharacterAsset is z up (liondance), the
// conversion is in anim/gltf_builder.h.

#include <filesystem>
#include <string>

#include "anim/character_asset.h"

namespace liondance::anim {

// The asset as .glb bytes; the same asset gives the same bytes on every machine.
std::string character_glb_bytes(const CharacterAsset& asset);
// Writes atomically (temp file + rename). Throws std::runtime_error naming the path.
void write_character_glb(const CharacterAsset& asset, const std::filesystem::path& path);

// Reads a rigged glTF (.glb or .gltf): the first skin, and every triangle primitive of every
// mesh on a node that uses that skin. Missing normals are computed, missing UVs are zero,
// JOINTS_0 / WEIGHTS_0 of any allowed component type are accepted and weights renormalised.
// Throws std::runtime_error naming the path and what is wrong.
CharacterAsset read_character(const std::filesystem::path& path);
CharacterAsset read_character_glb_bytes(const std::string& bytes, const std::string& name);

}  // namespace liondance::anim
