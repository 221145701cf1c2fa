#include "compare/image.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>

#include "core/image_io.h"

namespace liondance::compare {

namespace fs = std::filesystem;

int Image::find_channel(std::string_view name) const {
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (channels[c] == name) return int(c);
  return -1;
}

Image read_image(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw ReadError("cannot read " + path.string() + ": no such file");
  image_io::Codec& codec = image_io::codec();  // a PluginError says where it looked
  image_io::Raster r;
  try {
    r = codec.read(path, -1);
  } catch (const std::exception& e) {
    throw ReadError("cannot read " + path.string() + ": " + e.what());
  }
  Image image;
  image.width = r.width;
  image.height = r.height;
  image.channels = std::move(r.channels);
  image.display_referred = !r.floating;
  image.colour_space = std::move(r.colour_space);
  image.pixels = std::move(r.pixels);
  return image;
}

Image select_channels(const Image& image, const std::vector<int>& indices) {
  Image out;
  out.width = image.width;
  out.height = image.height;
  out.display_referred = image.display_referred;
  for (int i : indices)
    out.channels.push_back(image.channels.at(std::size_t(i)));
  const std::size_t n = image.pixel_count(), from = image.channels.size(), to = indices.size();
  out.pixels.resize(n * to);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t c = 0; c < to; ++c)
      out.pixels[p * to + c] = image.pixels[p * from + std::size_t(indices[c])];
  return out;
}

float srgb_encode(float linear) {
  float v = std::clamp(linear, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
  float v = std::clamp(encoded, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

std::vector<float> display_rgb(const Image& image, const DisplayTransform* display) {
  int r = image.find_channel("R"), g = image.find_channel("G"), b = image.find_channel("B");
  if (r < 0 || g < 0 || b < 0) {
    const int n = image.channel_count();
    r = 0;
    g = n >= 3 ? 1 : 0;
    b = n >= 3 ? 2 : 0;
  }
  const int source[3] = {r, g, b};
  const std::size_t n = image.pixel_count(), stride = image.channels.size();
  std::vector<float> rgb(n * 3);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t c = 0; c < 3; ++c) {
      float v = image.pixels[p * stride + std::size_t(source[c])];
      if (!std::isfinite(v)) v = 0.0f;  // shown black; the numeric comparison reports it
      rgb[p * 3 + c] = v;
    }
  if (!image.display_referred && display && *display && !image.colour_space.empty() &&
      (*display)(rgb, image.colour_space)) {
    for (float& v : rgb)
      v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    return rgb;
  }
  for (float& v : rgb)
    v = image.display_referred ? std::clamp(v, 0.0f, 1.0f) : srgb_encode(v);
  return rgb;
}

Image downscale(const Image& image, int max_width, bool max_pool) {
  if (max_width <= 0 || image.width <= max_width) return image;
  const int block = (image.width + max_width - 1) / max_width;
  Image out;
  out.width = (image.width + block - 1) / block;
  out.height = (image.height + block - 1) / block;
  out.channels = image.channels;
  out.display_referred = image.display_referred;
  const std::size_t nc = image.channels.size();
  out.pixels.assign(out.pixel_count() * nc, 0.0f);
  for (int oy = 0; oy < out.height; ++oy)
    for (int ox = 0; ox < out.width; ++ox)
      for (std::size_t c = 0; c < nc; ++c) {
        double sum = 0.0, peak = -INFINITY;
        int count = 0;
        for (int y = oy * block; y < std::min(image.height, (oy + 1) * block); ++y)
          for (int x = ox * block; x < std::min(image.width, (ox + 1) * block); ++x) {
            const float v = image.at(x, y, int(c));
            sum += v;
            peak = std::max(peak, double(v));
            ++count;
          }
        out.pixels[(std::size_t(oy) * std::size_t(out.width) + std::size_t(ox)) * nc + c] =
            float(max_pool ? peak : sum / count);
      }
  return out;
}

namespace {

// Through OpenImageIO, written atomically: a reader never sees a half-written image.
void write_encoded(const fs::path& path, const image_io::Raster& raster, image_io::Depth depth) {
  image_io::write_file(path, raster, depth, {{"Software", "liondance compare"}});
}

}  // namespace

void write_8bit(const fs::path& path, int width, int height, int channels, const float* pixels) {
  image_io::Raster r;
  r.width = width;
  r.height = height;
  static const std::vector<std::string> kNames[] = {
      {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  if (channels < 1 || channels > 4)
    throw std::invalid_argument("cannot write " + path.string() + ": 1 to 4 channels");
  r.channels = kNames[channels - 1];
  r.pixels.assign(pixels,
                  pixels + std::size_t(width) * std::size_t(height) * std::size_t(channels));
  write_encoded(path, r, image_io::Depth::kUInt8);
}

void write_exr(const fs::path& path, const Image& image) {
  image_io::Raster r;
  r.width = image.width;
  r.height = image.height;
  r.channels = image.channels;
  r.pixels = image.pixels;
  write_encoded(path, r, image_io::Depth::kFloat);
}

}  // namespace liondance::compare
