#pragma once
// The texture interface materials sample through. The OpenImageIO TextureSystem implementation
// (render/oiio_texture.h) plugs in here; ImageTexture is a small in-memory one.

#include <cstdint>
#include <vector>

#include "render/math.h"

namespace liondance::render {

// Where and over what footprint to look a texture up. uv follows glTF: (0,0) is the top-left of
// the image, u to the right, v down. The derivatives are the change of (u,v) per pixel step in
// screen x and y (a ray-cone estimate), for filtering; zero means "point sample".
struct TextureLookup {
  Vec2 uv;
  Vec2 duv_dx;
  Vec2 duv_dy;
};

// A colour texture. colour() is called concurrently from every render thread: implementations
// must be thread-safe. Data textures (metallic-roughness, normal) return their raw channel values.
class TextureSampler {
 public:
  virtual ~TextureSampler() = default;
  virtual RGB colour(const TextureLookup& lookup) const = 0;
};

// An RGB float image held in memory, sampled bilinearly with repeat wrapping (no mip-maps; the
// footprint is ignored). Pixels are row-major from the top row, 3 floats per pixel.
class ImageTexture final : public TextureSampler {
 public:
  ImageTexture(int width, int height, std::vector<float> rgb);
  RGB colour(const TextureLookup& lookup) const override;

 private:
  RGB texel(int x, int y) const;
  int width_, height_;
  std::vector<float> rgb_;
};

}  // namespace liondance::render
