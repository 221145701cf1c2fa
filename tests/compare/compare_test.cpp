// liondance compare: idiff thresholds on crafted image pairs, FLIP against values derived by
// hand, the statistical test on draws from a known distribution, sequence reports, and the real
// binary's exit codes.

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "compare/compare.h"
#include "compare/difference.h"
#include "compare/flip.h"
#include "compare/image.h"
#include "compare/statistical.h"
#include "tests/cli/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using namespace liondance::compare;
using liondance::cli_test::contains;
using liondance::cli_test::describe;
using liondance::cli_test::read_file;
using liondance::cli_test::Result;
using liondance::cli_test::run;
using liondance::cli_test::TempDir;

Image solid(int w, int h, std::vector<std::string> channels, float value) {
  Image image;
  image.width = w;
  image.height = h;
  image.channels = std::move(channels);
  image.pixels.assign(image.pixel_count() * image.channels.size(), value);
  return image;
}

float& at(Image& image, int x, int y, int c) {
  return image
      .pixels[(std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * image.channels.size() +
              std::size_t(c)];
}

// Written with OpenImageIO directly, so the tests do not trust compare's own writer.
void oiio_write_exr(const fs::path& path, const Image& image) {
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(image.width, image.height, image.channel_count(), OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channels;
  ASSERT_TRUE(out->open(path.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()));
  ASSERT_TRUE(out->close());
}

const std::vector<std::string> kRgb = {"R", "G", "B"};

// A smooth, textured test picture with edges: gradients and a checker of 8-pixel squares.
Image picture(int w, int h) {
  Image image = solid(w, h, kRgb, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float checker = ((x / 8 + y / 8) % 2) ? 0.6f : 0.15f;
      at(image, x, y, 0) = checker;
      at(image, x, y, 1) = 0.1f + 0.8f * float(x) / float(w);
      at(image, x, y, 2) = 0.1f + 0.8f * float(y) / float(h);
    }
  return image;
}

// Deterministic normal draws (splitmix64 + Box-Muller): the same on every machine and library.
struct Normal {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double(z >> 11) + 0.5) * 0x1.0p-53;
  }
  double operator()() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
};

// --- idiff thresholds ---

TEST(Difference, IdenticalImagesPass) {
  const Image a = picture(16, 8);
  const DifferenceResult r = compare_values(a, a, {});
  EXPECT_EQ(r.verdict, Verdict::kPass);
  EXPECT_EQ(r.max_error, 0.0);
  EXPECT_EQ(r.max_channel, -1);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(r.fail_pixels, 0u);
  EXPECT_EQ(r.pixels, 128u);
}

TEST(Difference, MeanRmsPsnrAndWhereTheMaxIs) {
  Image ref = solid(2, 1, {"Y"}, 0.5f), test = ref;
  at(test, 0, 0, 0) = 0.6f;  // error 0.1
  at(test, 1, 0, 0) = 0.2f;  // error 0.3
  const DifferenceResult r = compare_values(test, ref, {});
  EXPECT_NEAR(r.mean_error, 0.2, 1e-6);
  EXPECT_NEAR(r.rms_error, std::sqrt(0.05), 1e-6);
  EXPECT_NEAR(r.psnr, 20.0 * std::log10(1.0 / std::sqrt(0.05)), 1e-4);
  EXPECT_NEAR(r.max_error, 0.3, 1e-6);
  EXPECT_EQ(r.max_x, 1);
  EXPECT_EQ(r.max_y, 0);
  EXPECT_EQ(r.max_channel, 0);
  EXPECT_EQ(r.verdict, Verdict::kFailure);  // default fail 1e-6, failpercent 0
}

TEST(Difference, OnePixelOverHardfailFails) {
  Thresholds t;
  t.fail = t.warn = 1.0;  // no pixel fails or warns by the percentage rule
  t.hard_fail = 0.1;
  const Image ref = picture(32, 32);
  Image test = ref;
  at(test, 5, 7, 2) += 0.2f;
  const DifferenceResult r = compare_values(test, ref, t);
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_EQ(r.fail_pixels, 0u);
  EXPECT_EQ(r.max_x, 5);
  EXPECT_EQ(r.max_y, 7);
  EXPECT_EQ(r.max_channel, 2);
  at(test, 5, 7, 2) -= 0.15f;  // now 0.05 over the reference: under the hard limit
  EXPECT_EQ(compare_values(test, ref, t).verdict, Verdict::kPass);
}

TEST(Difference, OverWarnUnderFailWarns) {
  Thresholds t;
  t.warn = 0.01;
  t.fail = 0.1;
  const Image ref = picture(16, 16);
  Image test = ref;
  at(test, 3, 3, 1) += 0.05f;
  DifferenceResult r = compare_values(test, ref, t);
  EXPECT_EQ(r.verdict, Verdict::kWarning);
  EXPECT_EQ(r.warn_pixels, 1u);
  EXPECT_EQ(r.fail_pixels, 0u);
  t.hard_warn = 0.06;  // the one pixel is allowed by the percentage rule, then the hard limit
  t.warn_percent = 1.0;
  EXPECT_EQ(compare_values(test, ref, t).verdict, Verdict::kPass);
  t.hard_warn = 0.04;
  EXPECT_EQ(compare_values(test, ref, t).verdict, Verdict::kWarning);
}

TEST(Difference, FailpercentBoundaryOnBothSides) {
  // 1000 pixels, failpercent 1: 10 failing pixels are allowed, 11 are not
  Thresholds t;
  t.fail = 0.1;
  t.warn = 0.1;
  t.fail_percent = 1.0;
  t.warn_percent = 1.0;
  const Image ref = solid(40, 25, kRgb, 0.5f);
  Image test = ref;
  for (int i = 0; i < 10; ++i)
    at(test, i, 0, 0) = 0.9f;
  DifferenceResult r = compare_values(test, ref, t);
  EXPECT_EQ(r.fail_pixels, 10u);
  EXPECT_DOUBLE_EQ(r.fail_pixel_percent, 1.0);
  EXPECT_EQ(r.verdict, Verdict::kPass);
  at(test, 10, 0, 0) = 0.9f;
  r = compare_values(test, ref, t);
  EXPECT_EQ(r.fail_pixels, 11u);
  EXPECT_EQ(r.verdict, Verdict::kFailure);
}

TEST(Difference, SizeAndChannelMismatchFail) {
  const Image a = solid(8, 8, kRgb, 0.5f);
  DifferenceResult r = compare_values(a, solid(8, 7, kRgb, 0.5f), {});
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_TRUE(contains(r.problem, "8x8 against 8x7")) << r.problem;
  r = compare_values(a, solid(8, 8, {"R", "G", "B", "A"}, 0.5f), {});
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_TRUE(contains(r.problem, "channel count")) << r.problem;
}

TEST(Difference, NanFailsEvenWithLooseThresholds) {
  Thresholds t;
  t.fail = t.warn = 1e9;
  t.fail_percent = t.warn_percent = 100.0;  // hard_fail stays inf
  const Image ref = solid(4, 4, kRgb, 0.5f);
  Image test = ref;
  at(test, 2, 1, 0) = std::nanf("");
  DifferenceResult r = compare_values(test, ref, t);
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_TRUE(std::isinf(r.max_error));
  EXPECT_EQ(r.max_x, 2);
  EXPECT_EQ(r.max_y, 1);
  // The same NaN in both is no difference
  Image ref_nan = ref;
  at(ref_nan, 2, 1, 0) = std::nanf("");
  r = compare_values(test, ref_nan, {});
  EXPECT_EQ(r.verdict, Verdict::kPass);
  EXPECT_EQ(r.max_error, 0.0);
}

TEST(Difference, RelativeThresholdsNeedBothCriteria) {
  // 100 against 101: absolute error 1, relative 1 / 100.5 = 0.00995
  Image ref = solid(2, 1, {"Y"}, 100.0f), test = ref;
  at(test, 0, 0, 0) = 101.0f;
  at(ref, 1, 0, 0) = 0.001f;  // 0.001 against 0.002: relative 0.67 but absolute 0.001
  at(test, 1, 0, 0) = 0.002f;
  Thresholds t;
  t.fail = t.warn = 0.5;
  t.fail_relative = t.warn_relative = 0.02;
  DifferenceResult r = compare_values(test, ref, t);
  EXPECT_EQ(r.fail_pixels, 0u);
  EXPECT_EQ(r.verdict, Verdict::kPass);
  t.fail_relative = 0.005;  // now the large pixel fails, still not the small one
  r = compare_values(test, ref, t);
  EXPECT_EQ(r.fail_pixels, 1u);
  EXPECT_EQ(r.warn_pixels, 0u);
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  t.fail = 0.0001;  // with the relative criterion off, the absolute one fails both
  t.fail_relative = 0.0;
  EXPECT_EQ(compare_values(test, ref, t).fail_pixels, 2u);
}

// --- FLIP ---

TEST(Flip, DefaultObserverIs67PixelsPerDegree) {
  EXPECT_NEAR(default_pixels_per_degree(), 3840.0 * std::numbers::pi / 180.0, 1e-9);
  EXPECT_NEAR(default_pixels_per_degree(), 67.02, 0.01);
}

TEST(Flip, IdenticalImagesGiveZero) {
  const std::vector<float> rgb = display_rgb(picture(48, 32));
  const FlipResult f = flip(rgb, rgb, 48, 32);
  EXPECT_EQ(f.stats.mean, 0.0);
  EXPECT_EQ(f.stats.max, 0.0);
  EXPECT_EQ(f.stats.weighted_median, 0.0);
  ASSERT_EQ(f.error.size(), 48u * 32u);
}

TEST(Flip, BlackAgainstWhiteIsNearlyOne) {
  // By hand: HyAB(white, black) = 100 (L only); cmax = HyAB(green, blue)^0.7 = 203.3^0.7 = 41.3;
  // 100^0.7 = 25.1 is over 0.4 cmax, so 0.95 + (25.1 - 16.5) / (41.3 - 16.5) * 0.05 = 0.967;
  // flat images have no features, so that is the final error everywhere.
  const std::vector<float> white(32 * 32 * 3, 1.0f), black(32 * 32 * 3, 0.0f);
  const FlipResult f = flip(white, black, 32, 32);
  EXPECT_NEAR(f.stats.mean, 0.967, 0.003);
  EXPECT_NEAR(f.stats.max, f.stats.mean, 1e-5);
  EXPECT_NEAR(f.stats.weighted_median, f.stats.mean, 1e-5);
}

TEST(Flip, SmallBlurIsSmallAndErrorGrowsWithNoise) {
  const int w = 64, h = 64;
  const Image ref = picture(w, h);
  const std::vector<float> ref_rgb = display_rgb(ref);

  // A 3-tap box blur along x
  Image blurred = ref;
  for (int y = 0; y < h; ++y)
    for (int x = 1; x < w - 1; ++x)
      for (int c = 0; c < 3; ++c)
        at(blurred, x, y, c) = (ref.at(x - 1, y, c) + ref.at(x, y, c) + ref.at(x + 1, y, c)) / 3;
  const double blur = flip(display_rgb(blurred), ref_rgb, w, h).stats.mean;
  EXPECT_GT(blur, 0.0);
  EXPECT_LT(blur, 0.1);

  double previous = 0.0;
  for (double sigma : {0.01, 0.03, 0.1, 0.3}) {
    Normal noise{7};
    Image noisy = ref;
    for (float& v : noisy.pixels)
      v = std::max(0.0f, v + float(sigma * noise()));
    const FlipResult f = flip(display_rgb(noisy), ref_rgb, w, h);
    EXPECT_GT(f.stats.mean, previous) << "sigma " << sigma;
    EXPECT_LE(f.stats.max, 1.0);
    EXPECT_GE(f.stats.max, f.stats.weighted_median);
    previous = f.stats.mean;
  }
  EXPECT_GT(previous, 5 * blur);  // heavy noise is far worse than a slight blur
}

// Huge observers made kernels of ppd x 0.27 taps (1e9: an int overflow, inf: undefined): the
// range stops at 1000, where the kernels are still a few hundred taps.
TEST(Flip, PixelsPerDegreeStayInRange) {
  const Image a = picture(24, 16);
  std::vector<float> rgb(a.pixels.begin(), a.pixels.end());
  for (double ppd : {kMinPixelsPerDegree, 1.0, kMaxPixelsPerDegree})
    EXPECT_EQ(flip(rgb, rgb, 24, 16, {ppd}).stats.max, 0.0) << ppd;
  for (double ppd : {0.0, 0.05, 1000.5, 1e9, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN(), -1.0}) {
    try {
      flip(rgb, rgb, 24, 16, {ppd});
      ADD_FAILURE() << "accepted " << ppd;
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(contains(e.what(), "[0.1, 1000]")) << e.what();
    }
  }
}

TEST(Flip, HeatmapRunsDarkToBright) {
  auto luma = [](std::array<float, 3> c) {
    return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
  };
  float previous = -1.0f;
  for (int i = 0; i <= 20; ++i) {
    const float l = luma(heatmap_colour(float(i) / 20.0f));
    EXPECT_GT(l, previous) << i;
    previous = l;
  }
  EXPECT_LT(luma(heatmap_colour(0.0f)), 0.01f);
  EXPECT_GT(luma(heatmap_colour(1.0f)), 0.9f);
}

// --- statistical test ---

struct StatisticalPair {
  Image reference;  // R,G,B mean plus variance.R/G/B
  Image test;
};

// A reference with per-pixel variance, and a test image drawn from N(mean + bias sigma, var).
StatisticalPair statistical_pair(double bias_sigmas, std::uint64_t seed) {
  const int w = 64, h = 64;
  const Image mean = picture(w, h);
  StatisticalPair p;
  p.reference = solid(w, h, {"R", "G", "B", "variance.R", "variance.G", "variance.B"}, 0.0f);
  p.test = solid(w, h, kRgb, 0.0f);
  Normal normal{seed};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const float m = mean.at(x, y, c), var = 1e-4f * (1.0f + m);
        at(p.reference, x, y, c) = m;
        at(p.reference, x, y, c + 3) = var;
        at(p.test, x, y, c) = float(m + std::sqrt(double(var)) * (bias_sigmas + normal()));
      }
  return p;
}

TEST(Statistical, DrawFromTheReferencePassesBiasedFails) {
  CompareOptions o;
  o.statistical = true;
  StatisticalPair p = statistical_pair(0.0, 42);
  PairReport r = compare_images(p.test, p.reference, o);
  ASSERT_TRUE(r.statistical);
  EXPECT_EQ(r.verdict, Verdict::kPass);
  EXPECT_GE(r.statistical->accept_percent, 99.75);
  EXPECT_EQ(r.statistical->channels, kRgb);
  EXPECT_NEAR(r.statistical->pixel_alpha, 1.0 - std::pow(0.99, 1.0 / 4096.0), 1e-12);
  EXPECT_EQ(r.channels, kRgb);  // the variance layer is not compared as image channels
  r = compare_images(p.reference, p.reference, o);  // a test image with its own variance layer
  EXPECT_EQ(r.verdict, Verdict::kPass);
  EXPECT_EQ(r.channels, kRgb);

  TempDir dir;
  o.out_dir = dir / "out";
  p = statistical_pair(5.0, 42);
  r = compare_images(p.test, p.reference, o, nullptr, "biased");
  ASSERT_TRUE(r.statistical);
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_LT(r.statistical->accept_percent, 50.0);
  ASSERT_EQ(r.written.size(), 1u);
  const Image p_values = read_image(dir / "out" / "biased.pvalue.exr");
  EXPECT_EQ(p_values.width, 64);
  EXPECT_EQ(p_values.channel_count(), 3);
  std::size_t accepted = 0;  // the image agrees with the count: all channels at or over alpha
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      accepted += p_values.at(x, y, 0) >= r.statistical->pixel_alpha &&
                  p_values.at(x, y, 1) >= r.statistical->pixel_alpha &&
                  p_values.at(x, y, 2) >= r.statistical->pixel_alpha;
  EXPECT_EQ(accepted, r.statistical->accepted);
}

TEST(Statistical, SeparateVarianceFileAndMissingVariance) {
  TempDir dir;
  const StatisticalPair p = statistical_pair(0.0, 3);
  const auto [mean, variance] = split_layer(p.reference, "variance");
  oiio_write_exr(dir / "test.exr", p.test);
  oiio_write_exr(dir / "mean.exr", mean);
  oiio_write_exr(dir / "variance.exr", variance);  // plain R,G,B channels
  CompareOptions o;
  o.statistical = true;
  PairReport r = compare_files(dir / "test.exr", dir / "mean.exr", o);
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_TRUE(contains(r.error, "variance")) << r.error;
  o.ref_variance = dir / "variance.exr";
  r = compare_files(dir / "test.exr", dir / "mean.exr", o);
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.error;
  ASSERT_TRUE(r.statistical);
  EXPECT_GE(r.statistical->accept_percent, 99.75);
}

// A renderer's variance AOV is per sample: with --samples-aov the test divides it by the
// sample counts, sigma^2 (1/n_t + 1/n_r). Per-sample variance v, test mean of n_t = 16 samples:
// a test drawn from N(mean, v (1/16 + 1/256)) passes; read as a variance of the mean (no
// samples-aov), the same image fails; and a 5-sigma bias fails either way.
TEST(Statistical, PerSampleVarianceIsDividedByTheSampleCounts) {
  const int w = 48, h = 48;
  const Image mean = picture(w, h);
  auto make = [&](double bias, bool per_sample_reference) {
    StatisticalPair p;
    p.reference =
        solid(w, h, {"R", "G", "B", "samples.Y", "variance.R", "variance.G", "variance.B"}, 0.0f);
    p.test = solid(w, h, {"R", "G", "B", "samples.Y"}, 0.0f);
    Normal normal{7};
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        at(p.reference, x, y, 3) = 256.0f;
        at(p.test, x, y, 3) = 16.0f;
        for (int c = 0; c < 3; ++c) {
          const float m = mean.at(x, y, c), v = 0.05f * (1.0f + m);  // per sample
          const double sd = std::sqrt(double(v) * (1.0 / 16 + 1.0 / 256));
          at(p.reference, x, y, c) = m;
          at(p.reference, x, y, c + 4) = per_sample_reference ? v : v / 256.0f;
          at(p.test, x, y, c) = float(m + sd * (bias + normal()));
        }
      }
    return p;
  };
  CompareOptions o;
  o.statistical = true;
  o.samples_aov = "samples";
  StatisticalPair p = make(0.0, true);
  PairReport r = compare_images(p.test, p.reference, o);
  ASSERT_TRUE(r.statistical) << r.error;
  EXPECT_EQ(r.verdict, Verdict::kPass);
  EXPECT_GE(r.statistical->accept_percent, 99.75);
  o.samples_aov.clear();
  p = make(0.0, false);  // the reference holds the variance of its own 256-sample mean only
  r = compare_images(p.test, p.reference, o);
  EXPECT_EQ(r.verdict, Verdict::kFailure) << "the test's own noise is far larger";
  o.samples_aov = "samples";
  p = make(5.0, true);
  r = compare_images(p.test, p.reference, o);
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  o.samples_aov = "counts";
  p = make(0.0, true);
  EXPECT_THROW(compare_images(p.test, p.reference, o), std::invalid_argument);
}

// --- files, sequences, the binary ---

TEST(Files, UnreadableInputIsAFailureNamingTheFile) {
  TempDir dir;
  oiio_write_exr(dir / "a.exr", picture(8, 8));
  liondance::cli_test::write_file(dir / "broken.exr", "not an image");
  PairReport r = compare_files(dir / "a.exr", dir / "missing.exr", {});
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_TRUE(contains(r.error, "missing.exr")) << r.error;
  r = compare_files(dir / "broken.exr", dir / "a.exr", {});
  EXPECT_EQ(r.verdict, Verdict::kFailure);
  EXPECT_TRUE(contains(r.error, "broken.exr")) << r.error;
}

TEST(Files, PngIsDisplayReferredExrIsLinear) {
  TempDir dir;
  const Image linear = solid(4, 2, kRgb, 0.5f);
  oiio_write_exr(dir / "a.exr", linear);
  {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("a.png");
    OIIO::ImageSpec spec(4, 2, 3, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out->open((dir / "a.png").string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, linear.pixels.data()));
    ASSERT_TRUE(out->close());
  }
  const Image exr = read_image(dir / "a.exr"), png = read_image(dir / "a.png");
  EXPECT_FALSE(exr.display_referred);
  EXPECT_TRUE(png.display_referred);
  // Linear 0.5 is shown as sRGB 0.735; the PNG's 0.5 (128/255) is shown as it is
  EXPECT_NEAR(display_rgb(exr)[0], 0.7354f, 1e-3f);
  EXPECT_NEAR(display_rgb(png)[0], 128.0f / 255.0f, 1e-6f);
}

TEST(Files, DownscaleAveragesOrKeepsThePeak) {
  Image image = solid(640, 4, {"Y"}, 0.0f);
  at(image, 3, 1, 0) = 1.0f;
  const Image mean = downscale(image, 320), peak = downscale(image, 320, true);
  ASSERT_EQ(mean.width, 320);
  ASSERT_EQ(mean.height, 2);
  EXPECT_FLOAT_EQ(mean.at(1, 0, 0), 0.25f);  // the 2x2 block holding (3, 1)
  EXPECT_FLOAT_EQ(peak.at(1, 0, 0), 1.0f);
  EXPECT_FLOAT_EQ(peak.at(2, 0, 0), 0.0f);
}

TEST(Sequence, HtmlRowPerFrameAndMissingFrames) {
  TempDir dir;
  fs::create_directories(dir / "new");
  fs::create_directories(dir / "ref");
  const Image frame = picture(40, 24);
  Image changed = frame;
  at(changed, 20, 10, 0) += 0.05f;
  oiio_write_exr(dir / "new" / "f0001.exr", frame);
  oiio_write_exr(dir / "ref" / "f0001.exr", frame);
  oiio_write_exr(dir / "new" / "f0002.exr", changed);
  oiio_write_exr(dir / "ref" / "f0002.exr", frame);
  oiio_write_exr(dir / "new" / "f0003.exr", frame);  // no reference
  oiio_write_exr(dir / "ref" / "f0004.exr", frame);  // no new frame
  liondance::cli_test::write_file(dir / "new" / "notes.txt", "not a frame");

  CompareOptions o;
  o.thresholds.warn = 0.01;
  o.thresholds.fail = 0.1;
  o.flip = true;
  const SequenceReport s = compare_sequences(dir / "new", dir / "ref", o);
  ASSERT_EQ(s.frames.size(), 4u);
  EXPECT_EQ(s.verdict, Verdict::kFailure);
  EXPECT_EQ(s.frames[0].pair.verdict, Verdict::kPass);
  EXPECT_EQ(s.frames[1].pair.verdict, Verdict::kWarning);
  EXPECT_TRUE(s.frames[2].missing);
  EXPECT_TRUE(contains(s.frames[2].pair.error, "ref")) << s.frames[2].pair.error;
  EXPECT_TRUE(s.frames[3].missing);
  EXPECT_EQ(s.frames[3].pair.verdict, Verdict::kFailure);
  EXPECT_EQ(s.html, dir / "new" / "compare.html");

  const std::string html = read_file(s.html);
  std::size_t rows = 0;
  for (std::size_t pos = html.find("<tr class=\"frame"); pos != std::string::npos;
       pos = html.find("<tr class=\"frame", pos + 1))
    ++rows;
  EXPECT_EQ(rows, 4u);
  EXPECT_TRUE(contains(html, "f0003.exr"));
  EXPECT_TRUE(contains(html, "missing in"));
  EXPECT_TRUE(contains(html, ".swap:hover .ref"));  // the hover flip is in the page itself
  EXPECT_TRUE(contains(html, "compare_images/f0002.diff.png"));

  // The identical frame's diff is black, the changed frame's shows its pixel (x16, max-pooled)
  const Image diff1 = read_image(dir / "new" / "compare_images" / "f0001.diff.png");
  const Image diff2 = read_image(dir / "new" / "compare_images" / "f0002.diff.png");
  float max1 = 0.0f, max2 = 0.0f;
  for (float v : diff1.pixels)
    max1 = std::max(max1, v);
  for (float v : diff2.pixels)
    max2 = std::max(max2, v);
  EXPECT_EQ(max1, 0.0f);
  EXPECT_NEAR(max2, 0.8f, 0.01f);  // 0.05 x 16
  EXPECT_TRUE(fs::exists(dir / "new" / "compare_images" / "f0001.new.png"));
  EXPECT_TRUE(fs::exists(dir / "new" / "compare_images" / "f0002.ref.png"));
  EXPECT_TRUE(fs::exists(dir / "new" / "compare_images" / "f0002.flip.png"));
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "new" / "compare_images"))
    EXPECT_FALSE(contains(e.path().filename().string(), ".tmp")) << e.path();  // all renamed
}

TEST(Cli, ExitCodesFollowIdiff) {
  TempDir dir;
  const Image ref = picture(16, 16);
  Image warn = ref, fail = ref;
  at(warn, 1, 1, 0) += 0.05f;
  at(fail, 1, 1, 0) += 0.5f;
  oiio_write_exr(dir / "ref.exr", ref);
  oiio_write_exr(dir / "warn.exr", warn);
  oiio_write_exr(dir / "fail.exr", fail);
  const std::vector<std::string> t = {"--warn", "0.01", "--fail", "0.1"};
  auto compare = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "compare");
    args.insert(args.end(), t.begin(), t.end());
    return run(dir.path(), args);
  };

  Result r = compare({"ref.exr", "ref.exr"});
  EXPECT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "PASS")) << r.out;
  r = compare({"warn.exr", "ref.exr"});
  EXPECT_EQ(r.code, 1) << describe(r);
  EXPECT_TRUE(contains(r.out, "WARNING")) << r.out;
  r = compare({"fail.exr", "ref.exr", "--json", "--flip", "--flip-heatmap", "heat.png"});
  EXPECT_EQ(r.code, 2) << describe(r);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("result"), "FAILURE");
  EXPECT_NEAR(j.at("max_error").get<double>(), 0.5, 1e-6);
  EXPECT_EQ(j.at("max_pixel").at("channel"), "R");
  EXPECT_GT(j.at("flip").at("max").get<double>(), 0.0);
  const Image heat = read_image(dir / "heat.png");
  EXPECT_EQ(heat.width, 16);
  EXPECT_TRUE(heat.display_referred);

  r = compare({"nothere.exr", "ref.exr"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "nothere.exr")) << describe(r);
  r = compare({"ref.exr", "ref.exr", "--fail", "-1"});
  EXPECT_EQ(r.code, 2) << describe(r);
}

TEST(Sequence, TwoEmptyFoldersAreAFailure) {
  TempDir dir;
  fs::create_directories(dir / "new");
  fs::create_directories(dir / "ref");
  liondance::cli_test::write_file(dir / "new" / "notes.txt", "not a frame");
  const SequenceReport s = compare_sequences(dir / "new", dir / "ref", CompareOptions{});
  EXPECT_EQ(s.verdict, Verdict::kFailure);
  EXPECT_TRUE(s.frames.empty());
  EXPECT_TRUE(contains(s.error, "no frames to compare in " + (dir / "new").string() + " and " +
                                    (dir / "ref").string()))
      << s.error;
  EXPECT_TRUE(contains(read_file(s.html), "no frames to compare"));
}

TEST(Cli, EmptyFoldersAndObserversOutOfRangeExit2) {
  TempDir dir;
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  Result r = run(dir.path(), {"compare", "a", "b"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "no frames to compare in a and b")) << describe(r);
  EXPECT_TRUE(contains(r.out, "FAILURE")) << describe(r);
  r = run(dir.path(), {"compare", "a", "b", "--json"});
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_EQ(nlohmann::json::parse(r.out).at("result"), "FAILURE");

  oiio_write_exr(dir / "x.exr", picture(8, 8));
  for (const char* ppd : {"1e9", "inf", "nan", "0", "1001"}) {
    r = run(dir.path(), {"compare", "x.exr", "x.exr", "--flip", "--flip-ppd", ppd});
    EXPECT_EQ(r.code, 2) << ppd << "\n" << describe(r);
    EXPECT_TRUE(contains(r.err, "--flip-ppd must be a number in [0.1, 1000]")) << describe(r);
  }
  r = run(dir.path(), {"compare", "x.exr", "x.exr", "--flip", "--flip-ppd", "1000"});
  EXPECT_EQ(r.code, 0) << describe(r);
}

TEST(Cli, SequenceExitCodeIsTheWorstFrame) {
  TempDir dir;
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  const Image frame = picture(16, 16);
  Image warn = frame;
  at(warn, 2, 2, 1) += 0.05f;
  oiio_write_exr(dir / "a" / "x1.exr", frame);
  oiio_write_exr(dir / "b" / "x1.exr", frame);
  oiio_write_exr(dir / "a" / "x2.exr", warn);
  oiio_write_exr(dir / "b" / "x2.exr", frame);
  Result r = run(dir.path(),
                 {"compare", "a", "b", "--warn", "0.01", "--fail", "0.1", "--html", "report.html"});
  EXPECT_EQ(r.code, 1) << describe(r);
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "report_images" / "x2.diff.png"));
  EXPECT_TRUE(contains(r.out, "WARNING  x2.exr")) << r.out;
}

}  // namespace
