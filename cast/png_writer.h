#pragma once
// Internal: a TextureImage as PNG bytes (8-bit RGB, deflate's stored blocks: no compression
// library, and the same bytes on every machine).

#include <string>

#include "cast/character_asset.h"

namespace liondance::cast::detail {

std::string png_bytes(const TextureImage& image);

}  // namespace liondance::cast::detail
