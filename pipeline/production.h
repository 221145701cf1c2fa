#pragma once
// A shot made ready to render: its plan (cached), the performance, the cast, the stage (poles,
// floor, lights, sky) and the camera; then any frame's Scene and RenderSettings as a pure
// function of the frame number (a frame rendered alone equals the same frame in a range).
// Coordinates: the shot is z up (the planner's), the renderer y up (glTF): (x, y, z) ->
// (x, z, -y).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cast/cast.h"
#include "render/scene.h"
#include "shot/shot.h"

namespace liondance::render {
class ColourConfig;
}

namespace liondance::pipeline {

// The shot cannot be produced: no plan, a bad asset. `exit_code` follows the CLI's (2 bad
// input, 3 no path, 4 search limit).
class ProductionError : public std::runtime_error {
 public:
  ProductionError(const std::string& what, int code) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

class Production {
 public:
  // Plans and animates (both through the caches in `cache_dir`) and binds the characters. Throws
  // ProductionError, or shot::ShotError for a bad field found now (a missing asset).
  Production(const shot::Shot& shot, const std::filesystem::path& cache_dir);
  ~Production();

  const shot::Shot& shot() const;
  bool plan_from_cache() const;
  bool performance_from_cache() const;  // the searches' outcome was read back (performance_cache.h)
  std::size_t steps() const;
  double duration() const;  // seconds

  // The performance's frames: start_frame .. start_frame + count - 1.
  std::vector<int> all_frames() const;
  double time_of(int frame) const;  // seconds from the start of the performance

  // Frame `frame`'s scene (skinned meshes across the shutter, the stage, the camera) and
  // settings (seeded by the frame number).
  render::Scene scene(int frame) const;
  render::RenderSettings settings(int frame, int threads) const;

  // The output file of `frame` from the shot's output pattern (relative to the current folder
  // unless absolute): "<shot>" becomes the shot's name, the run of '#' the padded frame.
  std::filesystem::path frame_path(int frame) const;

  const render::ColourConfig& colour() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The shot's characters (lion.characters, else the generated ones) bound to `performance`. A
// missing or unusable asset is a shot::ShotError naming the lion.characters field that gave it
// (ProductionError, exit 2, when the message names no asset of the shot).
cast::Cast make_shot_cast(const shot::Shot& shot, const anim::Performance& performance);

// "renders/<shot>.####.exr" for shot "a/b/default.json", frame 7: "renders/default.0007.exr".
std::filesystem::path expand_pattern(const std::string& pattern, const std::string& shot_name,
                                     int frame);

// Where a shot's outputs go, from its output pattern and shot file (render and the farm must
// agree on every one of these): frame `frame`'s file; the folder of the frames (for frame 0);
// the plan and animation caches in it; the render log in it.
std::filesystem::path frame_file(const std::string& pattern, const std::string& shot_file,
                                 int frame);
std::filesystem::path output_folder(const std::string& pattern, const std::string& shot_file);
std::filesystem::path cache_folder(const std::string& pattern, const std::string& shot_file);
std::filesystem::path render_log_file(const std::string& pattern, const std::string& shot_file);

// The shot's name: its file name without the extension.
std::string shot_name(const std::string& shot_file);

}  // namespace liondance::pipeline
