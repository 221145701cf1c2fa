#pragma once
// The shot file: what a user writes, read into the value structs each stage takes.
// Sections: piles or layout, lion (planner, rhythm, characters), fps, camera, lighting, set,
// render, output (docs/shot.md, scenes/shot.schema.json). An unknown field anywhere is an error
// (with the closest known name); the top level also takes "$schema" and "description" (strings).

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "anim/rhythm.h"
#include "planner/configuration.h"
#include "planner/high_stand.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::shot {

// One thing wrong with a shot file: the JSON path of the field (RFC 6901 pointer, e.g.
// "/lion/limits/max_step"), its line (1-based; 0 when unknown) and what is wrong.
struct ShotProblem {
  std::string pointer;
  int line = 0;
  std::string problem;
};

// A bad shot file: names the file and every problem found in one reading (the first
// kMaxReportedProblems of them, in the order of their lines), one a line as
// "file:line: /pointer: problem", then "(and N more)". The accessors other than problems()
// describe the first problem.
class ShotError : public std::runtime_error {
 public:
  static constexpr std::size_t kMaxReportedProblems = 20;

  ShotError(std::string file, std::string pointer, int line, const std::string& problem);
  // `problems` holds at least one; `total` counts those left out too (at least problems.size()).
  ShotError(std::string file, std::vector<ShotProblem> problems, std::size_t total);

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return problems_.front().pointer; }
  int line() const { return problems_.front().line; }
  const std::string& problem() const { return problems_.front().problem; }
  const std::vector<ShotProblem>& problems() const { return problems_; }
  std::size_t total() const { return total_; }  // problems found, reported or not

 private:
  std::string file_;
  std::vector<ShotProblem> problems_;
  std::size_t total_;
};

// What shot files plan with where the planner library's defaults suit the paper's planner but
// not an animated lion (docs/planner.md, Limits): the grip (L7) on, from the performers
// (planner/troupe.h), so that every plan is one the tail dancer can hold together; the
// separation's maximum from the costume's length; and the dancers allowed closer. The soft
// connection cost is off: the grip is a hard condition now.
inline constexpr double kShotMinSeparation = 0.6;

inline planner::CostWeights shot_costs() {
  return {};
}

inline planner::Limits shot_limits() {
  const planner::Troupe troupe;
  planner::Limits l;
  l.min_separation = kShotMinSeparation;
  l.max_separation = planner::costume_separation(troupe);
  l.grip = planner::GripReach(troupe);
  l.legs = planner::LegReach(troupe);
  return l;
}

struct PlannerInput {
  planner::Piles piles;
  planner::Configuration start;
  planner::Configuration goal;
  planner::Limits limits = shot_limits();
  planner::CostWeights costs = shot_costs();
  // lion.finish: how the plan ends; the high stand follows its goal (planner/high_stand.h).
  planner::Finish finish = planner::Finish::kNone;
};

// A rigged glTF character the shot substitutes for a generated one (lion.characters).
struct CharacterInput {
  std::string asset;  // path as written; relative paths are relative to the shot file's folder
  std::map<std::string, std::string> joint_map;  // asset joint name -> rig target name
  std::string pointer;  // where it was given, for messages about the asset itself
  int line = 0;
};

// The animation section: lion.rhythm, lion.characters, fps. All optional.
struct AnimationInput {
  anim::Rhythm rhythm;
  double fps = 24.0;
  // Keys "head_dancer", "tail_dancer", "dancer" (both dancers) and "costume".
  std::map<std::string, CharacterInput> characters;
  // lion.scheme: the generated costume's colours (cast/costume_pattern.h names them; the
  // pipeline checks the name and blames scheme_pointer / scheme_line). Empty: the default.
  std::string scheme;
  std::string scheme_pointer = "/lion/scheme";
  int scheme_line = 0;
};

// The camera (world z up, metres, like the planner's piles). A follow camera keeps the lion's
// centre framed from `distance` away at `azimuth_degrees` round it (0 = looking along +x,
// measured from the lion's path direction when `relative` is set) and `height` above it,
// smoothed over `smoothing_seconds` so the frame does not jitter with each step.
// A key of a keyed camera (camera.keys): where the camera is and what it looks at, `time`
// seconds after the performance starts.
struct CameraKey {
  double time = 0.0;
  std::array<double, 3> position{0.0, 0.0, 0.0};
  std::array<double, 3> look_at{0.0, 0.0, 1.0};

  friend bool operator==(const CameraKey&, const CameraKey&) = default;
};

struct CameraInput {
  enum class Mode { kFollow, kFixed, kKeyed };
  // What a lens with focus_distance 0 focuses on: the lion's centre or its head prop.
  enum class Focus { kLion, kLionHead };
  Mode mode = Mode::kFollow;
  std::array<double, 3> position{-4.0, -6.0, 3.5};  // kFixed
  std::array<double, 3> look_at{2.5, 0.0, 2.0};     // kFixed
  double distance = 7.5;                            // kFollow
  double height = 1.0;                              // kFollow, above the lion's centre
  double azimuth_degrees = -65.0;                   // kFollow
  double smoothing_seconds = 1.5;                   // kFollow
  std::array<double, 3> aim_offset{0.0, 0.0, 0.0};  // kFollow: added to the aim point
  std::vector<CameraKey> keys;                      // kKeyed: at least 2, times increasing
  double focal_length_mm = 35.0;
  double sensor_height_mm = 24.0;
  double f_stop = 0.0;          // 0: pinhole
  double focus_distance = 0.0;  // 0: focus on `focus`
  Focus focus = Focus::kLion;

  friend bool operator==(const CameraInput&, const CameraInput&) = default;
};

struct SunInput {
  bool enabled = true;
  double elevation_degrees = 22.0;
  double azimuth_degrees = 235.0;  // compass-like: 0 = +x, 90 = +y
  double irradiance = 5.0;         // W/m^2-ish scale of the renderer's units, facing the sun
  std::array<double, 3> colour{1.0, 0.80, 0.58};
  double angular_diameter_degrees = 0.53;

  friend bool operator==(const SunInput&, const SunInput&) = default;
};

struct SkyInput {
  enum class Type { kGradient, kUniform, kImage, kPreetham, kNone };
  Type type = Type::kGradient;
  std::array<double, 3> zenith{0.16, 0.26, 0.50};
  std::array<double, 3> horizon{0.62, 0.55, 0.50};
  std::array<double, 3> ground{0.22, 0.18, 0.14};
  std::array<double, 3> colour{0.5, 0.5, 0.5};  // kUniform
  double intensity = 1.0;
  std::string image;  // kImage: a lat-long HDR (EXR), relative to the shot file
  double rotation_degrees = 0.0;
  double turbidity = 3.0;  // kPreetham: haze, in the fit's [1.7, 10]
  std::string pointer;     // where the image was given
  int line = 0;

  friend bool operator==(const SkyInput&, const SkyInput&) = default;
};

// A small spherical lamp (an emissive sphere the path tracer samples like any emitter): its
// surface radiance is colour x intensity.
struct LampInput {
  std::array<double, 3> position{0.0, 0.0, 3.0};
  double radius = 0.1;
  std::array<double, 3> colour{1.0, 0.9, 0.8};
  double intensity = 10.0;

  friend bool operator==(const LampInput&, const LampInput&) = default;
};

struct LightingInput {
  SunInput sun;
  SkyInput sky;
  std::vector<LampInput> lamps;
  std::array<double, 3> ground_colour{0.30, 0.26, 0.22};  // the floor under the poles

  friend bool operator==(const LightingInput&, const LightingInput&) = default;
};

// The set round the poles (set.floor, set.backdrop). Poles are steel, plates rubber-topped.
struct FloorInput {
  enum class Type { kPlain, kWood, kPainted };
  Type type = Type::kPlain;
  // The floor's base colour; unset: lighting.ground_colour (plain, painted) or a warm oak (wood).
  std::optional<std::array<double, 3>> colour;
  double board_width = 0.14;  // metres across a board
  double board_length = 2.4;  // metres along it

  friend bool operator==(const FloorInput&, const FloorInput&) = default;
};

// A backdrop behind the poles as the camera sees them: a wall, or a cyclorama (a wall that
// sweeps into the floor in a cove, so no corner shows).
struct BackdropInput {
  enum class Type { kNone, kWall, kCyclorama };
  Type type = Type::kNone;
  std::array<double, 3> colour{0.45, 0.42, 0.40};
  double height = 6.0;    // metres
  double distance = 5.0;  // metres beyond the farthest pole
  // Compass direction from the poles' centre to the backdrop; unset: opposite the camera.
  std::optional<double> azimuth_degrees;

  friend bool operator==(const BackdropInput&, const BackdropInput&) = default;
};

struct SetInput {
  FloorInput floor;
  BackdropInput backdrop;

  friend bool operator==(const SetInput&, const SetInput&) = default;
};

struct RenderInput {
  int width = 640;
  int height = 360;
  int spp = 16;
  int bounces = 6;
  std::vector<std::string> aovs{"albedo", "N", "Z", "variance", "samples"};
  double shutter = 0.5;  // open fraction of the frame interval, centred on the frame's time
  int motion_steps = 2;  // skinned meshes per frame across the shutter (1 = no motion blur)
  std::uint32_t seed = 0;
  bool half = true;
  std::string compression = "zip";
  int threads = 0;
  bool fur = true;  // the costume's and the trousers' fur (cast/groom.h); `render --no-fur`

  friend bool operator==(const RenderInput&, const RenderInput&) = default;
};

struct OutputInput {
  // "<shot>" is the shot file's name without .json; "####" the zero-padded frame number.
  std::string pattern = "renders/<shot>.####.exr";
  std::string frames;  // a frame list ("1-48"); empty = the whole performance
  std::string frames_pointer = "/output/frames";  // where it was given, and its line
  int frames_line = 0;
  int start_frame = 1;        // the performance's first frame number
  std::string colour_config;  // an OCIO config; empty = $OCIO, else the project's
  std::string display;        // preview display/view (empty = the config's defaults)
  std::string view;

  friend bool operator==(const OutputInput&, const OutputInput&) = default;
};

struct Shot {
  std::string file;  // where it was read from, for messages
  PlannerInput planner;
  AnimationInput animation;
  CameraInput camera;
  LightingInput lighting;
  SetInput set;
  RenderInput render;
  OutputInput output;

  // A path from the shot file, resolved against the shot file's folder.
  std::filesystem::path resolve(const std::string& path) const;
};

// What is wrong with an output pattern (no run of '#' for the frame number, not .exr), or ""
// when it is usable. The shot reader and command-line overrides both ask this.
std::string output_pattern_problem(const std::string& pattern);

// The largest shot file read: 65,535 piles take about 5 MB.
inline constexpr std::size_t kMaxShotFileBytes = std::size_t(16) << 20;

Shot load_shot(const std::filesystem::path& path);                  // throws ShotError
Shot parse_shot(const std::string& text, const std::string& file);  // file: for messages

// A shot file holding just the planner's input, as `liondance piles` writes it.
std::string planner_input_json(const PlannerInput& input);

}  // namespace liondance::shot
