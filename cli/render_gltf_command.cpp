// liondance render-gltf SCENE.glb -o OUT.exr: renders a glTF 2.0 scene with the path tracer and
// writes a multi-layer scene-linear EXR (and optionally a display-referred preview).

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "cli/commands.h"
#include "cli/number_arg.h"
#include "core/fnv.h"
#include "render/colour.h"
#include "render/environment_map.h"
#include "render/exr_output.h"
#include "render/film_output.h"
#include "render/gltf_scene.h"
#include "render/limits.h"
#include "render/memory.h"
#include "render/oiio_texture.h"
#include "render/preview.h"
#include "render/progress.h"
#include "render/renderer.h"

namespace liondance::cli {

namespace {

struct RenderGltfArgs {
  std::string scene;
  std::string output;
  std::string spp = "16";
  std::string width = "640";
  std::string height = "360";
  std::string bounces = "8";
  std::string threads = "0";
  std::string frame = "0";
  std::string seed = "0";
  std::string preview;
  std::string ocio;
  bool half = false;
  std::string compression = "zip";
  bool quiet = false;
  std::string environment;
  std::string environment_space;
  double environment_intensity = 1.0;
  double environment_rotation = 0.0;
};

int bad_input(const std::string& message) {
  std::cerr << "liondance render-gltf: " << message << "\n";
  return kExitBadInput;
}

// A whole number in [low, high], or nullopt.
std::optional<int> parse_int(const std::string& text, int low, int high) {
  std::optional<std::uint64_t> n = parse_count(text);
  if (!n || *n < std::uint64_t(low) || *n > std::uint64_t(high)) return std::nullopt;
  return int(*n);
}

// FNV-1a of the scene file, so an EXR says which bytes made it.
std::string file_hash(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  Fnv1a h;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
    h.add(buffer, std::size_t(in.gcount()));
  return h.hex();
}

int run_render_gltf(const RenderGltfArgs& args) {
  // Check the command line before any work
  render::RenderSettings settings;
  std::optional<int> spp = parse_int(args.spp, 1, 1 << 20);
  if (!spp) return bad_input("--spp must be a whole number >= 1, got '" + args.spp + "'");
  std::optional<int> width = parse_int(args.width, 1, 1 << 15);
  if (!width) return bad_input("--width must be in 1..32768, got '" + args.width + "'");
  std::optional<int> height = parse_int(args.height, 1, 1 << 15);
  if (!height) return bad_input("--height must be in 1..32768, got '" + args.height + "'");
  std::optional<int> bounces = parse_int(args.bounces, 0, 1024);
  if (!bounces) return bad_input("--bounces must be in 0..1024, got '" + args.bounces + "'");
  std::optional<int> threads = parse_int(args.threads, 0, 4096);
  if (!threads) return bad_input("--threads must be in 0..4096, got '" + args.threads + "'");
  std::optional<int> frame = parse_int(args.frame, 0, std::numeric_limits<int>::max());
  if (!frame) return bad_input("--frame must be a whole number >= 0, got '" + args.frame + "'");
  std::optional<std::uint64_t> seed = parse_count(args.seed);
  if (!seed || *seed > 0xffffffffull)
    return bad_input("--seed must be in 0..4294967295, got '" + args.seed + "'");
  std::optional<render::Compression> compression = render::parse_compression(args.compression);
  if (!compression)
    return bad_input("--compression must be zip, piz, dwaa or none, got '" + args.compression +
                     "'");
  std::filesystem::path output = args.output;
  if (output.extension() != ".exr") return bad_input("-o must name an .exr file: " + args.output);
  for (const std::filesystem::path& out : {output, std::filesystem::path(args.preview)}) {
    std::error_code ec;
    std::filesystem::path dir = out.parent_path().empty() ? "." : out.parent_path();
    if (!out.empty() && !std::filesystem::is_directory(dir, ec))
      return bad_input("no such directory for " + out.string());
  }
  if (!args.preview.empty() && !render::preview_format_supported(args.preview))
    return bad_input("--preview: no image format for " + args.preview + " (use .png or .jpg)");
  // Turned modulo 360 (in double), so any finite angle; Inf and NaN have no direction
  if (!std::isfinite(args.environment_rotation))
    return bad_input("--environment-rotation must be a finite angle in degrees");
  if (!(std::isfinite(args.environment_intensity) &&
        args.environment_intensity <= double(render::kMaxRadiance)))
    return bad_input("--environment-intensity must be a finite number <= 1e18");
  // A film too large for this machine is a resource failure (exit 1): it renders on a larger one
  const std::uint64_t film_bytes = render::Film::bytes(*width, *height);
  if (film_bytes > render::memory_limit_bytes()) {
    std::cerr << "liondance render-gltf: a " << *width << "x" << *height << " film would need "
              << render::format_bytes(film_bytes) << " of memory, more than the "
              << render::format_bytes(render::memory_limit_bytes()) << " this process may use\n";
    return kExitFailure;
  }
  settings.spp = *spp;
  settings.width = *width;
  settings.height = *height;
  settings.max_bounces = settings.max_diffuse_bounces = settings.max_glossy_bounces = *bounces;
  settings.threads = *threads;
  settings.frame = *frame;
  settings.seed = std::uint32_t(*seed);

  try {
    // Colour management and the scene
    render::ColourConfig colour = render::ColourConfig::load(args.ocio);
    render::ExrMetadata metadata;
    metadata.colour_space = colour.working_space();
    metadata.chromaticities = colour.chromaticities(colour.working_space());
    render::OiioTextures textures(colour);
    std::vector<std::string> environment_warnings;
    render::GltfScene gltf = render::load_gltf(args.scene, colour, textures,
                                               float(settings.width) / float(settings.height));
    if (!args.environment.empty()) {
      // An HDR lat-long map lights the scene instead of whatever the glTF implied.
      render::EnvironmentMapOptions env;
      env.colour_space = args.environment_space;
      env.intensity = float(args.environment_intensity);
      env.rotation_degrees = args.environment_rotation;
      gltf.scene.environment =
          render::load_environment_map(args.environment, colour, env, &environment_warnings);
      std::erase_if(gltf.warnings, [](const std::string& w) {
        return w.find("uniform white environment") != std::string::npos;
      });
    }
    for (const std::string& w : gltf.warnings)
      std::cerr << "liondance render-gltf: warning: " << args.scene << ": " << w << "\n";
    for (const std::string& w : environment_warnings)
      std::cerr << "liondance render-gltf: warning: " << w << "\n";

    // Render with a progress bar (plain lines when stderr is not a terminal)
    std::unique_ptr<render::ProgressReporter> progress;
    if (!args.quiet) progress = std::make_unique<render::ProgressReporter>(stderr, "render");
    render::RenderResult result =
        render::render(gltf.scene, settings, [&](std::uint64_t done, std::uint64_t total) {
          if (progress) progress->update(done, total);
        });
    if (progress) progress->finish();

    // The EXR in the working space, tagged, with the camera and provenance
    metadata.camera = render::exr_camera(gltf.scene.camera, settings.width, settings.height);
    metadata.samples_per_pixel = settings.spp;
    metadata.render_seconds = result.stats.build_seconds + result.stats.render_seconds;
    metadata.frame = settings.frame;
    metadata.strings = {{"liondance:scene", std::filesystem::path(args.scene).filename().string()},
                        {"liondance:sceneHash", file_hash(args.scene)},
                        {"liondance:ocioConfig", colour.source()}};
    std::vector<render::ImageLayer> layers = render::exr_layers(result.film, args.half);
    const std::uint64_t clamped_half =
        render::write_exr(output, settings.width, settings.height, layers, metadata, *compression);

    if (!args.preview.empty()) {
      const render::FilmLayer& beauty = result.film.layer("beauty");
      render::write_preview(args.preview, settings.width, settings.height,
                            int(beauty.channels.size()), beauty.pixels.data(), colour,
                            colour.working_space());
    }
    if (result.stats.clamped_samples > 0)
      std::cerr << "liondance render-gltf: warning: " << result.stats.clamped_samples
                << " samples had a radiance above " << render::kMaxRadiance
                << " and were clamped to it\n";
    if (clamped_half > 0)
      std::cerr << "liondance render-gltf: warning: " << clamped_half << " half-float values above "
                << render::kMaxHalf << " were written as it (write without --half to keep them)\n";
    std::cout << "wrote " << output.string() << " (" << settings.width << "x" << settings.height
              << ", " << settings.spp << " spp, " << metadata.render_seconds << " s; nan_samples "
              << result.stats.nan_samples << ", clamped_samples " << result.stats.clamped_samples
              << ", clamped_half_values " << clamped_half << ")";
    if (!args.preview.empty()) std::cout << " and " << args.preview;
    std::cout << "\n";
  } catch (const std::invalid_argument& e) {
    // Missing or corrupt scene, texture or config; unsupported required extension; a camera,
    // light or material the renderer cannot represent
    return bad_input(e.what());
  } catch (const render::OutOfMemoryError& e) {
    std::cerr << "liondance render-gltf: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::bad_alloc&) {
    std::cerr << "liondance render-gltf: out of memory (a " << settings.width << "x"
              << settings.height << " film needs "
              << render::format_bytes(render::Film::bytes(settings.width, settings.height))
              << ")\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

Runner add_render_gltf_command(CLI::App& app) {
  auto args = std::make_shared<RenderGltfArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render-gltf", "Render a glTF 2.0 scene (.gltf/.glb) to a multi-layer scene-linear EXR");
  cmd->add_option("scene", args->scene, "The .gltf or .glb file")->required();
  cmd->add_option("-o,--output", args->output, "The EXR to write (atomically)")->required();
  cmd->add_option("--spp", args->spp, "Samples per pixel (default 16)");
  cmd->add_option("--width", args->width, "Image width in pixels (default 640)");
  cmd->add_option("--height", args->height, "Image height in pixels (default 360)");
  cmd->add_option("--bounces", args->bounces, "Maximum path bounces (default 8)");
  cmd->add_option("--threads", args->threads, "Render threads; 0 = all cores (default)");
  cmd->add_option("--frame", args->frame, "Frame number for the sampler seed and metadata");
  cmd->add_option("--seed", args->seed, "Sampler seed (default 0)");
  cmd->add_option("--preview", args->preview,
                  "Also write a display-referred preview (.png/.jpg): sRGB, ACES 1.0 - SDR Video");
  cmd->add_option("--ocio", args->ocio,
                  "OpenColorIO config (default: $OCIO, else the project's ACES config)");
  cmd->add_flag("--half", args->half,
                "Half-float colour and normal layers (Z, P, samples stay float)");
  cmd->add_option("--compression", args->compression,
                  "EXR compression: zip (default), piz, dwaa, none");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->add_option("--environment", args->environment,
                  "HDR lat-long environment image (EXR/HDR), importance-sampled");
  cmd->add_option("--environment-space", args->environment_space,
                  "Its colour space (default: the file's tag, else linear Rec.709)");
  cmd->add_option("--environment-intensity", args->environment_intensity,
                  "Multiplies the environment (default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--environment-rotation", args->environment_rotation,
                  "Turns the environment about the up axis, degrees (default 0)");
  return [args] { return run_render_gltf(*args); };
}

}  // namespace liondance::cli
