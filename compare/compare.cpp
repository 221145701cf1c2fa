#include "compare/compare.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "compare/html_report.h"
#include "core/atomic_file.h"

namespace liondance::compare {

namespace fs = std::filesystem;

namespace {

// Thumbnails and diff images in the sequence report are at most this wide.
constexpr int kThumbnailWidth = 320;
// The diff image shows |new - reference| scaled like Blender's render tests.
constexpr float kDiffScale = 16.0f;

// The variance from a separate file: its `layer.*` channels when it has them, else all of them.
Image variance_from_file(const Image& file, const std::string& layer) {
  std::pair<Image, Image> parts = split_layer(file, layer);
  return parts.second.channels.empty() ? file : std::move(parts.second);
}

Image rgb_image(std::vector<float> rgb, int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = {"R", "G", "B"};
  image.pixels = std::move(rgb);
  image.display_referred = true;
  return image;
}

// |new - reference| x 16 of the colour channels (R,G,B or the first three), NaN mismatches white.
Image diff_image(const Image& test, const Image& reference) {
  auto colour_channels = [](const Image& image) {
    std::vector<int> c = {image.find_channel("R"), image.find_channel("G"),
                          image.find_channel("B")};
    if (std::find(c.begin(), c.end(), -1) != c.end())
      for (int i = 0; i < 3; ++i)
        c[std::size_t(i)] = std::min(i, image.channel_count() - 1);
    return c;
  };
  const std::vector<int> tc = colour_channels(test), rc = colour_channels(reference);
  std::vector<float> rgb(test.pixel_count() * 3);
  for (int y = 0; y < test.height; ++y)
    for (int x = 0; x < test.width; ++x)
      for (std::size_t c = 0; c < 3; ++c) {
        const double e = sample_error(test.at(x, y, tc[c]), reference.at(x, y, rc[c]));
        rgb[(std::size_t(y) * std::size_t(test.width) + std::size_t(x)) * 3 + c] =
            float(std::min(1.0, e * kDiffScale));
      }
  return rgb_image(std::move(rgb), test.width, test.height);
}

void write_thumbnail(const fs::path& path, const Image& image, bool max_pool) {
  const Image small = downscale(image, kThumbnailWidth, max_pool);
  write_8bit(path, small.width, small.height, small.channel_count(), small.pixels.data());
}

bool is_exr(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".exr";
}

std::set<std::string> exr_names(const fs::path& dir) {
  std::error_code ec;
  std::set<std::string> names;
  fs::directory_iterator it(dir, ec), end;
  if (ec) throw ReadError("cannot list " + dir.string() + ": " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw ReadError("cannot list " + dir.string() + ": " + ec.message());
    if (it->is_regular_file(ec) && is_exr(it->path())) names.insert(it->path().filename().string());
  }
  return names;
}

}  // namespace

PairReport compare_images(const Image& test_image, const Image& reference,
                          const CompareOptions& options, const Image* variance,
                          const std::string& name) {
  PairReport r;
  // In statistical mode the variance layer is not part of the image (in either, as a renderer
  // may write it into every output)
  Image test_beauty, ref_beauty, ref_variance;
  if (options.statistical) {
    test_beauty = split_layer(test_image, options.variance_aov).first;
    std::tie(ref_beauty, ref_variance) = split_layer(reference, options.variance_aov);
  }
  const Image& test = options.statistical ? test_beauty : test_image;
  const Image& ref = options.statistical ? ref_beauty : reference;
  r.width = ref.width;
  r.height = ref.height;
  r.channels = ref.channels;

  r.difference = compare_values(test, ref, options.thresholds);
  r.verdict = r.difference.verdict;
  if (!r.difference.problem.empty()) return r;

  if (options.statistical) {
    Image var = variance ? *variance : ref_variance;
    if (var.channels.empty())
      throw std::invalid_argument("the reference has no \"" + options.variance_aov +
                                  ".*\" channels and no separate variance image was given");
    if (!options.samples_aov.empty()) {
      // Variance of single samples -> variance of test - reference: sigma^2 (1/n_t + 1/n_r).
      auto count_channel = [&](const Image& image) {
        for (std::size_t c = 0; c < image.channels.size(); ++c)
          if (image.channels[c] == options.samples_aov + ".Y" ||
              image.channels[c] == options.samples_aov)
            return int(c);
        return -1;
      };
      const int nt = count_channel(test), nr = count_channel(ref);
      if (nt < 0 || nr < 0 || var.width != ref.width || var.height != ref.height)
        throw std::invalid_argument("the test and the reference need a \"" + options.samples_aov +
                                    "\" sample-count channel (and the variance their size)");
      const std::size_t vc = var.channels.size();
      for (std::size_t i = 0; i < var.pixel_count(); ++i) {
        const float n_t = test.pixels[i * test.channels.size() + std::size_t(nt)];
        const float n_r = ref.pixels[i * ref.channels.size() + std::size_t(nr)];
        const float scale = (n_t > 0 ? 1.0f / n_t : 0.0f) + (n_r > 0 ? 1.0f / n_r : 0.0f);
        for (std::size_t c = 0; c < vc; ++c)
          var.pixels[i * vc + c] *= scale;
      }
    }
    Image p_values;
    r.statistical = statistical_test(test, ref, var, options.statistical_options, &p_values);
    r.verdict = r.statistical->verdict;  // replaces the thresholds' verdict
    if (r.verdict == Verdict::kFailure && !options.out_dir.empty()) {
      fs::create_directories(options.out_dir);
      const fs::path path = options.out_dir / (name + ".pvalue.exr");
      write_exr(path, p_values);
      r.written.push_back(path);
    }
  }

  if (options.flip) {
    // FLIP judges what a viewer sees: both images through the sRGB display transform
    const FlipResult f =
        flip(display_rgb(test, &options.display), display_rgb(ref, &options.display), ref.width,
             ref.height, options.flip_options);
    r.flip = f.stats;
    if (f.stats.mean > options.flip_fail) {
      r.flip_failed = true;
      r.verdict = Verdict::kFailure;
    }
    if (!options.flip_heatmap.empty()) {
      write_flip_heatmap(options.flip_heatmap, f);
      r.written.push_back(options.flip_heatmap);
    }
  }
  return r;
}

PairReport compare_files(const fs::path& test, const fs::path& reference,
                         const CompareOptions& options) {
  PairReport r;
  try {
    const Image t = read_image(test), ref = read_image(reference);
    std::optional<Image> variance;
    if (options.statistical && !options.ref_variance.empty())
      variance = variance_from_file(read_image(options.ref_variance), options.variance_aov);
    r = compare_images(t, ref, options, variance ? &*variance : nullptr, test.stem().string());
  } catch (const ReadError& e) {
    r.verdict = Verdict::kFailure;
    r.error = e.what();
  } catch (const std::invalid_argument& e) {
    r.verdict = Verdict::kFailure;
    r.error = e.what();
  }
  r.test = test;
  r.reference = reference;
  return r;
}

SequenceReport compare_sequences(const fs::path& test_dir, const fs::path& reference_dir,
                                 const CompareOptions& options, const fs::path& html) {
  SequenceReport report;
  report.html = html.empty() ? test_dir / "compare.html" : html;
  const std::set<std::string> tests = exr_names(test_dir), refs = exr_names(reference_dir);
  std::set<std::string> names = tests;
  names.insert(refs.begin(), refs.end());
  if (names.empty()) {
    report.verdict = Verdict::kFailure;
    report.error = "no frames to compare in " + test_dir.string() + " and " +
                   reference_dir.string() + " (no .exr files in either)";
  }

  // The report's images live in a folder beside it, linked relative to the page
  fs::path page_dir = report.html.parent_path();
  if (page_dir.empty()) page_dir = ".";
  const std::string images = report.html.stem().string() + "_images";
  fs::create_directories(page_dir / images);

  for (const std::string& name : names) {
    FrameReport f;
    f.name = name;
    f.pair.test = test_dir / name;
    f.pair.reference = reference_dir / name;
    if (!tests.contains(name) || !refs.contains(name)) {
      f.missing = true;
      f.pair.verdict = Verdict::kFailure;
      f.pair.error = "missing in " + (tests.contains(name) ? reference_dir : test_dir).string();
    } else {
      const std::string stem = fs::path(name).stem().string();
      try {
        const Image t = read_image(f.pair.test), ref = read_image(f.pair.reference);
        std::optional<Image> variance;
        if (options.statistical && !options.ref_variance.empty())
          variance =
              variance_from_file(read_image(options.ref_variance / name), options.variance_aov);
        CompareOptions frame = options;
        const std::string heatmap = images + "/" + stem + ".flip.png";
        frame.flip_heatmap = options.flip ? page_dir / heatmap : fs::path();
        PairReport pair = compare_images(t, ref, frame, variance ? &*variance : nullptr, stem);
        pair.test = f.pair.test;
        pair.reference = f.pair.reference;
        f.pair = std::move(pair);
        if (f.pair.flip) f.flip_image = heatmap;

        // Thumbnails through the display transform; the diff max-pooled so spikes stay visible
        f.new_image = images + "/" + stem + ".new.png";
        write_thumbnail(page_dir / f.new_image,
                        rgb_image(display_rgb(t, &options.display), t.width, t.height), false);
        f.reference_image = images + "/" + stem + ".ref.png";
        write_thumbnail(page_dir / f.reference_image,
                        rgb_image(display_rgb(ref, &options.display), ref.width, ref.height),
                        false);
        if (t.width == ref.width && t.height == ref.height) {
          f.diff_image = images + "/" + stem + ".diff.png";
          write_thumbnail(page_dir / f.diff_image, diff_image(t, ref), true);
        }
      } catch (const ReadError& e) {
        f.pair.verdict = Verdict::kFailure;
        f.pair.error = e.what();
      } catch (const std::invalid_argument& e) {
        f.pair.verdict = Verdict::kFailure;
        f.pair.error = e.what();
      }
    }
    report.verdict = worst(report.verdict, f.pair.verdict);
    report.frames.push_back(std::move(f));
  }
  write_file_atomically(report.html, html_report(report, test_dir, reference_dir, options));
  return report;
}

}  // namespace liondance::compare
