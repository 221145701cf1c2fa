#pragma once
// Multi-layer OpenEXR output of a rendered frame: scene-linear layers (beauty and AOVs) with the
// metadata compositors expect (chromaticities, colour-space name, camera matrices, sample count,
// render time, software, frame, free strings). Independent of the renderer's Film: a layer is a
// name, channel names and a pointer to interleaved floats. Layout: docs/colour-and-output.md.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/colour.h"

namespace liondance::render {

enum class PixelType { kHalf, kFloat };

// ZIP (lossless, per 16 scanlines), PIZ (lossless wavelet, good on noisy renders), DWAA (lossy
// DCT, per 32 scanlines; applied to colour layers only, see write_exr).
enum class Compression { kNone, kZip, kPiz, kDwaa };

// "none", "zip", "piz", "dwaa"; nullopt for anything else.
std::optional<Compression> parse_compression(const std::string& name);
const char* compression_name(Compression c);

struct ImageLayer {
  // "" for the beauty (channels R, G, B, A), else "albedo", "N", "P", "Z", "samples", ...
  // A channel is written as "<name>.<channel>", or as the bare channel when the name is empty
  // or the layer has one channel named like the layer ("Z" depth is the channel "Z").
  std::string name;
  std::vector<std::string> channels;
  PixelType type = PixelType::kFloat;
  // width * height * channels.size() floats, interleaved, rows from the top of the image.
  const float* data = nullptr;
  // Colour layers (beauty, albedo) may be compressed lossily; data layers never are.
  bool colour = false;
};

// Row-vector 4x4 matrices (points are row vectors times the matrix), as OpenEXR stores them.
using Matrix44 = std::array<std::array<float, 4>, 4>;

// OpenEXR's camera conventions: camera space is left-handed, +z forward, x right, y up; NDC
// (0,0) is the display window's top left, (1,1) its bottom right (after dividing by w).
struct ExrCamera {
  Matrix44 world_to_camera{};
  Matrix44 world_to_ndc{};
};

// Matrices of a pinhole camera at `eye` whose image x, image y (up) and viewing directions are
// the orthonormal world vectors `right`, `up`, `forward` (any world handedness), with the given
// vertical field of view and aspect ratio (width / height). NDC z is 0 at near_clip and 1 at
// far_clip.
ExrCamera exr_camera(const std::array<float, 3>& eye, const std::array<float, 3>& right,
                     const std::array<float, 3>& up, const std::array<float, 3>& forward,
                     float vertical_fov_radians, float aspect, float near_clip = 0.01f,
                     float far_clip = 1.0e4f);

struct ExrMetadata {
  Chromaticities chromaticities;  // of the working space the pixels are in
  std::string colour_space;       // its name, written as "oiio:ColorSpace" and "colorSpace"
  std::optional<ExrCamera> camera;
  int samples_per_pixel = 0;   // "liondance:samplesPerPixel", written when > 0
  double render_seconds = -1;  // "liondance:renderSeconds", written when >= 0
  std::optional<int> frame;    // "liondance:frame"
  std::string software;        // "software"; empty = "liondance <version>"
  std::vector<std::pair<std::string, std::string>> strings;  // free string attributes, verbatim
};

// Writes the layers to `path` atomically (a temporary beside it, renamed over it). One part
// holds every layer, except with DWAA: then colour layers go to the part "colour" (DWAA) and
// data layers to the part "data" (ZIP), so normals, depth and sample counts stay lossless.
// Half layers never hold Inf: values beyond +-65504 (the largest half, Inf included) are
// written as +-65504; the count of such values is returned. Throws std::invalid_argument for
// inconsistent layers and std::runtime_error naming the file when writing fails.
std::uint64_t write_exr(const std::filesystem::path& path, int width, int height,
                        std::span<const ImageLayer> layers, const ExrMetadata& metadata,
                        Compression compression = Compression::kZip);

// An EXR read back whole (all parts), for tests and comparisons.
struct ExrChannel {
  std::string name;  // full name ("N.X")
  PixelType type = PixelType::kFloat;
  int part = 0;
  std::vector<float> pixels;  // width * height, rows from the top
};

struct ExrImage {
  int width = 0, height = 0;
  std::vector<ExrChannel> channels;
  std::vector<Compression> part_compression;  // per part; methods we do not write read as kNone
  std::optional<Chromaticities> chromaticities;
  std::optional<ExrCamera> camera;
  std::vector<std::pair<std::string, std::string>> strings;  // every string attribute
  std::vector<std::pair<std::string, double>> numbers;       // every int, float, double one

  const ExrChannel* channel(const std::string& name) const;
  std::string string_attribute(const std::string& name) const;  // "" when absent
  std::optional<double> number_attribute(const std::string& name) const;
};

// Throws std::runtime_error naming the file when it cannot be read.
ExrImage read_exr(const std::filesystem::path& path);

}  // namespace liondance::render
