#pragma once
// Internal to the asset generator: builds triangle primitives out of swept tubes, ellipsoids
// and parametric sheets, and skins them with smooth distance-based weights.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "anim/math.h"
#include "cast/character_asset.h"

namespace liondance::cast::detail {

// A cross-section of a sweep: an ellipse around `centre`, radius `ra` along the sweep's side
// direction and `rb` across it.
struct Ring {
  anim::Vec3 centre;
  double ra = 0.0;
  double rb = 0.0;
};

// A bone for skinning: points near the segment a-b follow `joint`.
struct Bone {
  int joint = 0;
  anim::Vec3 a, b;
};

class PartBuilder {
 public:
  // A tube through the rings (at least 2), closed by rounded caps where asked. `side` fixes
  // the orientation of the ellipses (ra lies along side with the tangent component removed).
  void add_sweep(const std::vector<Ring>& rings, anim::Vec3 side, int segments, bool cap_start,
                 bool cap_end);
  // An ellipsoid with semi-axes `radii` along the frame's x, y, z.
  void add_ellipsoid(const anim::Transform& frame, anim::Vec3 radii, int rings, int segments);
  // A superellipsoid (exponent 2 is an ellipsoid, larger is boxier).
  void add_superellipsoid(const anim::Transform& frame, anim::Vec3 radii, double exponent,
                          int rings, int segments);
  // A cone from the base centre along `axis` (unit) to the tip.
  void add_cone(anim::Vec3 base, anim::Vec3 axis, double height, double radius, int segments);
  // A grid sheet: surface(u, v) for u, v in [0, 1], nu x nv quads, open edges.
  void add_sheet(const std::function<anim::Vec3(double, double)>& surface, int nu, int nv);

  // Smooth area-weighted normals; vertices at the same position share theirs.
  SkinPrimitive finish(const std::string& name, int material);

  std::vector<anim::Vec3> positions;
  std::vector<float> uvs;
  std::vector<std::uint32_t> indices;

 private:
  std::uint32_t add_vertex(anim::Vec3 p, double u, double v);
};

// Weights from the distance d_i of a vertex to each bone: w_i ~ 1 / (d_i + eps)^power,
// keeping the 4 largest and dropping those under 1% before normalising (so they sum to 1).
void skin_to_bones(SkinPrimitive& primitive, const std::vector<Bone>& bones, double power);
// Every vertex fully on one joint.
void skin_rigid(SkinPrimitive& primitive, int joint);
// Weights from a per-vertex function of (vertex index, position) returning (joint, weight)
// candidates; keeps the 4 largest, drops those under 1%, normalises.
using WeightCandidates = std::vector<std::pair<int, double>>;
void skin_with(SkinPrimitive& primitive,
               const std::function<WeightCandidates(std::size_t, anim::Vec3)>& candidates);

// A plain metallic-roughness material appended to the asset; returns its index.
int add_material(CharacterAsset& asset, const std::string& name, std::array<float, 4> colour,
                 float roughness, float metallic = 0.0f);

}  // namespace liondance::cast::detail
