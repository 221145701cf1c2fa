#pragma once
// Curves as the renderer keeps them (render/scene.h's Curves checked, their transform baked in,
// cut into segments) and the geometry of a point on a segment: what Embree intersects and what
// shading needs (the fibre's direction, radius and where the ray crossed it).

#include <cstdint>
#include <string>
#include <vector>

#include "render/math.h"
#include "render/scene.h"

namespace liondance::render {

struct CurvesData {
  std::string name;
  std::string material;
  Curves::Basis basis = Curves::Basis::kRoundBSpline;
  std::vector<std::vector<CurvePoint>> points;  // [time step][point], in world space
  std::vector<uint32_t> segments;        // each segment's first control point (Embree's index)
  std::vector<uint32_t> segment_strand;  // the strand of each segment
  std::vector<RGB> colours;              // empty or per strand
  size_t strand_count = 0;
};

// Control points per segment of a basis (4 cubic, 2 linear) and whether it is a ribbon.
int basis_order(Curves::Basis basis);
bool basis_is_flat(Curves::Basis basis);

// Checks `curves` (step shapes, points per strand for the basis, finite points, radii >= 0,
// colours) and bakes the transform in (radii scaled by |det|^(1/3)). Throws
// std::invalid_argument naming the curves and, where it is one strand's fault, the strand.
CurvesData prepare_curves(const Curves& curves);

struct CurvePointAt {
  Vec3 position;  // on the centre line
  Vec3 tangent;   // d position / du, not normalised (the chord where that vanishes)
  float radius = 0;
};

// The centre line of `segment` at parameter u in [0, 1] and `time` in [0, 1] (control points
// interpolated linearly between time steps first, as Embree does).
CurvePointAt evaluate_curve(const CurvesData& curves, uint32_t segment, float u, float time);

}  // namespace liondance::render
