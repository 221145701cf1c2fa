#pragma once
// The shot file: what a user writes, read into the value structs each stage takes.
// This part is the planner's input (piles, lion start/goal/limits); later stages add
// their sections. Extra fields are allowed.

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "anim/rhythm.h"
#include "planner/configuration.h"
#include "planner/limits.h"
#include "planner/pile.h"

namespace liondance::shot {

// A bad shot file: names the file, the JSON path of the field (RFC 6901 pointer, e.g.
// "/lion/limits/max_step") and, where known, the line (1-based; 0 when unknown).
class ShotError : public std::runtime_error {
 public:
  ShotError(std::string file, std::string pointer, int line, const std::string& problem);

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, pointer_, problem_;
  int line_;
};

struct PlannerInput {
  planner::Piles piles;
  planner::Configuration start;
  planner::Configuration goal;
  planner::Limits limits;
  planner::CostWeights costs;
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
};

struct Shot {
  std::string file;  // where it was read from, for messages
  PlannerInput planner;
  AnimationInput animation;

  // A path from the shot file, resolved against the shot file's folder.
  std::filesystem::path resolve(const std::string& path) const;
};

Shot load_shot(const std::filesystem::path& path);                  // throws ShotError
Shot parse_shot(const std::string& text, const std::string& file);  // file: for messages

// A shot file holding just the planner's input, as `liondance piles` writes it.
std::string planner_input_json(const PlannerInput& input);

}  // namespace liondance::shot
