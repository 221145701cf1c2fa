#include "render/embree_curves.h"

#include <algorithm>

namespace liondance::render {

namespace {

static_assert(sizeof(CurvePoint) == 4 * sizeof(float), "CurvePoint is Embree's FLOAT4 vertex");

// Intersect and occlusion filter of every curve geometry: drops hits on the fibre segment the
// ray leaves, and on its neighbours nearer than the skip distance.
void skip_own_fibre(const RTCFilterFunctionNArguments* args) {
  const auto* skip = reinterpret_cast<const SkipContext*>(args->context);
  if (skip->geometry == RTC_INVALID_GEOMETRY_ID) return;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (RTCHitN_geomID(args->hit, args->N, i) != skip->geometry) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const bool neighbour = prim + 1 == skip->segment || prim == skip->segment + 1;
    if (prim == skip->segment ||
        (neighbour && RTCRayN_tfar(args->ray, args->N, i) < skip->distance))
      args->valid[i] = 0;
  }
}

RTCGeometryType curve_type(Curves::Basis basis) {
  switch (basis) {
    case Curves::Basis::kRoundBSpline:
      return RTC_GEOMETRY_TYPE_ROUND_BSPLINE_CURVE;
    case Curves::Basis::kRoundBezier:
      return RTC_GEOMETRY_TYPE_ROUND_BEZIER_CURVE;
    case Curves::Basis::kRoundLinear:
      return RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE;
    case Curves::Basis::kFlatBSpline:
      return RTC_GEOMETRY_TYPE_FLAT_BSPLINE_CURVE;
    case Curves::Basis::kFlatLinear:
      return RTC_GEOMETRY_TYPE_FLAT_LINEAR_CURVE;
  }
  return RTC_GEOMETRY_TYPE_ROUND_BSPLINE_CURVE;
}

}  // namespace

void share_curve_points(RTCGeometry geom, unsigned step, const std::vector<CurvePoint>& points) {
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, step, RTC_FORMAT_FLOAT4, points.data(),
                             0, sizeof(CurvePoint), points.size());
}

RTCGeometry make_curve_geometry(RTCDevice device, const CurvesData& curves,
                                RTCBuildQuality quality) {
  RTCGeometry geom = rtcNewGeometry(device, curve_type(curves.basis));
  const unsigned steps = unsigned(curves.points.size());
  rtcSetGeometryTimeStepCount(geom, steps);
  for (unsigned s = 0; s < steps; ++s)
    share_curve_points(geom, s, curves.points[s]);
  auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(uint32_t), curves.segments.size()));
  std::copy(curves.segments.begin(), curves.segments.end(), idx);
  rtcSetGeometryIntersectFilterFunction(geom, skip_own_fibre);
  rtcSetGeometryOccludedFilterFunction(geom, skip_own_fibre);
  rtcSetGeometryBuildQuality(geom, quality);
  rtcCommitGeometry(geom);
  return geom;
}

}  // namespace liondance::render
