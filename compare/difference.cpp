#include "compare/difference.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace liondance::compare {

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kWarning:
      return "WARNING";
    case Verdict::kFailure:
      return "FAILURE";
  }
  return "FAILURE";
}

double sample_error(float test, float reference) {
  if (std::bit_cast<std::uint32_t>(test) == std::bit_cast<std::uint32_t>(reference)) return 0.0;
  if (std::isnan(test) || std::isnan(reference)) return INFINITY;
  return std::fabs(double(test) - double(reference));  // +inf for inf against finite
}

namespace {

// idiff's test: over the absolute threshold and, when one is given, the relative one too.
bool exceeds(double error, float test, float reference, double absolute, double relative) {
  if (std::isinf(error)) return true;
  if (!(error > absolute)) return false;
  if (relative <= 0.0) return true;
  const double mean = 0.5 * (std::fabs(double(test)) + std::fabs(double(reference)));
  return error > relative * mean;  // error / mean > relative, without dividing by zero
}

// More than `percent` of `total`, compared without rounding: count * 100 > percent * total.
bool over_percent(std::size_t count, double percent, std::size_t total) {
  return double(count) * 100.0 > percent * double(total);
}

}  // namespace

DifferenceResult compare_values(const Image& test, const Image& reference,
                                const Thresholds& thresholds) {
  DifferenceResult r;
  if (test.width != reference.width || test.height != reference.height) {
    r.verdict = Verdict::kFailure;
    r.problem = "size differs: " + std::to_string(test.width) + "x" + std::to_string(test.height) +
                " against " + std::to_string(reference.width) + "x" +
                std::to_string(reference.height);
    return r;
  }
  if (test.channel_count() != reference.channel_count()) {
    r.verdict = Verdict::kFailure;
    r.problem = "channel count differs: " + std::to_string(test.channel_count()) + " against " +
                std::to_string(reference.channel_count());
    return r;
  }

  // Accumulate errors per sample; a pixel warns or fails when any of its channels does
  const int nc = test.channel_count();
  r.pixels = test.pixel_count();
  double sum = 0.0, sum_squares = 0.0;
  for (int y = 0; y < test.height; ++y)
    for (int x = 0; x < test.width; ++x) {
      bool warns = false, fails = false;
      for (int c = 0; c < nc; ++c) {
        const float t = test.at(x, y, c), ref = reference.at(x, y, c);
        const double e = sample_error(t, ref);
        sum += e;
        sum_squares += e * e;
        if (e > r.max_error) {
          r.max_error = e;
          r.max_x = x;
          r.max_y = y;
          r.max_channel = c;
        }
        warns = warns || exceeds(e, t, ref, thresholds.warn, thresholds.warn_relative);
        fails = fails || exceeds(e, t, ref, thresholds.fail, thresholds.fail_relative);
      }
      r.warn_pixels += warns ? 1 : 0;
      r.fail_pixels += fails ? 1 : 0;
    }
  const double samples = double(r.pixels) * nc;
  r.mean_error = sum / samples;
  r.rms_error = std::sqrt(sum_squares / samples);
  r.psnr = r.rms_error > 0.0 ? 20.0 * std::log10(1.0 / r.rms_error) : INFINITY;
  r.warn_pixel_percent = 100.0 * double(r.warn_pixels) / double(r.pixels);
  r.fail_pixel_percent = 100.0 * double(r.fail_pixels) / double(r.pixels);

  // idiff's order: failure first, then warning; an infinite error fails even with hardfail inf
  if (over_percent(r.fail_pixels, thresholds.fail_percent, r.pixels) ||
      r.max_error > thresholds.hard_fail || std::isinf(r.max_error))
    r.verdict = Verdict::kFailure;
  else if (over_percent(r.warn_pixels, thresholds.warn_percent, r.pixels) ||
           r.max_error > thresholds.hard_warn)
    r.verdict = Verdict::kWarning;
  return r;
}

}  // namespace liondance::compare
