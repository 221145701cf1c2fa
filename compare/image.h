#pragma once
// Images as the comparison sees them: float samples, named channels, interleaved, rows from the
// top. Files are read and written through OpenImageIO, which stays out of this header.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace liondance::compare {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;  // "R", "G", "B", "A", "variance.R", ...
  std::vector<float> pixels;          // width * height * channels.size()
  // True when the file held integer samples (PNG, JPEG, 8/16-bit TIFF): display-encoded values
  // in [0,1]. False for float files (EXR), which hold scene-linear Rec.709.
  bool display_referred = false;
  // The file's colour-space tag (oiio:ColorSpace, e.g. "ACEScg"); empty when it has none.
  std::string colour_space;

  int channel_count() const { return int(channels.size()); }
  std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
  float at(int x, int y, int c) const {
    return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * channels.size() +
                  std::size_t(c)];
  }
  // Index of the channel called `name`, or -1.
  int find_channel(std::string_view name) const;
};

// A file that cannot be opened or decoded; what() names the file.
class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The first subimage, all channels, as float. Throws ReadError.
Image read_image(const std::filesystem::path& path);

// A new image holding the channels `indices` of `image`, in that order.
Image select_channels(const Image& image, const std::vector<int>& indices);

// The sRGB OETF (linear to display-encoded) and its inverse, both on [0,1].
float srgb_encode(float linear);
float srgb_decode(float encoded);

// Turns scene-linear RGB (3 floats a pixel, in colour space `space`) into display-encoded
// values in place (an OCIO display/view, wired in by the command line); false when it cannot
// (an unknown space), and the plain sRGB encoding of Rec.709 is used instead.
using DisplayTransform = std::function<bool(std::vector<float>& rgb, const std::string& space)>;

// Display RGB (3 floats per pixel, in [0,1]) of what a viewer shows: display-referred images as
// they are, linear ones through `display` when given (and their space is tagged), else clamped
// to [0,1] and sRGB encoded. Uses the channels R,G,B when present,
// else the first three; a one- or two-channel image shows its first channel as grey.
std::vector<float> display_rgb(const Image& image, const DisplayTransform* display = nullptr);

// Shrinks to at most `max_width` pixels wide (aspect kept) by averaging each block, or taking its
// maximum when `max_pool` (so one bad pixel stays visible in a small diff image).
Image downscale(const Image& image, int max_width, bool max_pool = false);

// Writes 8 bits per channel in the format of the extension (.png, .jpg), values clamped to [0,1]
// and quantised as they are (no transform). Atomic (temporary + rename); throws
// std::runtime_error naming the file.
void write_8bit(const std::filesystem::path& path, int width, int height, int channels,
                const float* pixels);

// Writes a float EXR with the image's channel names, atomically.
void write_exr(const std::filesystem::path& path, const Image& image);

}  // namespace liondance::compare
