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
};

// "red_gold" (the default: a red head, gold scales trimmed red), "guan_yu" (red and black, green
// trims), "zhang_fei" (black and white), "liu_bei" (yellow and white, rainbow-like trims in red).
const std::vector<CostumeScheme>& costume_schemes();
const CostumeScheme& default_costume_scheme();

// The cloth's base colour texture, sRGB-encoded.
TextureImage cloth_texture(const CostumeScheme& scheme, int width = 512, int height = 256);

}  // namespace liondance::cast
