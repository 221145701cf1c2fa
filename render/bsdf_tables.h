#pragma once
// The directional-albedo tables of the GGX and sheen lobes: their layout, and the quadrature
// that fills them. The quadrature runs at build time (render/tools/make_bsdf_tables.cpp writes
// bsdf_tables.inc, which bsdf.cpp compiles in): a process's first frame does not wait ~0.2 s for
// it, and every machine running the same build uses the same table values (glibc's powf and
// expf take different code paths on different CPUs). docs/render.md has the integrals.

#include <vector>

namespace liondance::render {

inline constexpr float kMinAlpha = 2e-3f;
// Sheen narrower than this (sheen roughness 0.1) is too peaked to integrate reliably.
inline constexpr float kMinSheenAlpha = 1e-2f;

// Nodes at (mu, r) = (i, j) / (kTableSize - 1), r = sqrt(alpha); value index j * kTableSize + i.
inline constexpr int kTableSize = 32;

inline float pow5(float x) {
  const float x2 = x * x;
  return x2 * x2 * x;
}

struct BsdfTableValues {
  // GGX: integral of D G2 / (4 mu_o mu_i) mu_i over the hemisphere, weighted by 1 (e1) and by
  // (1 - v.h)^5 (e2). Sheen: integral of D V mu_i.
  std::vector<float> ggx_e1, ggx_e2, sheen_e;
};

// The quadrature (rows in parallel, each sum in a fixed order with flush-to-zero as in a
// render tile: the same values whatever the thread count).
BsdfTableValues integrate_bsdf_tables();

}  // namespace liondance::render
