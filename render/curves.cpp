#include "render/curves.h"

#include <cmath>
#include <stdexcept>

namespace liondance::render {

namespace {
// A little slack beyond [0, 1]: colours converted into a working space round
constexpr float kColourSlack = 1e-3f;
}  // namespace

int basis_order(Curves::Basis basis) {
  return basis == Curves::Basis::kRoundLinear || basis == Curves::Basis::kFlatLinear ? 2 : 4;
}

bool basis_is_flat(Curves::Basis basis) {
  return basis == Curves::Basis::kFlatBSpline || basis == Curves::Basis::kFlatLinear;
}

CurvesData prepare_curves(const Curves& curves) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("curves '" + curves.name + "': " + what);
  };
  if (curves.control_points.empty()) fail("no time steps");
  if (curves.control_points.size() > 129) fail("more than 129 time steps");
  const size_t n = curves.control_points[0].size();
  for (const auto& step : curves.control_points)
    if (step.size() != n) fail("time steps have different point counts");
  if (!curves.colours.empty() && curves.colours.size() != curves.points_per_strand.size())
    fail("colours has " + std::to_string(curves.colours.size()) + " entries for " +
         std::to_string(curves.points_per_strand.size()) + " strands");
  for (size_t i = 0; i < curves.colours.size(); ++i) {
    const RGB& c = curves.colours[i];
    const float lo = -kColourSlack, hi = 1 + kColourSlack;
    if (!c.is_finite() || c.r < lo || c.g < lo || c.b < lo || c.max_component() > hi)
      fail("strand " + std::to_string(i) + ": colour outside [0, 1]");
  }

  CurvesData data;
  data.name = curves.name;
  data.material = curves.material;
  data.basis = curves.basis;
  data.colours = curves.colours;
  data.strand_count = curves.points_per_strand.size();

  // Segments: a cubic B-spline strand of k points has k - 3 (one per window of 4), a Bezier one
  // (k - 1) / 3 (sharing end points), a linear one k - 1
  const int order = basis_order(curves.basis);
  const bool bezier = curves.basis == Curves::Basis::kRoundBezier;
  uint64_t first = 0;
  data.segments.reserve(n);  // a strand has fewer segments than points
  data.segment_strand.reserve(n);
  for (size_t i = 0; i < curves.points_per_strand.size(); ++i) {
    const uint32_t k = curves.points_per_strand[i];
    const auto strand_fail = [&](const std::string& what) {
      fail("strand " + std::to_string(i) + " has " + std::to_string(k) + " points; " + what);
    };
    if (k < uint32_t(order)) strand_fail("its basis needs at least " + std::to_string(order));
    if (bezier && (k - 1) % 3 != 0) strand_fail("a Bezier strand needs 3 m + 1");
    if (first + k > n)
      fail("points_per_strand adds up to more than the " + std::to_string(n) + " control points");
    const uint32_t step = bezier ? 3 : 1;
    for (uint32_t s = 0; s + uint32_t(order) <= k; s += step) {
      data.segments.push_back(uint32_t(first) + s);
      data.segment_strand.push_back(uint32_t(i));
    }
    first += k;
  }
  if (first != n)
    fail("points_per_strand adds up to " + std::to_string(first) + " of " + std::to_string(n) +
         " control points");

  // Bake the transform; a radius scales with the transform's mean linear scale
  const Mat4& m = curves.transform;
  const float det = m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
                    m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
                    m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
  const float radius_scale = std::cbrt(std::abs(det));
  data.points.resize(curves.control_points.size());
  for (size_t s = 0; s < curves.control_points.size(); ++s) {
    data.points[s].reserve(n);
    for (size_t j = 0; j < n; ++j) {
      const CurvePoint& c = curves.control_points[s][j];
      if (!isfinite(c.position) || !std::isfinite(c.radius) || c.radius < 0)
        fail("control point " + std::to_string(j) + " of time step " + std::to_string(s) +
             " is not finite or has a negative radius");
      data.points[s].push_back({m.point(c.position), c.radius * radius_scale});
    }
  }
  return data;
}

namespace {

struct Point4 {
  Vec3 p;
  float r;
};

Point4 point_at(const CurvesData& curves, uint32_t index, float time) {
  const auto& steps = curves.points;
  if (steps.size() == 1) return {steps[0][index].position, steps[0][index].radius};
  const float f = std::clamp(time, 0.0f, 1.0f) * float(steps.size() - 1);
  const size_t s0 = std::min(size_t(f), steps.size() - 2);
  const float w = f - float(s0);
  const CurvePoint& a = steps[s0][index];
  const CurvePoint& b = steps[s0 + 1][index];
  return {a.position * (1 - w) + b.position * w, a.radius * (1 - w) + b.radius * w};
}

}  // namespace

CurvePointAt evaluate_curve(const CurvesData& curves, uint32_t segment, float u, float time) {
  const uint32_t first = curves.segments[segment];
  const float t = std::clamp(u, 0.0f, 1.0f), s = 1 - t;
  CurvePointAt out;
  if (basis_order(curves.basis) == 2) {
    const Point4 a = point_at(curves, first, time), b = point_at(curves, first + 1, time);
    out.position = a.p * s + b.p * t;
    out.tangent = b.p - a.p;
    out.radius = a.r * s + b.r * t;
    return out;
  }
  Point4 c[4];
  for (uint32_t k = 0; k < 4; ++k)
    c[k] = point_at(curves, first + k, time);
  float w[4], dw[4];
  if (curves.basis == Curves::Basis::kRoundBezier) {
    w[0] = s * s * s, w[1] = 3 * t * s * s, w[2] = 3 * t * t * s, w[3] = t * t * t;
    dw[0] = -3 * s * s, dw[1] = 3 * s * s - 6 * t * s, dw[2] = 6 * t * s - 3 * t * t,
    dw[3] = 3 * t * t;
  } else {  // uniform cubic B-spline
    w[0] = s * s * s / 6, w[1] = (3 * t * t * t - 6 * t * t + 4) / 6,
    w[2] = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, w[3] = t * t * t / 6;
    dw[0] = -s * s / 2, dw[1] = (3 * t * t - 4 * t) / 2, dw[2] = (-3 * t * t + 2 * t + 1) / 2,
    dw[3] = t * t / 2;
  }
  for (int k = 0; k < 4; ++k) {
    out.position += c[k].p * w[k];
    out.tangent += c[k].p * dw[k];
    out.radius += c[k].r * w[k];
  }
  // A root or tip pinned by repeated points has a zero derivative there: use the chord
  if (!(dot(out.tangent, out.tangent) > 1e-20f)) out.tangent = c[3].p - c[0].p;
  return out;
}

}  // namespace liondance::render
