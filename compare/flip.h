#pragma once
// LDR-FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images", HPG 2020):
// a per-pixel perceptual error in [0,1] between two display-referred sRGB images, for an
// observer at a given number of pixels per degree of visual angle. docs/compare.md has the steps.

#include <array>
#include <filesystem>
#include <vector>

namespace liondance::compare {

// Pixels per degree for a viewer `distance_m` from a monitor `width_m` wide showing `width_px`.
double pixels_per_degree(double distance_m, double width_m, int width_px);

// The paper's default observer: 0.7 m from a 0.7 m wide 3840-pixel monitor (about 67 ppd).
double default_pixels_per_degree();

// The observers FLIP takes: its filters are 0.27 x ppd pixels wide, so a few hundred ppd
// already means kernels of hundreds of taps a pixel, and beyond 1000 the time and memory have
// no use; below 0.1 a pixel spans more than the widest filter.
inline constexpr double kMinPixelsPerDegree = 0.1;
inline constexpr double kMaxPixelsPerDegree = 1000.0;

struct FlipOptions {
  double pixels_per_degree = default_pixels_per_degree();
};

// The pooled error of a whole image.
struct FlipStats {
  double mean = 0.0;
  double weighted_median = 0.0;  // median with each value weighted by itself (FLIP's pooling)
  double max = 0.0;
  int max_x = -1, max_y = -1;
};

struct FlipResult {
  int width = 0, height = 0;
  std::vector<float> error;  // width * height values in [0,1], rows from the top
  FlipStats stats;
};

// `test` and `reference`: sRGB-encoded RGB in [0,1], 3 floats per pixel, rows from the top.
// Throws std::invalid_argument when the sizes do not match the buffers, or the pixels per degree
// are outside [kMinPixelsPerDegree, kMaxPixelsPerDegree].
FlipResult flip(const std::vector<float>& test, const std::vector<float>& reference, int width,
                int height, const FlipOptions& options = {});

// The heat map colour (sRGB-encoded RGB) of an error in [0,1]: black through purple and orange
// to pale yellow, like matplotlib's magma, from five control points.
std::array<float, 3> heatmap_colour(float error);

// Writes the error map through heatmap_colour as an 8-bit image (PNG by extension), atomically.
void write_flip_heatmap(const std::filesystem::path& path, const FlipResult& result);

}  // namespace liondance::compare
