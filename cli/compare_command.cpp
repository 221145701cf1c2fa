// liondance compare TEST REF: idiff-style image comparison (optionally FLIP and a statistical
// test), or two folders of frames with an HTML report. Exit 0 PASS, 1 WARNING, 2 FAILURE (bad
// input is a FAILURE too), like idiff; docs/compare.md.

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "compare/compare.h"
#include "compare/html_report.h"
#include "render/colour.h"
#include "render/preview.h"

namespace liondance::cli {

namespace {

namespace fs = std::filesystem;
using compare::format_number;
using compare::Verdict;

struct CompareArgs {
  std::string test, reference;
  compare::CompareOptions options;
  std::string flip_heatmap, html, out_dir, ref_variance, ocio;
  bool json = false;
};

// JSON has no infinity: a PSNR of identical images (or an infinite error) becomes null.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

nlohmann::json pair_json(const compare::PairReport& p) {
  nlohmann::json j = {{"test", p.test.string()},
                      {"reference", p.reference.string()},
                      {"result", compare::verdict_name(p.verdict)},
                      {"exit_code", int(p.verdict)}};
  if (!p.error.empty()) {
    j["error"] = p.error;
    return j;
  }
  const compare::DifferenceResult& d = p.difference;
  j["width"] = p.width;
  j["height"] = p.height;
  j["channels"] = p.channels;
  if (!d.problem.empty()) {
    j["error"] = d.problem;
    return j;
  }
  j["mean_error"] = number(d.mean_error);
  j["rms_error"] = number(d.rms_error);
  j["psnr"] = number(d.psnr);
  j["max_error"] = number(d.max_error);
  j["max_pixel"] = {{"x", d.max_x},
                    {"y", d.max_y},
                    {"channel", d.max_channel >= 0 ? p.channels[std::size_t(d.max_channel)] : ""}};
  j["warn"] = {{"pixels", d.warn_pixels}, {"percent", d.warn_pixel_percent}};
  j["fail"] = {{"pixels", d.fail_pixels}, {"percent", d.fail_pixel_percent}};
  if (p.flip)
    j["flip"] = {{"mean", p.flip->mean},
                 {"weighted_median", p.flip->weighted_median},
                 {"max", p.flip->max},
                 {"max_pixel", {{"x", p.flip->max_x}, {"y", p.flip->max_y}}},
                 {"failed", p.flip_failed}};
  if (p.statistical) {
    const compare::StatisticalResult& s = *p.statistical;
    j["statistical"] = {{"result", compare::verdict_name(s.verdict)},
                        {"channels", s.channels},
                        {"accepted_pixels", s.accepted},
                        {"accept_percent", s.accept_percent},
                        {"pixel_alpha", s.pixel_alpha},
                        {"min_p_value", s.min_p_value},
                        {"min_p_pixel", {{"x", s.min_p_x}, {"y", s.min_p_y}}}};
  }
  nlohmann::json written = nlohmann::json::array();
  for (const fs::path& w : p.written)
    written.push_back(w.string());
  j["written"] = written;
  return j;
}

void print_pair(const compare::PairReport& p, const compare::CompareOptions& o) {
  std::cout << "Comparing \"" << p.test.string() << "\" and \"" << p.reference.string() << "\"\n";
  if (!p.error.empty()) {
    std::cerr << "liondance compare: " << p.error << "\n";
    return;
  }
  const compare::DifferenceResult& d = p.difference;
  if (!d.problem.empty()) {
    std::cout << "  " << d.problem << "\n";
    return;
  }
  std::cout << "  Mean error = " << format_number(d.mean_error) << "\n"
            << "  RMS error = " << format_number(d.rms_error) << "\n"
            << "  Peak SNR = " << format_number(d.psnr) << " dB\n"
            << "  Max error = " << format_number(d.max_error);
  if (d.max_channel >= 0)
    std::cout << " @ (" << d.max_x << ", " << d.max_y << ", "
              << p.channels[std::size_t(d.max_channel)] << ")";
  std::cout << "\n";
  if (!p.statistical)  // the statistical test replaces the thresholds
    std::cout << "  " << d.warn_pixels << " pixels (" << format_number(d.warn_pixel_percent)
              << "%) over warn " << format_number(o.thresholds.warn) << "\n  " << d.fail_pixels
              << " pixels (" << format_number(d.fail_pixel_percent) << "%) over fail "
              << format_number(o.thresholds.fail) << "\n";
  if (p.flip)
    std::cout << "  FLIP: mean " << format_number(p.flip->mean) << ", weighted median "
              << format_number(p.flip->weighted_median) << ", max " << format_number(p.flip->max)
              << " @ (" << p.flip->max_x << ", " << p.flip->max_y << ")"
              << (p.flip_failed ? " (mean over --flip-fail)" : "") << "\n";
  if (p.statistical)
    std::cout << "  Statistical: " << format_number(p.statistical->accept_percent)
              << "% of pixels accept (per-pixel alpha " << format_number(p.statistical->pixel_alpha)
              << ", smallest p " << format_number(p.statistical->min_p_value) << " @ ("
              << p.statistical->min_p_x << ", " << p.statistical->min_p_y << "))\n";
  for (const fs::path& w : p.written)
    std::cout << "  wrote " << w.string() << "\n";
}

bool valid_threshold(double v) {
  return v >= 0.0;
}  // false for NaN too

int run_compare(CompareArgs& args) {
  compare::CompareOptions& o = args.options;
  const compare::Thresholds& t = o.thresholds;
  for (double v : {t.fail, t.fail_percent, t.hard_fail, t.fail_relative, t.warn, t.warn_percent,
                   t.hard_warn, t.warn_relative, o.flip_fail})
    if (!valid_threshold(v)) {
      std::cerr << "liondance compare: thresholds must be non-negative numbers\n";
      return kExitBadInput;
    }
  const double ppd = o.flip_options.pixels_per_degree;
  if (!(ppd >= compare::kMinPixelsPerDegree && ppd <= compare::kMaxPixelsPerDegree)) {
    std::cerr << "liondance compare: --flip-ppd must be a number in ["
              << format_number(compare::kMinPixelsPerDegree) << ", "
              << format_number(compare::kMaxPixelsPerDegree) << "] (pixels per degree), got "
              << format_number(ppd) << "\n";
    return kExitBadInput;
  }
  if (!(o.statistical_options.alpha > 0.0 && o.statistical_options.alpha < 1.0)) {
    std::cerr << "liondance compare: --alpha must be in (0, 1)\n";
    return kExitBadInput;
  }
  // Linear images are shown (FLIP, thumbnails) through the OCIO display/view the previews use,
  // from the colour space their files are tagged with.
  std::shared_ptr<render::ColourConfig> colour;
  try {
    colour = std::make_shared<render::ColourConfig>(render::ColourConfig::load(args.ocio));
  } catch (const std::exception& e) {
    std::cerr << "liondance compare: --ocio: " << e.what() << "\n";
    return kExitBadInput;
  }
  const render::PreviewView view = render::resolve_preview_view(*colour);
  o.display = [colour, view](std::vector<float>& rgb, const std::string& space) {
    if (colour->colour_space(space).empty()) return false;
    try {
      colour->apply_display_view(rgb.data(), rgb.size() / 3, 3, space, view.display, view.view);
    } catch (const std::exception&) {
      return false;
    }
    return true;
  };
  o.flip_heatmap = args.flip_heatmap;
  o.out_dir = args.out_dir;
  o.ref_variance = args.ref_variance;
  // Asking for a FLIP output or threshold implies computing FLIP
  o.flip = o.flip || !args.flip_heatmap.empty() || std::isfinite(o.flip_fail);

  std::error_code ec;
  const bool test_dir = fs::is_directory(args.test, ec),
             ref_dir = fs::is_directory(args.reference, ec);
  if (test_dir != ref_dir) {
    std::cerr << "liondance compare: " << (test_dir ? args.test : args.reference)
              << " is a folder but " << (test_dir ? args.reference : args.test)
              << " is not: compare two images or two folders\n";
    return kExitBadInput;
  }

  if (!test_dir) {
    const compare::PairReport p = compare::compare_files(args.test, args.reference, o);
    if (args.json) {
      if (!p.error.empty()) std::cerr << "liondance compare: " << p.error << "\n";
      std::cout << pair_json(p).dump(2) << "\n";
    } else {
      print_pair(p, o);
      std::cout << compare::verdict_name(p.verdict) << "\n";
    }
    return int(p.verdict);
  }

  // Two folders: frames matched by name, one HTML report
  if (!o.flip_heatmap.empty()) {
    std::cerr << "liondance compare: --flip-heatmap names one file; with folders the report "
                 "holds a heat map per frame (use --flip)\n";
    return kExitBadInput;
  }
  const compare::SequenceReport s =
      compare::compare_sequences(args.test, args.reference, o, args.html);
  if (!s.error.empty()) std::cerr << "liondance compare: " << s.error << "\n";
  if (args.json) {
    nlohmann::json frames = nlohmann::json::array();
    for (const compare::FrameReport& f : s.frames) {
      nlohmann::json j = pair_json(f.pair);
      j["frame"] = f.name;
      j["missing"] = f.missing;
      frames.push_back(std::move(j));
    }
    nlohmann::json j = {{"result", compare::verdict_name(s.verdict)},
                        {"exit_code", int(s.verdict)},
                        {"html", s.html.string()},
                        {"frames", frames}};
    if (!s.error.empty()) j["error"] = s.error;
    std::cout << j.dump(2) << "\n";
  } else {
    for (const compare::FrameReport& f : s.frames) {
      std::cout << compare::verdict_name(f.pair.verdict) << "  " << f.name;
      if (!f.pair.error.empty())
        std::cout << ": " << f.pair.error;
      else if (!f.pair.difference.problem.empty())
        std::cout << ": " << f.pair.difference.problem;
      else
        std::cout << ": max error " << format_number(f.pair.difference.max_error) << ", "
                  << format_number(f.pair.difference.fail_pixel_percent) << "% over fail"
                  << (f.pair.flip ? ", FLIP " + format_number(f.pair.flip->mean) : "")
                  << (f.pair.statistical
                          ? ", " + format_number(f.pair.statistical->accept_percent) + "% accept"
                          : "");
      std::cout << "\n";
    }
    std::cout << "report: " << s.html.string() << "\n" << compare::verdict_name(s.verdict) << "\n";
  }
  return int(s.verdict);
}

}  // namespace

Runner add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  compare::CompareOptions& o = args->options;
  compare::Thresholds& t = o.thresholds;
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Compare a render with a reference like idiff (exit 0 PASS, 1 WARNING, 2 FAILURE or bad "
      "input); two folders compare frames by name and write an HTML report");
  sub->add_option("TEST", args->test, "New image (EXR, PNG, ...) or folder of EXR frames")
      ->required();
  sub->add_option("REF", args->reference, "Reference image or folder")->required();

  auto threshold = [&](const char* name, double& value, const char* help) {
    sub->add_option(name, value, help)->capture_default_str()->group("Thresholds (idiff)");
  };
  threshold("--fail", t.fail, "A channel error over this fails the pixel");
  threshold("--failpercent", t.fail_percent, "FAILURE when more than this % of pixels fail");
  threshold("--hardfail", t.hard_fail, "FAILURE when any error exceeds this");
  threshold("--failrelative", t.fail_relative,
            "Also require error / mean(|test|, |ref|) over this to fail (0: off)");
  threshold("--warn", t.warn, "A channel error over this warns");
  threshold("--warnpercent", t.warn_percent, "WARNING when more than this % of pixels warn");
  threshold("--hardwarn", t.hard_warn, "WARNING when any error exceeds this");
  threshold("--warnrelative", t.warn_relative,
            "Also require error / mean(|test|, |ref|) over this to warn (0: off)");

  sub->add_flag("--flip", o.flip, "Compute LDR-FLIP on the display images")->group("FLIP");
  sub->add_option("--flip-heatmap", args->flip_heatmap, "Write the FLIP error map (PNG)")
      ->group("FLIP");
  sub->add_option("--flip-fail", o.flip_fail, "FAILURE when mean FLIP exceeds this")->group("FLIP");
  sub->add_option("--flip-ppd", o.flip_options.pixels_per_degree,
                  "Observer's pixels per degree (default: 0.7 m from a 0.7 m 3840 px monitor)")
      ->capture_default_str()
      ->group("FLIP");

  sub->add_flag("--statistical", o.statistical,
                "z-test against the reference mean and variance instead of thresholds")
      ->group("Statistical");
  sub->add_option("--variance-aov", o.variance_aov,
                  "Reference layer holding the variance of the mean (NAME.R, NAME.G, ...)")
      ->capture_default_str()
      ->group("Statistical");
  sub->add_option("--samples-aov", o.samples_aov,
                  "The variance is per sample (liondance's variance AOV): divide by this "
                  "sample-count layer (e.g. samples)")
      ->group("Statistical");
  sub->add_option("--ref-variance", args->ref_variance,
                  "Variance image (a folder of same-named files for sequences)")
      ->group("Statistical");
  sub->add_option("--alpha", o.statistical_options.alpha,
                  "Significance for the whole image (Sidak-corrected per pixel)")
      ->capture_default_str()
      ->group("Statistical");
  sub->add_option("--accept-percent", o.statistical_options.min_accept_percent,
                  "PASS when at least this % of pixels accept")
      ->capture_default_str()
      ->group("Statistical");

  sub->add_option("--html", args->html, "Sequence report (default TEST/compare.html)");
  sub->add_option("--out-dir", args->out_dir, "Folder for p-value images of failed tests");
  sub->add_flag("--json", args->json, "Print the metrics as one JSON object");
  sub->add_option("--ocio", args->ocio,
                  "OCIO config for showing linear images (default: $OCIO, else the project's)");
  return [args] {
    try {
      return run_compare(*args);
    } catch (const std::exception& e) {
      // main would answer 1, which here means WARNING: any error is a FAILURE (2)
      std::cerr << "liondance compare: " << e.what() << "\n";
      return kExitBadInput;
    }
  };
}

}  // namespace liondance::cli
