#pragma once
// Skinning: posed characters to world-space triangle meshes (z up), with normals, UVs and
// material names, at one instant or at several across a shutter interval for deformation
// motion blur.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cast/character.h"

namespace liondance::cast {

struct SkinnedMesh {
  std::string name;      // "<character>/<primitive>", e.g. "head_dancer/trousers"
  std::string material;  // the asset's material name, e.g. "dancer_trousers"
  std::vector<float> positions, normals, uvs;  // 3, 3 and 2 floats a vertex
  std::vector<std::uint32_t> indices;          // triangles
};

enum class SkinMethod {
  kLinear,          // linear blend skinning: sum of w_i S_i applied to the bind vertex
  kDualQuaternion,  // dual quaternion blending (no candy-wrapper collapse on twists)
};

// A character's prefix in mesh names (its asset name unless given).
std::vector<SkinnedMesh> skin(const Character& character, const LionRig& posed,
                              SkinMethod method = SkinMethod::kLinear,
                              const std::string& prefix = "");

// Reuses `out`'s buffers (no allocation once sized): for per-frame loops.
void skin_into(const Character& character, const LionRig& posed, SkinMethod method,
               const std::string& prefix, std::vector<SkinnedMesh>& out);

// The characters of a shot, each with the prefix its meshes get.
struct CastMember {
  const Character* character;
  std::string prefix;  // "head_dancer", "tail_dancer", "costume"
};

// Meshes at `steps` instants spread evenly over [t_open, t_close] (steps >= 1; 1 gives t_open
// only, 2 the open and close meshes). Every step has the same meshes with the same topology,
// so a renderer can pair vertices across steps.
struct FrameMeshes {
  std::vector<double> times;
  std::vector<std::vector<SkinnedMesh>> steps;  // steps[k][m]: mesh m at times[k]
};
FrameMeshes skin_frame(const std::vector<CastMember>& cast,
                       const std::function<LionRig(double)>& rig_at, double t_open, double t_close,
                       int steps = 2, SkinMethod method = SkinMethod::kLinear);

}  // namespace liondance::cast
