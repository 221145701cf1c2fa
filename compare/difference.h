#pragma once
// The numeric comparison of OpenImageIO's idiff: per-channel absolute errors against warn and
// fail thresholds, a percentage of pixels allowed over them, and hard limits for any one pixel.

#include <cstddef>
#include <limits>
#include <string>

#include "compare/image.h"

namespace liondance::compare {

// Ordered from best to worst; the values are the exit codes of `liondance compare` (and idiff).
enum class Verdict { kPass = 0, kWarning = 1, kFailure = 2 };

const char* verdict_name(Verdict verdict);  // "PASS", "WARNING", "FAILURE"
inline Verdict worst(Verdict a, Verdict b) {
  return int(a) >= int(b) ? a : b;
}

struct Thresholds {
  // A sample fails when |test - ref| > fail and, if fail_relative > 0, also
  // |test - ref| / ((|test| + |ref|) / 2) > fail_relative (idiff's definition). Same for warn.
  double fail = 1e-6;
  double fail_percent = 0.0;  // FAILURE when more than this percentage of pixels fail
  double hard_fail = std::numeric_limits<double>::infinity();  // ... or any error exceeds this
  double fail_relative = 0.0;
  double warn = 1e-6;
  double warn_percent = 0.0;
  double hard_warn = std::numeric_limits<double>::infinity();
  double warn_relative = 0.0;
};

struct DifferenceResult {
  Verdict verdict = Verdict::kPass;
  std::string problem;  // why the images could not be compared (size, channels); FAILURE then
  std::size_t pixels = 0;
  // Over all samples (pixels x channels); PSNR = 20 log10(1 / rms), peak 1, +inf when equal.
  double mean_error = 0.0;
  double rms_error = 0.0;
  double psnr = std::numeric_limits<double>::infinity();
  double max_error = 0.0;
  int max_x = -1, max_y = -1, max_channel = -1;  // where max_error is (-1 when all equal)
  std::size_t warn_pixels = 0;                   // pixels with any channel over the warn criterion
  std::size_t fail_pixels = 0;
  double warn_pixel_percent = 0.0;
  double fail_pixel_percent = 0.0;
};

// The error of one sample: |t - r|; 0 when bit-identical (also equal infinities and the same
// NaN); +inf when a NaN meets anything else. An infinite error always fails.
double sample_error(float test, float reference);

// Compares by channel index, like idiff. A size or channel-count mismatch is a FAILURE with
// `problem` set and no metrics.
DifferenceResult compare_values(const Image& test, const Image& reference,
                                const Thresholds& thresholds);

}  // namespace liondance::compare
