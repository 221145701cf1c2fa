#pragma once
// What stays the same for every frame of a shot: the set (steel poles with rubber-topped plates,
// the floor, a backdrop; one prototype, its BVH built once), every material (the stage's and the
// cast's), the sun and the sky (docs/shot.md, `set` and `lighting`).

#include <array>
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
inline constexpr const char* kBackdropMaterial = "stage_backdrop";

// `camera_eye` is where the camera stands for most of the shot (the shot's frame, z up): a
// backdrop without an azimuth stands on the far side of the poles from it.
Stage make_stage(const shot::Shot& shot, const cast::Cast& cast, const render::ColourConfig& colour,
                 const std::array<double, 3>& camera_eye);

// The floor's boards as a texture of linear Rec.709 colours, `width` x `height` texels
// covering kFloorTileBoards boards across (shot y) and two board lengths along (shot x), so it
// repeats seamlessly. Deterministic: a hash of the board gives its tone and where it ends.
inline constexpr int kFloorTileBoards = 8;
std::vector<float> floor_boards(const shot::FloorInput& floor, const std::array<double, 3>& colour,
                                int width, int height);

}  // namespace liondance::pipeline
