// The OpenImageIO plugin (liondance-oiio.so): every OpenImageIO call of the project, behind
// image_io::Codec (core/image_io.h says why it is a plugin). It uses nothing of the project but
// that header, so it links OpenImageIO alone.

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>

#include "core/image_io.h"

namespace liondance::image_io {

namespace fs = std::filesystem;

namespace {

OIIO::TypeDesc to_oiio(Depth d) {
  switch (d) {
    case Depth::kUInt8:
      return OIIO::TypeDesc::UINT8;
    case Depth::kFloat:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::FLOAT;
}

OIIO::TextureOpt::Wrap to_oiio(Wrap w) {
  switch (w) {
    case Wrap::kRepeat:
      return OIIO::TextureOpt::WrapPeriodic;
    case Wrap::kClamp:
      return OIIO::TextureOpt::WrapClamp;
    case Wrap::kMirror:
      return OIIO::TextureOpt::WrapMirror;
  }
  return OIIO::TextureOpt::WrapPeriodic;
}

OIIO::ImageSpec spec_of(const Raster& image, OIIO::TypeDesc type) {
  OIIO::ImageSpec spec(image.width, image.height, int(image.channel_count()), type);
  spec.channelnames = image.channels;
  return spec;
}

void check_shape(const Raster& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels.empty() ||
      image.pixels.size() !=
          std::size_t(image.width) * std::size_t(image.height) * image.channel_count())
    throw std::runtime_error("inconsistent image (size, channels and pixels disagree)");
}

Raster read_from(OIIO::ImageInput* in, int channels) {
  if (!in) throw std::runtime_error(OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.deep || spec.depth > 1)
    throw std::runtime_error("deep and volume images are not supported");
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw std::runtime_error("empty image");
  const int n = channels < 0 ? spec.nchannels : std::min(channels, spec.nchannels);
  Raster r;
  r.width = spec.width;
  r.height = spec.height;
  r.file_channels = spec.nchannels;
  for (int c = 0; c < n; ++c)
    r.channels.push_back(spec.channel_name(c));
  r.floating = spec.format.is_floating_point();
  r.colour_space = spec.get_string_attribute("oiio:ColorSpace");
  r.pixels.resize(std::size_t(r.width) * std::size_t(r.height) * std::size_t(n));
  if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, r.pixels.data()))
    throw std::runtime_error(in->geterror());
  return r;
}

class OiioTextureCache final : public TextureCache {
 public:
  explicit OiioTextureCache(float max_memory_mb) : system_(OIIO::TextureSystem::create(true)) {
    system_->attribute("max_memory_MB", max_memory_mb);
  }
  ~OiioTextureCache() override { OIIO::TextureSystem::destroy(system_); }

  void* open(const fs::path& file, std::string& error) override {
    OIIO::TextureSystem::TextureHandle* handle =
        system_->get_texture_handle(OIIO::ustring(file.string()));
    int exists = 0;
    if (!handle ||
        !system_->get_texture_info(handle, nullptr, 0, OIIO::ustring("exists"), OIIO::TypeInt,
                                   &exists) ||
        !exists) {
      error = system_->geterror();
      if (error.empty()) error = OIIO::geterror();
      if (error.empty()) error = "not a readable texture";
      return nullptr;
    }
    return handle;
  }

  void lookup(void* handle, Wrap wrap_s, Wrap wrap_t, float s, float t, float dsdx, float dtdx,
              float dsdy, float dtdy, float rgb[3]) const override {
    // TextureOpt is written during a lookup: each call filters with its own. Bilinear within a
    // level (glTF's LINEAR; OIIO's default bicubic blurs even a point sample), anisotropic
    // across the levels. A null Perthread lets OIIO find this thread's own.
    OIIO::TextureOpt options;
    options.swrap = to_oiio(wrap_s);
    options.twrap = to_oiio(wrap_t);
    options.interpmode = OIIO::TextureOpt::InterpBilinear;
    rgb[0] = rgb[1] = rgb[2] = 0.0f;
    system_->texture(static_cast<OIIO::TextureSystem::TextureHandle*>(handle), nullptr, options, s,
                     t, dsdx, dtdx, dsdy, dtdy, 3, rgb);
  }

 private:
  OIIO::TextureSystem* system_;
};

class OiioCodec final : public Codec {
 public:
  Raster read(const fs::path& file, int channels) override {
    auto in = OIIO::ImageInput::open(file.string());
    return read_from(in.get(), channels);
  }

  Raster decode(const std::string& name, std::span<const unsigned char> bytes,
                int channels) override {
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    auto in = OIIO::ImageInput::open(name, nullptr, &proxy);
    return read_from(in.get(), channels);
  }

  std::vector<unsigned char> encode(const std::string& name, const Raster& image, Depth depth,
                                    const Attributes& attributes) override {
    check_shape(image);
    OIIO::ImageSpec spec = spec_of(image, to_oiio(depth));
    for (const auto& [key, value] : attributes)
      spec.attribute(key, value);
    OIIO::Filesystem::IOVecOutput memory;
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(name, &memory);
    if (!out) throw std::runtime_error("no image format for that extension");
    if (!out->supports("ioproxy"))
      throw std::runtime_error("the " + std::string(out->format_name()) +
                               " writer cannot encode to memory");
    if (!out->open(name, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) ||
        !out->close())
      throw std::runtime_error(out->geterror());
    return memory.buffer();
  }

  bool can_write(const std::string& name) override {
    return OIIO::ImageOutput::create(name) != nullptr;
  }

  Raster resize(const Raster& image, int width, int height) override {
    check_shape(image);
    const int n = int(image.channel_count());
    OIIO::ImageBuf source(spec_of(image, OIIO::TypeDesc::FLOAT),
                          const_cast<float*>(image.pixels.data()));
    OIIO::ImageBuf small =
        OIIO::ImageBufAlgo::resize(source, "", 0.0f, OIIO::ROI(0, width, 0, height, 0, 1, 0, n));
    if (small.has_error()) throw std::runtime_error(small.geterror());
    Raster out = image;
    out.width = width;
    out.height = height;
    out.pixels.assign(std::size_t(width) * std::size_t(height) * std::size_t(n), 0.0f);
    small.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, n), OIIO::TypeDesc::FLOAT,
                     out.pixels.data());
    return out;
  }

  bool draw_text(Raster& image, int x, int y, const std::string& text, int size,
                 const std::string& font, const float rgb[3]) override {
    check_shape(image);
    // Wraps the raster's own pixels: the text is drawn straight into them.
    OIIO::ImageBuf target(spec_of(image, OIIO::TypeDesc::FLOAT), image.pixels.data());
    const bool ok =
        OIIO::ImageBufAlgo::render_text(target, x, y, text, size, font, {rgb, std::size_t(3)});
    (void)target.geterror();
    return ok;
  }

  void write_texture(const Raster& image, const fs::path& file,
                     const std::string& colour_space) override {
    check_shape(image);
    OIIO::ImageBuf source(spec_of(image, OIIO::TypeDesc::FLOAT),
                          const_cast<float*>(image.pixels.data()));
    OIIO::ImageSpec settings;
    settings.tile_width = settings.tile_height = 64;
    settings.set_format(OIIO::TypeDesc::HALF);
    settings.attribute("compression", "zip");
    if (!colour_space.empty()) settings.attribute("oiio:ColorSpace", colour_space);
    // The file may be a temporary without the .exr extension (render/output_file.h).
    settings.attribute("maketx:fileformatname", "exr");
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, source, file.string(),
                                          settings))
      throw std::runtime_error(OIIO::geterror());
  }

  std::unique_ptr<TextureCache> texture_cache(float max_memory_mb) override {
    return std::make_unique<OiioTextureCache>(max_memory_mb);
  }

  std::string version() override {
    const int v = OIIO::openimageio_version();  // 2.4.7 is 20407
    return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
           std::to_string(v % 100);
  }
};

}  // namespace

}  // namespace liondance::image_io

extern "C" __attribute__((visibility("default"))) int liondance_oiio_abi() {
  return liondance::image_io::kAbiVersion;
}

extern "C" __attribute__((visibility("default"))) liondance::image_io::Codec*
liondance_oiio_codec() {
  static liondance::image_io::OiioCodec codec;
  return &codec;
}
