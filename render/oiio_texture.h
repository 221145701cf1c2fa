#pragma once
// Textures through OpenImageIO's TextureSystem: mip-mapped, filtered by the lookup's footprint,
// from one TextureSystem shared by every sampler (OIIO keeps the per-thread state itself).
//
// Colour textures are converted into the working space once, when they are loaded: the image
// is decoded, converted through OpenColorIO from its colour space (default: the texture_paint
// role, "sRGB - Texture" in the project config) and written as a tiled, mip-mapped half-float
// EXR into a cache directory, so that filtering happens on linear working-space values. Data
// textures (normal, metallic-roughness) are never converted. docs/colour-and-output.md.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include "core/image_io.h"
#include "render/colour.h"
#include "render/texture.h"

namespace liondance::render {

enum class TextureRole { kColour, kData };
using TextureWrap = image_io::Wrap;  // kRepeat, kClamp, kMirror

struct TextureOptions {
  TextureRole role = TextureRole::kColour;
  // Of the file's values; empty = the config's texture_paint role (right for 8-bit PNG/JPEG as
  // glTF uses; name the space, e.g. the scene_linear role, for float EXR/HDR colour textures).
  std::string colour_space;
  TextureWrap wrap_s = TextureWrap::kRepeat;
  TextureWrap wrap_t = TextureWrap::kRepeat;
};

// A missing or unreadable texture: what() names the file.
class TextureError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class OiioTextures {
 public:
  // `cache` holds the converted textures (created when missing); empty = $LIONDANCE_TEXTURE_CACHE,
  // else <temp>/liondance-texture-cache-<uid>. Entries are keyed by a hash of the image bytes,
  // colour spaces and config, and written atomically, so processes can share the directory.
  explicit OiioTextures(ColourConfig config, std::filesystem::path cache = {});
  ~OiioTextures();
  OiioTextures(const OiioTextures&) = delete;
  OiioTextures& operator=(const OiioTextures&) = delete;

  // A texture from an image file in any format OpenImageIO reads. Throws TextureError.
  std::shared_ptr<const TextureSampler> load_file(const std::filesystem::path& file,
                                                  const TextureOptions& options);

  // A texture from an encoded image in memory (a PNG or JPEG embedded in a .glb). `name` is
  // used in errors and its extension picks the decoder (e.g. "scene.glb#image3.png").
  std::shared_ptr<const TextureSampler> load_memory(const std::string& name,
                                                    std::span<const unsigned char> bytes,
                                                    const TextureOptions& options);

  const std::filesystem::path& cache_directory() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace liondance::render
