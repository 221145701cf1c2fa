#pragma once
// `liondance compare`: one test image against a reference (idiff thresholds, optionally FLIP and
// the statistical test), or two folders of frames matched by file name with an HTML report.

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "compare/difference.h"
#include "compare/flip.h"
#include "compare/image.h"
#include "compare/statistical.h"

namespace liondance::compare {

struct CompareOptions {
  Thresholds thresholds;
  bool flip = false;
  FlipOptions flip_options;
  double flip_fail = std::numeric_limits<double>::infinity();  // FAILURE when mean FLIP > this
  std::filesystem::path flip_heatmap;  // a single pair: write its FLIP heat map here
  // The statistical test decides instead of the thresholds. The variance comes from the
  // reference's layer `variance_aov` (variance.R, ...) or from `ref_variance`: a file for a pair,
  // a folder of same-named files for sequences.
  bool statistical = false;
  std::string variance_aov = "variance";
  std::filesystem::path ref_variance;
  // When set, the variance is of single samples (as liondance's `variance` AOV), not of the
  // mean. With n_t and n_r the test's and the reference's sample counts in this layer
  // ("samples": the channel samples.Y, or the channel of that name), the variance of
  // test - reference for independent renders is sigma^2 (1 / n_t + 1 / n_r).
  std::string samples_aov;
  StatisticalOptions statistical_options;
  std::filesystem::path out_dir;  // a failed statistical test writes <name>.pvalue.exr here
  // How linear images are shown (FLIP, thumbnails): the command line wires in the OCIO
  // display/view; unset, plain sRGB of Rec.709.
  DisplayTransform display;
};

struct PairReport {
  std::filesystem::path test, reference;
  Verdict verdict = Verdict::kPass;
  std::string error;  // input that could not be used (unreadable file, no variance): FAILURE
  int width = 0, height = 0;
  std::vector<std::string> channels;  // the channels compared
  DifferenceResult difference;
  std::optional<FlipStats> flip;
  bool flip_failed = false;  // mean FLIP over flip_fail
  std::optional<StatisticalResult> statistical;
  std::vector<std::filesystem::path> written;  // heat map, p-value image
};

// Compares loaded images. In statistical mode the `variance_aov` layer is taken off both images
// before comparing; `variance` (may be null) replaces the reference's;
// `name` names the p-value image. Throws std::invalid_argument for unusable statistical input
// and std::runtime_error when an output cannot be written.
PairReport compare_images(const Image& test, const Image& reference, const CompareOptions& options,
                          const Image* variance = nullptr, const std::string& name = "test");

// Reads both files (and options.ref_variance) and compares them. Never throws for bad input:
// it becomes a FAILURE with `error` naming the file.
PairReport compare_files(const std::filesystem::path& test, const std::filesystem::path& reference,
                         const CompareOptions& options);

struct FrameReport {
  std::string name;  // the file name both folders share
  PairReport pair;
  bool missing = false;  // absent from one folder (pair.error says which): FAILURE
  // Images written for the report, relative to its folder; empty when not written.
  std::string new_image, reference_image, diff_image, flip_image;
};

struct SequenceReport {
  Verdict verdict = Verdict::kPass;  // the worst frame's
  std::vector<FrameReport> frames;   // sorted by name
  // Why the sequence as a whole fails (no frame in either folder: nothing was compared, which
  // is no pass); empty otherwise.
  std::string error;
  std::filesystem::path html;
};

// Compares the EXR files of `test_dir` against same-named files in `reference_dir` and writes
// the HTML report (default test_dir/compare.html) with its images in a folder beside it
// (<report stem>_images/). Two folders without a frame are a FAILURE with `error` set. Throws
// ReadError when a folder cannot be listed.
SequenceReport compare_sequences(const std::filesystem::path& test_dir,
                                 const std::filesystem::path& reference_dir,
                                 const CompareOptions& options,
                                 const std::filesystem::path& html = {});

}  // namespace liondance::compare
