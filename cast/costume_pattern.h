#pragma once
// The costume cloth's look: classic colour schemes and the procedural pattern (overlapping
// scales along the body, trims along the hems and the spine) painted into a texture on the
// cloth's UVs (u along the spine from the head, v across from hem to hem).

#include <array>
#include <string>
#include <vector>

#include "cast/character_asset.h"

namespace liondance::cast {

struct CostumeScheme {
  std::string name;
  std::array<float, 3> scale{}, scale_edge{}, trim{}, trim_line{};  // linear RGB
  std::array<float, 3> head{};                                      // the head shell's colour
  std::array<float, 3> fur{};     // the mane, beard, eyebrows and tail tuft
  std::array<float, 3> fringe{};  // the cloth's edge fringe and the trouser fur
};

// "red_gold" (the default: a red head, gold scales trimmed red, white fur), "guan_yu" (red and
// black, green trims, black fur), "zhang_fei" (black and white), "liu_bei" (yellow and white, red
// trims, white fur).
const std::vector<CostumeScheme>& costume_schemes();
const CostumeScheme& default_costume_scheme();
// The scheme of that name; nullptr for none.
const CostumeScheme* find_costume_scheme(const std::string& name);

// The cloth's base colour texture, sRGB-encoded.
TextureImage cloth_texture(const CostumeScheme& scheme, int width = 512, int height = 256);

}  // namespace liondance::cast
