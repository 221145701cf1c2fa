#include "render/oiio_texture.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <mutex>
#include <system_error>
#include <vector>

#include "core/fnv.h"
#include "core/image_io.h"
#include "render/output_file.h"

namespace liondance::render {

namespace fs = std::filesystem;

struct OiioTextures::Impl {
  ColourConfig config;
  fs::path cache;
  std::unique_ptr<image_io::TextureCache> system;
  std::mutex build_mutex;  // one conversion at a time per OiioTextures

  explicit Impl(ColourConfig c) : config(std::move(c)) {}
};

namespace {

class OiioSampler final : public TextureSampler {
 public:
  OiioSampler(std::shared_ptr<OiioTextures::Impl> impl, void* handle, const TextureOptions& options)
      : impl_(std::move(impl)), handle_(handle), wrap_s_(options.wrap_s), wrap_t_(options.wrap_t) {}

  RGB colour(const TextureLookup& lookup) const override {
    float result[3];
    impl_->system->lookup(handle_, wrap_s_, wrap_t_, lookup.uv.x, lookup.uv.y, lookup.duv_dx.x,
                          lookup.duv_dx.y, lookup.duv_dy.x, lookup.duv_dy.y, result);
    return {result[0], result[1], result[2]};
  }

 private:
  std::shared_ptr<OiioTextures::Impl> impl_;
  void* handle_;
  image_io::Wrap wrap_s_, wrap_t_;
};

// Decodes `bytes` to RGB floats (grey is replicated, alpha dropped).
image_io::Raster decode_rgb(const std::string& name, std::span<const unsigned char> bytes) {
  image_io::Codec& codec = image_io::codec();  // a PluginError says where it looked
  image_io::Raster all;
  try {
    all = codec.decode(name, bytes, -1);
  } catch (const std::exception& e) {
    throw TextureError("cannot read texture " + name + ": " + e.what());
  }
  const std::size_t n = all.channel_count();
  image_io::Raster rgb;
  rgb.width = all.width;
  rgb.height = all.height;
  rgb.channels = {"R", "G", "B"};
  rgb.pixels.resize(std::size_t(all.width) * std::size_t(all.height) * 3);
  for (std::size_t i = 0, count = rgb.pixels.size() / 3; i < count; ++i)
    for (std::size_t c = 0; c < 3; ++c)
      rgb.pixels[i * 3 + c] = all.pixels[i * n + (n >= 3 ? c : 0)];
  return rgb;
}

fs::path default_cache() {
  const char* env = std::getenv("LIONDANCE_TEXTURE_CACHE");
  if (env && *env) return env;
  return fs::temp_directory_path() / ("liondance-texture-cache-" + std::to_string(::getuid()));
}

}  // namespace

OiioTextures::OiioTextures(ColourConfig config, fs::path cache)
    : impl_(std::make_shared<Impl>(std::move(config))) {
  impl_->cache = cache.empty() ? default_cache() : std::move(cache);
  std::error_code ec;
  fs::create_directories(impl_->cache, ec);
  if (ec)
    throw std::runtime_error("cannot create the texture cache " + impl_->cache.string() + ": " +
                             ec.message());
  impl_->system = image_io::codec().texture_cache(1024.0f);
}

OiioTextures::~OiioTextures() = default;

const fs::path& OiioTextures::cache_directory() const {
  return impl_->cache;
}

std::shared_ptr<const TextureSampler> OiioTextures::load_file(const fs::path& file,
                                                              const TextureOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw TextureError("missing texture " + file.string());
  std::ifstream in(file, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw TextureError("cannot read texture " + file.string());
  return load_memory(file.string(), bytes, options);
}

std::shared_ptr<const TextureSampler> OiioTextures::load_memory(
    const std::string& name, std::span<const unsigned char> bytes, const TextureOptions& options) {
  const ColourConfig& config = impl_->config;
  std::string from, to;
  if (options.role == TextureRole::kColour) {
    from = options.colour_space.empty() ? config.role("texture_paint") : options.colour_space;
    if (from.empty())
      throw std::invalid_argument("texture " + name + ": no colour space given and OCIO config " +
                                  config.source() + " has no texture_paint role");
    from = config.colour_space(from);
    if (from.empty())
      throw std::invalid_argument("texture " + name + ": unknown colour space '" +
                                  options.colour_space + "'");
    to = config.working_space();
  }

  // The cache entry: a key over the bytes and the conversion
  Fnv1a key;
  key.add(bytes.data(), bytes.size());
  for (const std::string& part : {from, to, from.empty() ? std::string() : config.source()}) {
    key.add(part);
    key.add("\0", 1);  // so that ("ab", "c") and ("a", "bc") differ
  }
  fs::path cached = impl_->cache / (key.hex() + ".exr");

  {
    std::lock_guard<std::mutex> lock(impl_->build_mutex);
    std::error_code ec;
    if (!fs::is_regular_file(cached, ec)) {
      // Decode, convert into the working space, write a tiled mip-mapped half EXR
      image_io::Raster rgb = decode_rgb(name, bytes);
      if (!from.empty() && from != to)
        config.convert(rgb.pixels.data(), rgb.pixels.size() / 3, 3, from, to);
      TemporaryOutput out(cached);
      try {
        image_io::codec().write_texture(rgb, out.path(), from.empty() ? std::string() : to);
      } catch (const std::exception& e) {
        throw std::runtime_error("cannot convert texture " + name + ": " + e.what());
      }
      out.commit();
    }
  }

  std::string error;
  void* handle = impl_->system->open(cached, error);
  if (!handle)
    throw TextureError("cannot open texture " + name + " (converted: " + cached.string() +
                       "): " + error);
  return std::make_shared<OiioSampler>(impl_, handle, options);
}

}  // namespace liondance::render
