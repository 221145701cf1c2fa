#pragma once
// Image files other than our own EXR frames (PNG/JPEG previews and sheets, textures, HDR
// environment maps, any image `compare` is given) go through OpenImageIO, behind this seam.
//
// Why a seam: libOpenImageIO pulls in some 250 shared libraries (codecs, GDAL, DICOM, ...) whose
// loading and relocation cost ~0.45 s at every process start, most of a farm task's overhead.
// Its calls live in a plugin, liondance-oiio.so (core/oiio_plugin.cpp), loaded the first time a
// process needs one; planning, animating and rendering EXR frames never load it. docs/farm.md.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace liondance::image_io {

// Pixels as interleaved floats, rows from the top.
struct Raster {
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;  // names of the channels held in `pixels`
  int file_channels = 0;              // how many the file has (>= channels.size())
  std::vector<float> pixels;
  bool floating = true;      // the file stores floating-point values (scene-referred)
  std::string colour_space;  // the file's colour-space tag ("oiio:ColorSpace"), may be empty

  std::size_t channel_count() const { return channels.size(); }
};

enum class Depth { kUInt8, kFloat };
enum class Wrap { kRepeat, kClamp, kMirror };

using Attributes = std::vector<std::pair<std::string, std::string>>;

// Filtered lookups into mip-mapped texture files (OpenImageIO's TextureSystem). Thread-safe.
class TextureCache {
 public:
  virtual ~TextureCache() = default;
  // A handle for `file`, or null with `error` set.
  virtual void* open(const std::filesystem::path& file, std::string& error) = 0;
  // RGB at (s, t) over the footprint given by the derivatives, bilinear within a mip level.
  virtual void lookup(void* handle, Wrap wrap_s, Wrap wrap_t, float s, float t, float dsdx,
                      float dtdx, float dsdy, float dtdy, float rgb[3]) const = 0;
};

// What the plugin does; every failure is a std::runtime_error with OpenImageIO's words (callers
// add the file and what it was for).
class Codec {
 public:
  virtual ~Codec() = default;
  // The first `channels` channels (all when < 0) of the first subimage, as floats.
  virtual Raster read(const std::filesystem::path& file, int channels) = 0;
  // The same from encoded bytes in memory; `name`'s extension picks the decoder.
  virtual Raster decode(const std::string& name, std::span<const unsigned char> bytes,
                        int channels) = 0;
  // The file bytes of `image` in the format `name`'s extension names (quantised, for 8 bits,
  // by clamping and rounding).
  virtual std::vector<unsigned char> encode(const std::string& name, const Raster& image,
                                            Depth depth, const Attributes& attributes) = 0;
  virtual bool can_write(const std::string& name) = 0;
  // `image` resampled to width x height (a filtered resize).
  virtual Raster resize(const Raster& image, int width, int height) = 0;
  // Draws `text` into an RGB raster, baseline at (x, y); false when no font was found.
  virtual bool draw_text(Raster& image, int x, int y, const std::string& text, int size,
                         const std::string& font, const float rgb[3]) = 0;
  // A tiled, mip-mapped half-float EXR texture of an RGB raster, written to `file`.
  virtual void write_texture(const Raster& image, const std::filesystem::path& file,
                             const std::string& colour_space) = 0;
  virtual std::unique_ptr<TextureCache> texture_cache(float max_memory_mb) = 0;
  virtual std::string version() = 0;  // OpenImageIO's, e.g. "2.4.7"
};

// The plugin failed to load: what() says where it was looked for.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Encodes `image` (Codec::encode, the format from the extension) and writes it atomically (a
// temporary beside `path`, renamed over it). Throws PluginError, or std::runtime_error naming
// `path`.
void write_file(const std::filesystem::path& path, const Raster& image, Depth depth,
                const Attributes& attributes = {});

// Loads the plugin on first use (thread-safe): $LIONDANCE_OIIO_PLUGIN if set, else
// <executable's folder>/../lib/liondance/liondance-oiio.so, else the build tree's. Throws
// PluginError.
Codec& codec();

// Whether this process has loaded the plugin (tests check that rendering EXRs does not).
bool loaded();

// Bumped whenever Codec changes, so that a stale plugin is refused rather than miscalled.
inline constexpr int kAbiVersion = 1;

}  // namespace liondance::image_io
