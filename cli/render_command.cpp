// liondance render SHOT.json: plans (once, cached), animates and renders the shot's frames to
// a colour-managed EXR sequence, then a preview movie and a contact sheet.

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/number_arg.h"
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "pipeline/frame_check.h"
#include "pipeline/frame_digest.h"
#include "pipeline/frame_list.h"
#include "pipeline/plan_cache.h"
#include "pipeline/production.h"
#include "pipeline/render_log.h"
#include "pipeline/review.h"
#include "render/colour.h"
#include "render/embree_scene.h"
#include "render/exr_output.h"
#include "render/film.h"
#include "render/film_output.h"
#include "render/memory.h"
#include "render/preview.h"
#include "render/progress.h"
#include "render/renderer.h"
#include "shot/shot.h"

namespace liondance::cli {

namespace {

struct RenderArgs {
  std::string shot;
  std::string frames;
  std::string threads = "0";
  std::string spp;
  std::string seed;
  std::string output;
  bool resume = false;
  bool preview = false;
  bool no_preview = false;
  bool quiet = false;
  bool no_fur = false;
  std::string log;
};

int bad_input(const std::string& message) {
  std::cerr << "liondance render: " << message << "\n";
  return kExitBadInput;
}

// This machine's name, for the log (a farm's manifest says which host rendered each frame).
std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

double peak_memory_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The layers the shot asks for: the beauty always, then its AOVs.
std::vector<render::ImageLayer> chosen_layers(const render::Film& film, const shot::Shot& shot) {
  std::vector<render::ImageLayer> all = render::exr_layers(film, shot.render.half), out;
  for (render::ImageLayer& l : all) {
    const bool wanted =
        l.name.empty() || std::find(shot.render.aovs.begin(), shot.render.aovs.end(), l.name) !=
                              shot.render.aovs.end();
    if (wanted) out.push_back(l);
  }
  return out;
}

// Removes what killed runs left in the folders a render writes to (frames, previews, caches);
// says so unless quiet.
void remove_leftovers(const std::vector<std::filesystem::path>& dirs,
                      std::filesystem::file_time_type run_start, bool quiet) {
  for (const std::filesystem::path& dir : dirs) {
    const std::vector<std::filesystem::path> removed = remove_stale_temporaries(dir, run_start);
    if (removed.empty() || quiet) continue;
    std::string names;
    for (std::size_t i = 0; i < removed.size() && i < 3; ++i)
      names += (i ? ", " : "") + removed[i].filename().string();
    if (removed.size() > 3) names += fmt::format(", ... ({} in all)", removed.size());
    std::cerr << fmt::format(
        "liondance render: removed the temporary files of an earlier run "
        "that did not finish in {}: {}\n",
        dir.string(), names);
  }
}

// "" when every frame is one of the performance's (start .. start + count - 1), else why not.
std::string frames_outside(const std::vector<int>& frames, const std::vector<int>& performance) {
  const int first = performance.front(), last = performance.back();
  for (int f : frames)
    if (f < first || f > last)
      return fmt::format("frame {} is outside the performance's frames {}-{}", f, first, last);
  return "";
}

int render_frames(const RenderArgs& args, const pipeline::Production& prod,
                  const std::vector<int>& frames, const pipeline::ShotDigest& digest,
                  pipeline::RenderLog& log, bool previews, int threads);

int run_render(const RenderArgs& args) {
  const auto run_start = std::filesystem::file_time_type::clock::now();
  std::optional<std::uint64_t> threads = parse_count(args.threads);
  if (!threads || *threads > 4096)
    return bad_input("--threads must be in 0..4096, got '" + args.threads + "'");
  shot::Shot shot;
  try {
    shot = shot::load_shot(args.shot);
  } catch (const shot::ShotError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  if (!args.spp.empty()) {
    std::optional<std::uint64_t> spp = parse_count(args.spp);
    if (!spp || *spp < 1 || *spp > (1u << 20))
      return bad_input("--spp must be a whole number >= 1, got '" + args.spp + "'");
    shot.render.spp = int(*spp);
  }
  if (!args.seed.empty()) {
    std::optional<std::uint64_t> seed = parse_count(args.seed);
    if (!seed || *seed > 2147483647u)
      return bad_input("--seed must be in 0..2147483647, got '" + args.seed + "'");
    shot.render.seed = std::uint32_t(*seed);
  }
  if (args.no_fur) shot.render.fur = false;
  if (!args.output.empty()) {
    const std::string problem = shot::output_pattern_problem(args.output);
    if (!problem.empty()) return bad_input("--output: " + problem);
    shot.output.pattern = args.output;
  }
  const std::string frame_text = !args.frames.empty() ? args.frames : shot.output.frames;
  std::vector<int> frames;
  if (!frame_text.empty()) {
    try {
      frames = pipeline::parse_frame_list(frame_text);
    } catch (const pipeline::FrameListError& e) {
      if (args.frames.empty())
        std::cerr << shot::ShotError(shot.file, shot.output.frames_pointer, shot.output.frames_line,
                                     e.what())
                         .what()
                  << "\n";
      else
        std::cerr << "liondance render: --frames: " << e.what() << "\n";
      return kExitBadInput;
    }
  }

  // A frame too large for this machine is said before minutes of planning, not after.
  if (const std::uint64_t need = render::Film::bytes(shot.render.width, shot.render.height),
      limit = render::memory_limit_bytes();
      need > limit) {
    std::cerr << fmt::format(
        "liondance render: a {}x{} film would need {} of memory, more than the {} this process "
        "may use\n",
        shot.render.width, shot.render.height, render::format_bytes(need),
        render::format_bytes(limit));
    return kExitFailure;
  }

  // Plan (cached beside the frames), animate, bind.
  const std::filesystem::path out_dir = pipeline::output_folder(shot.output.pattern, shot.file);
  if (const std::string problem = output_folder_problem(out_dir, "choose another with --output");
      !problem.empty())
    return bad_input(problem);
  const std::filesystem::path log_path =
      !args.log.empty() ? std::filesystem::path(args.log)
                        : pipeline::render_log_file(shot.output.pattern, shot.file);
  std::unique_ptr<pipeline::RenderLog> log;
  try {
    log = std::make_unique<pipeline::RenderLog>(log_path);
  } catch (const pipeline::RenderLogError& e) {
    return bad_input(e.what());
  }
  const std::filesystem::path cache_dir = pipeline::cache_folder(shot.output.pattern, shot.file);
  remove_leftovers({out_dir, out_dir / "preview", cache_dir}, run_start, args.quiet);
  std::unique_ptr<pipeline::Production> production;
  try {
    production = std::make_unique<pipeline::Production>(shot, cache_dir);
  } catch (const shot::ShotError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const pipeline::ProductionError& e) {
    std::cerr << "liondance render: " << e.what() << "\n";
    return e.exit_code;
  }
  const pipeline::Production& prod = *production;
  if (frames.empty()) frames = prod.all_frames();
  if (const std::string outside = frames_outside(frames, prod.all_frames()); !outside.empty()) {
    if (args.frames.empty())
      std::cerr << shot::ShotError(shot.file, shot.output.frames_pointer, shot.output.frames_line,
                                   outside)
                       .what()
                << "\n";
    else
      std::cerr << "liondance render: --frames: " << outside << "\n";
    return kExitBadInput;
  }
  const bool previews = !args.no_preview && (args.preview || frames.size() > 1);
  if (previews) {
    // Previews are PNGs (OpenImageIO, a plugin): fail before rendering, not after the first frame.
    try {
      image_io::codec();
    } catch (const image_io::PluginError& e) {
      std::cerr << "liondance render: " << e.what() << "\n(or render with --no-preview)\n";
      return kExitFailure;
    }
  }

  const pipeline::ShotDigest digest(shot, pipeline::executable_digest());
  if (!args.quiet)
    std::cerr << fmt::format(
        "liondance render: {}: {} steps, {:.2f} s, plan {}, animation {}; {} frames ({})\n",
        shot.file, prod.steps(), prod.duration(), prod.plan_from_cache() ? "cached" : "computed",
        prod.performance_from_cache() ? "cached" : "computed", frames.size(),
        pipeline::format_frame_list(frames));

  try {
    return render_frames(args, prod, frames, digest, *log, previews, int(*threads));
  } catch (const pipeline::RenderLogError& e) {
    std::cerr << "liondance render: " << e.what() << "\n";
    return kExitFailure;
  }
}

int render_frames(const RenderArgs& args, const pipeline::Production& prod,
                  const std::vector<int>& frames, const pipeline::ShotDigest& digest,
                  pipeline::RenderLog& log, bool previews, int threads) {
  const shot::Shot& shot = prod.shot();
  const render::ColourConfig& colour = prod.colour();
  const render::PreviewView view{shot.output.display, shot.output.view};
  const std::vector<std::string> channels = pipeline::expected_channels(shot.render);
  const std::filesystem::path out_dir = pipeline::output_folder(shot.output.pattern, shot.file);
  const auto compression = render::parse_compression(shot.render.compression);
  const auto range_start = std::chrono::steady_clock::now();
  double rendered_seconds = 0;
  int rendered = 0, skipped = 0;
  std::vector<std::filesystem::path> preview_files;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int frame = frames[i];
    const std::filesystem::path path = prod.frame_path(frame);
    const std::filesystem::path png = pipeline::preview_path(path);
    const pipeline::FrameDigest expected = digest.frame(frame);
    if (args.resume) {
      const pipeline::FrameCheck check =
          pipeline::check_frame(path, shot.render.width, shot.render.height, channels, &expected);
      if (check.ok) {
        ++skipped;
        log.write_line(
            nlohmann::json{{"frame", frame}, {"file", path.string()}, {"status", "complete"}}
                .dump());
        if (previews) {
          if (!std::filesystem::exists(png)) {
            std::filesystem::create_directories(png.parent_path());
            pipeline::preview_from_frame(path, png, colour, view);
          }
          preview_files.push_back(png);
        }
        if (!args.quiet) std::cerr << fmt::format("frame {}: complete, skipped\n", frame);
        continue;
      }
      if (check.stale && !args.quiet) {
        const std::string spp =
            check.samples_per_pixel > 0 && check.samples_per_pixel != shot.render.spp
                ? fmt::format("; spp {}, now {}", check.samples_per_pixel, shot.render.spp)
                : "";
        std::cerr << fmt::format("frame {}: {} is stale ({}{}), rendering again\n", frame,
                                 path.string(), check.problem.substr(7), spp);
      } else if (check.problem != "missing" && !args.quiet) {
        std::cerr << fmt::format("frame {}: {} ({}), rendering again\n", frame, path.string(),
                                 check.problem);
      }
    }
    std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());

    const auto t0 = std::chrono::steady_clock::now();
    render::Scene scene;
    try {
      scene = prod.scene(frame);
    } catch (const pipeline::ProductionError& e) {
      std::cerr << fmt::format("liondance render: frame {}: {}\n", frame, e.what());
      return e.exit_code;
    }
    const render::RenderSettings settings = prod.settings(frame, threads);
    // A fresh Renderer per frame: a refitted BVH could order equal hits differently from a
    // freshly built one, and a frame alone must equal the same frame in a range.
    render::Renderer renderer;
    std::unique_ptr<render::ProgressReporter> progress;
    if (!args.quiet) {
      const double mean = rendered > 0 ? rendered_seconds / rendered : -1;
      const double left = mean < 0 ? -1 : mean * double(frames.size() - i);
      progress = std::make_unique<render::ProgressReporter>(
          stderr, fmt::format("frame {} ({}/{}, range ETA {})", frame, i + 1, frames.size(),
                              render::format_duration(left)));
    }
    const render::RenderResult result =
        renderer.render(scene, settings, [&](std::uint64_t done, std::uint64_t total) {
          if (progress) progress->update(done, total);
        });
    if (progress) progress->finish();

    render::ExrMetadata metadata;
    metadata.colour_space = colour.working_space();
    metadata.chromaticities = colour.chromaticities(colour.working_space());
    metadata.camera = render::exr_camera(scene.camera, settings.width, settings.height);
    metadata.samples_per_pixel = settings.spp;
    metadata.render_seconds = result.stats.build_seconds + result.stats.render_seconds;
    metadata.frame = frame;
    metadata.strings = {{"liondance:shot", std::filesystem::path(shot.file).filename().string()},
                        {"liondance:planKey", pipeline::plan_key(shot.planner)},
                        {"liondance:ocioConfig", colour.source()},
                        {"liondance:embree", render::default_embree_config()},
                        {pipeline::kFrameDigestAttribute, expected.value()},
                        {pipeline::kFrameDigestPartsAttribute, expected.text()}};
    const std::uint64_t clamped_halves =
        render::write_exr(path, settings.width, settings.height, chosen_layers(result.film, shot),
                          metadata, *compression);
    if (previews) {
      std::filesystem::create_directories(png.parent_path());
      const render::FilmLayer& beauty = result.film.layer("beauty");
      render::write_preview(png, settings.width, settings.height, int(beauty.channels.size()),
                            beauty.pixels.data(), colour, colour.working_space(), view);
      preview_files.push_back(png);
    }
    if (result.stats.clamped_samples > 0 || clamped_halves > 0)
      std::cerr << fmt::format(
          "liondance render: warning: frame {}: {} samples beyond the largest radiance clamped, "
          "{} values beyond the half-float range written as 65504 (see the log)\n",
          frame, result.stats.clamped_samples, clamped_halves);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rendered_seconds += seconds;
    ++rendered;
    const double trace = std::max(result.stats.render_seconds, 1e-9);
    log.write_line(nlohmann::json{{"frame", frame},
                                  {"file", path.string()},
                                  {"status", "rendered"},
                                  {"seconds", seconds},
                                  {"spp", settings.spp},
                                  {"rays_per_second", double(result.stats.rays) / trace},
                                  {"triangles", result.stats.triangles},
                                  {"curves", result.stats.curves},
                                  {"nan_samples", result.stats.nan_samples},
                                  {"clamped_samples", result.stats.clamped_samples},
                                  {"clamped_half_values", clamped_halves},
                                  {"peak_memory_mb", peak_memory_mb()},
                                  {"host", host_name()},
                                  {"digest", expected.value()}}
                       .dump());
  }

  std::string review;
  if (previews && !preview_files.empty()) {
    const std::string name = pipeline::shot_name(shot.file);
    const std::filesystem::path movie = out_dir / (name + ".mp4");
    const std::filesystem::path sheet = out_dir / (name + ".contact.png");
    // Every k-th frame plays at fps / k, so the movie runs in real time.
    int step = frames.size() > 1 ? frames[1] - frames[0] : 1;
    for (std::size_t i = 1; i < frames.size(); ++i)
      if (frames[i] - frames[i - 1] != step) step = 1;
    const double rate = shot.animation.fps / std::max(step, 1);
    const std::string problem = pipeline::write_preview_movie(preview_files, rate, movie);
    if (!problem.empty())
      std::cerr << "liondance render: warning: no preview movie: " << problem << "\n";
    else
      review += ", movie " + movie.string();
    pipeline::write_review_sheet(preview_files, frames, sheet);
    review += ", contact sheet " + sheet.string();
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - range_start).count();
  std::cout << fmt::format("{}: {} frames rendered, {} already complete, {} in all{}\n", shot.file,
                           rendered, skipped, render::format_duration(total), review);
  return kExitOk;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render a shot to an EXR sequence (plan, animate, path trace), with previews");
  sub->add_option("shot", args->shot, "Shot file (JSON)")->required();
  sub->add_option("--frames", args->frames,
                  "Frames to render, e.g. 1-100x2,120,130-125 (default: the shot's, else all)");
  sub->add_option("--threads", args->threads, "Render threads; 0 = all cores (default)");
  sub->add_flag("--resume", args->resume, "Skip frames that are already complete and valid");
  sub->add_flag("--preview", args->preview,
                "Write the preview movie and contact sheet even for one frame");
  sub->add_flag("--no-preview", args->no_preview, "No previews, movie or contact sheet");
  sub->add_option("--spp", args->spp, "Samples per pixel (overrides the shot's)");
  sub->add_option("--seed", args->seed, "Sampler seed (overrides the shot's)");
  sub->add_option("--output", args->output,
                  "Output pattern (overrides the shot's), e.g. r/a.####.exr");
  sub->add_option("--log", args->log,
                  "JSON-lines log (default: <output folder>/<shot>.render.jsonl)");
  sub->add_flag("-q,--quiet", args->quiet, "No progress output");
  sub->add_flag("--no-fur", args->no_fur, "Render without the fur (the shot's render.fur off)");
  return [args] { return run_render(*args); };
}

}  // namespace liondance::cli
