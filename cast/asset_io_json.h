#pragma once
// Internal to anim/asset_io.cpp: the glTF JSON checked before tinygltf reads it, for what
// tinygltf lets through or would recurse on: nesting, numbers that are not finite, wrong types,
// missing fields and indices out of range, in the parts the animator reads. Each problem is an
// AssetError with the JSON pointer of the bad value.

#include <cstdint>
#include <string>

namespace liondance::cast::detail {

// Positions and transform elements in metres: the shot's own bound, so that skinned meshes stay
// finite in float whatever the pose.
inline constexpr double kMaxAssetMetres = 1e6;
// The largest asset read (tinygltf takes sizes as 32-bit numbers).
inline constexpr std::uintmax_t kMaxAssetBytes = std::uintmax_t(1) << 30;

// Throws AssetError naming `file`.
void check_asset_json(const std::string& text, const std::string& file);

// RFC 6901 pointer steps, and a number as the messages write it.
std::string pointer_child(const std::string& pointer, const std::string& key);
std::string pointer_child(const std::string& pointer, std::size_t index);
std::string number_text(double x);

}  // namespace liondance::cast::detail
