#pragma once
// The film: the beauty and the AOVs of one render as plain float buffers with named layers, so
// the EXR writer can write any of them. Pixels are row-major from the top row, channels
// interleaved. Data layers (N, P, Z, samples, variance) are never colour converted.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace liondance::render {

struct FilmLayer {
  std::string name;                   // "beauty", "albedo", "N", "Z", "P", "samples", "variance"
  std::vector<std::string> channels;  // e.g. {"R","G","B","A"} or {"X","Y","Z"}
  std::vector<float> pixels;          // width * height * channels.size()

  float* at(int width, int x, int y) {
    return &pixels[(size_t(y) * size_t(width) + size_t(x)) * channels.size()];
  }
  const float* at(int width, int x, int y) const {
    return &pixels[(size_t(y) * size_t(width) + size_t(x)) * channels.size()];
  }
};

// Layers a render produces, in this order:
//   beauty   R,G,B,A  mean radiance of the accepted samples; A = fraction of camera rays that
//                     hit geometry when RenderSettings::transparent_background, else 1
//   albedo   R,G,B    base colour at the first hit (0 for misses)
//   N        X,Y,Z    world-space shading normal at the first hit, facing the camera
//   Z        Z        camera depth (distance along the view axis) of the first hit; +inf when
//                     no sample of the pixel hit anything
//   P        X,Y,Z    world position of the first hit
//   samples  Y        number of samples accepted into the pixel (NaN ones are dropped; those
//                     beyond kMaxRadiance, Inf included, are clamped and kept)
//   variance R,G,B    unbiased sample variance of the per-sample beauty (divide by the sample
//                     count for the variance of the pixel mean)
// N, Z and P average over the samples that hit geometry.
struct Film {
  int width = 0;
  int height = 0;
  std::vector<FilmLayer> layers;

  // Every layer above, zero-filled. Throws OutOfMemoryError (render/memory.h), saying how much
  // it would need, when that is more than memory_limit_bytes() or the allocation fails.
  static Film make(int width, int height);
  // The bytes make(width, height) allocates.
  static std::uint64_t bytes(int width, int height);
  FilmLayer* find(std::string_view name);
  const FilmLayer* find(std::string_view name) const;
  // The layer with that name; throws std::out_of_range when there is none.
  FilmLayer& layer(std::string_view name);
  const FilmLayer& layer(std::string_view name) const;
};

}  // namespace liondance::render
