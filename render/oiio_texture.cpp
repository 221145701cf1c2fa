#include "render/oiio_texture.h"

#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <mutex>
#include <system_error>
#include <vector>

#include "core/fnv.h"
#include "render/output_file.h"

namespace liondance::render {

namespace fs = std::filesystem;

struct OiioTextures::Impl {
  ColourConfig config;
  fs::path cache;
  OIIO::TextureSystem* system = nullptr;
  std::mutex build_mutex;  // one conversion at a time per OiioTextures

  explicit Impl(ColourConfig c) : config(std::move(c)) {}
  ~Impl() {
    if (system) OIIO::TextureSystem::destroy(system);
  }
};

namespace {

OIIO::TextureOpt::Wrap to_oiio(TextureWrap w) {
  switch (w) {
    case TextureWrap::kRepeat:
      return OIIO::TextureOpt::WrapPeriodic;
    case TextureWrap::kClamp:
      return OIIO::TextureOpt::WrapClamp;
    case TextureWrap::kMirror:
      return OIIO::TextureOpt::WrapMirror;
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

class OiioSampler final : public TextureSampler {
 public:
  OiioSampler(std::shared_ptr<OiioTextures::Impl> impl, OIIO::TextureSystem::TextureHandle* handle,
              const TextureOptions& options)
      : impl_(std::move(impl)), handle_(handle) {
    options_.swrap = to_oiio(options.wrap_s);
    options_.twrap = to_oiio(options.wrap_t);
    // Bilinear within a level (glTF's default LINEAR magnification; OIIO's default B-spline
    // bicubic blurs even a point sample), anisotropic across the mip levels.
    options_.interpmode = OIIO::TextureOpt::InterpBilinear;
  }

  RGB colour(const TextureLookup& lookup) const override {
    // TextureOpt is written during a lookup: each call filters with its own copy. A null
    // Perthread lets OIIO find this thread's own.
    OIIO::TextureOpt options = options_;
    float result[3] = {0, 0, 0};
    impl_->system->texture(handle_, nullptr, options, lookup.uv.x, lookup.uv.y, lookup.duv_dx.x,
                           lookup.duv_dx.y, lookup.duv_dy.x, lookup.duv_dy.y, 3, result);
    return {result[0], result[1], result[2]};
  }

 private:
  std::shared_ptr<OiioTextures::Impl> impl_;
  OIIO::TextureSystem::TextureHandle* handle_;
  OIIO::TextureOpt options_;
};

// Decodes `bytes` to RGB floats (grey is replicated, alpha dropped).
std::vector<float> decode_rgb(const std::string& name, std::span<const unsigned char> bytes,
                              int& width, int& height) {
  OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
  auto in = OIIO::ImageInput::open(name, nullptr, &proxy);
  if (!in) throw TextureError("cannot read texture " + name + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  int n = spec.nchannels;
  std::vector<float> all(std::size_t(width) * std::size_t(height) * std::size_t(n));
  if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, all.data()))
    throw TextureError("cannot decode texture " + name + ": " + in->geterror());
  std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3);
  for (std::size_t i = 0, count = rgb.size() / 3; i < count; ++i)
    for (int c = 0; c < 3; ++c)
      rgb[i * 3 + std::size_t(c)] = all[i * std::size_t(n) + std::size_t(n >= 3 ? c : 0)];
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
  impl_->system = OIIO::TextureSystem::create(/*shared=*/true);
  impl_->system->attribute("max_memory_MB", 1024.0f);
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
      int width = 0, height = 0;
      std::vector<float> rgb = decode_rgb(name, bytes, width, height);
      if (!from.empty() && from != to) config.convert(rgb.data(), rgb.size() / 3, 3, from, to);
      OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT), rgb.data());
      OIIO::ImageSpec settings;
      settings.tile_width = settings.tile_height = 64;
      settings.set_format(OIIO::TypeDesc::HALF);
      settings.attribute("compression", "zip");
      if (!from.empty()) settings.attribute("oiio:ColorSpace", to);
      TemporaryOutput out(cached);
      if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, image,
                                            out.path().string(), settings))
        throw std::runtime_error("cannot convert texture " + name + ": " + OIIO::geterror());
      out.commit();
    }
  }

  OIIO::TextureSystem::TextureHandle* handle =
      impl_->system->get_texture_handle(OIIO::ustring(cached.string()));
  int exists = 0;
  if (!handle ||
      !impl_->system->get_texture_info(handle, nullptr, 0, OIIO::ustring("exists"), OIIO::TypeInt,
                                       &exists) ||
      !exists)
    throw TextureError("cannot open texture " + name + " (converted: " + cached.string() +
                       "): " + impl_->system->geterror());
  return std::make_shared<OiioSampler>(impl_, handle, options);
}

}  // namespace liondance::render
