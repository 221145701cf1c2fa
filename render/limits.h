#pragma once
// What the renderer can represent, and so what it refuses or clamps (docs/render.md, "Limits").
// A value beyond these is never written as Inf: inputs are refused where they are read, and what
// overflows while rendering is clamped and counted (RenderStats::clamped_samples, write_exr's
// count of half values).

namespace liondance::render {

// The largest radiance a sample, an emitter or an environment texel may carry. Its square
// (a sample variance) still fits a float, and the sum of 2^20 such samples fits a double.
inline constexpr float kMaxRadiance = 1e18f;

// The largest coordinate of a ray origin Embree traces: its ray.valid() asserts every origin and
// direction component within FLT_LARGE = 1.844e18. Cameras beyond this are refused.
inline constexpr float kMaxCoordinate = 1e18f;

// The largest finite half float: half-float EXR layers clamp to it rather than round to Inf.
inline constexpr float kMaxHalf = 65504.0f;

}  // namespace liondance::render
