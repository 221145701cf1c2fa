#pragma once
// Curves as Embree geometries (render/embree_scene.h uses them; not for use outside render/):
// the geometry type of each basis, FLOAT4 vertex buffers per time step, and the filter that
// lets a ray leaving a fibre skip that fibre.

#include <embree3/rtcore.h>

#include <vector>

#include "render/curves.h"

namespace liondance::render {

// The intersect context a ray carries, extended with the fibre segment it must not hit again
// (geometry RTC_INVALID_GEOMETRY_ID: none). Embree hands the filter the pointer it was given.
struct SkipContext {
  RTCIntersectContext context;
  unsigned geometry = RTC_INVALID_GEOMETRY_ID;
  unsigned segment = 0;
  float distance = 0;
};

// A new committed Embree curve geometry for `curves`: its points shared (not copied) as one
// FLOAT4 vertex buffer per time step, so `curves` must outlive the geometry; a UINT index buffer
// of each segment's first control point; the skip filter for intersect and occlusion rays.
RTCGeometry make_curve_geometry(RTCDevice device, const CurvesData& curves,
                                RTCBuildQuality quality);

// Points a curve geometry's vertex buffer of one time step at `points` (for refits); they must
// outlive the geometry or the next call.
void share_curve_points(RTCGeometry geom, unsigned step, const std::vector<CurvePoint>& points);

}  // namespace liondance::render
