#include "render/texture.h"

#include <cmath>
#include <stdexcept>

namespace liondance::render {

ImageTexture::ImageTexture(int width, int height, std::vector<float> rgb)
    : width_(width), height_(height), rgb_(std::move(rgb)) {
  if (width <= 0 || height <= 0 || rgb_.size() != size_t(width) * size_t(height) * 3)
    throw std::invalid_argument("ImageTexture: buffer size does not match width*height*3");
}

RGB ImageTexture::texel(int x, int y) const {
  x = ((x % width_) + width_) % width_;
  y = ((y % height_) + height_) % height_;
  const float* p = &rgb_[(size_t(y) * size_t(width_) + size_t(x)) * 3];
  return {p[0], p[1], p[2]};
}

RGB ImageTexture::colour(const TextureLookup& lookup) const {
  // Bilinear between the four texel centres around (u,v).
  const float fx = lookup.uv.x * float(width_) - 0.5f;
  const float fy = lookup.uv.y * float(height_) - 0.5f;
  if (!std::isfinite(fx) || !std::isfinite(fy)) return texel(0, 0);
  const float x0 = std::floor(fx), y0 = std::floor(fy);
  const float tx = fx - x0, ty = fy - y0;
  const int ix = int(std::fmod(x0, float(width_))), iy = int(std::fmod(y0, float(height_)));
  return lerp(lerp(texel(ix, iy), texel(ix + 1, iy), tx),
              lerp(texel(ix, iy + 1), texel(ix + 1, iy + 1), tx), ty);
}

}  // namespace liondance::render
