#pragma once
// What stays the same for every frame of a shot: the poles and the floor (one prototype, its
// BVH built once), every material (the stage's and the cast's), the sun and the sky.

#include <memory>
#include <vector>

#include "render/scene.h"
#include "shot/shot.h"

namespace liondance::cast {
struct Cast;
}
namespace liondance::render {
class ColourConfig;
}

namespace liondance::pipeline {

struct Stage {
  std::shared_ptr<const render::Prototype> prototype;
  std::vector<render::Material> materials;
  render::Sun sun;
  render::Environment environment;  // a sky of type image is loaded by the caller
};

// Material names the stage uses (the cast's come from its assets).
inline constexpr const char* kPoleMaterial = "stage_pole";
inline constexpr const char* kPlateMaterial = "stage_plate";
inline constexpr const char* kFloorMaterial = "stage_floor";

Stage make_stage(const shot::Shot& shot, const cast::Cast& cast,
                 const render::ColourConfig& colour);

}  // namespace liondance::pipeline
