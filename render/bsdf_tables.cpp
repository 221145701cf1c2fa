#include "render/bsdf_tables.h"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/bsdf.h"
#include "render/flush_denormals.h"
#include "render/sampler.h"

namespace liondance::render {

namespace {

constexpr int kTableSamples = 1024;
constexpr int kSheenTableSamples = 4096;

Vec3 direction_from_mu(float mu) {
  mu = std::max(mu, 1e-3f);
  return {std::sqrt(std::max(0.0f, 1 - mu * mu)), 0, mu};
}

// 2D points of a (0,2)-sequence for the tables' quadrature (Sobol dimensions 0 and 1).
Vec2 quadrature_point(int k) {
  return {sobol::to_unit_float(sobol::sample(uint32_t(k), 0)),
          sobol::to_unit_float(sobol::sample(uint32_t(k), 1))};
}

// Rows in parallel; each entry's sum runs in a fixed order. Isolated, so that a thread waiting
// here picks up no unrelated work.
template <class Row>
void parallel_rows(const Row& row) {
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(0, kTableSize, [&](int j) {
      ScopedFlushDenormals ftz;  // as in a render tile, whichever thread computes the row
      row(j);
    });
  });
}

void integrate_ggx(std::vector<float>& e1, std::vector<float>& e2) {
  parallel_rows([&](int j) {
    const float r = float(j) / float(kTableSize - 1);
    const float alpha = std::max(r * r, kMinAlpha);
    for (int i = 0; i < kTableSize; ++i) {
      const Vec3 wo = direction_from_mu(float(i) / float(kTableSize - 1));
      double s1 = 0, s2 = 0;
      for (int k = 0; k < kTableSamples; ++k) {
        // VNDF sampling: the estimator of the F = 1 albedo is G2 / G1(wo).
        const Vec3 h = ggx::sample_visible_normal(wo, alpha, quadrature_point(k));
        const float vh = dot(wo, h);
        const Vec3 wi = h * (2 * vh) - wo;
        if (wi.z <= 0) continue;
        const float w = ggx::g2(wo, wi, alpha) / ggx::g1(wo, alpha);
        s1 += w;
        s2 += w * pow5(1 - std::max(0.0f, vh));
      }
      e1[std::size_t(j * kTableSize + i)] = float(s1 / kTableSamples);
      e2[std::size_t(j * kTableSize + i)] = float(s2 / kTableSamples);
    }
  });
}

void integrate_sheen(std::vector<float>& e) {
  parallel_rows([&](int j) {
    const float r = float(j) / float(kTableSize - 1);
    const float alpha = std::max(r * r, kMinSheenAlpha);
    for (int i = 0; i < kTableSize; ++i) {
      const Vec3 wo = direction_from_mu(float(i) / float(kTableSize - 1));
      double s = 0;
      for (int k = 0; k < kSheenTableSamples; ++k) {
        const Vec3 wi = sample_uniform_hemisphere(quadrature_point(k));
        const Vec3 h = normalize(wo + wi);
        s += sheen::d(h, alpha) * sheen::v(wo, wi, alpha) * wi.z * (2 * kPi);
      }
      e[std::size_t(j * kTableSize + i)] = float(std::min(1.0, s / kSheenTableSamples));
    }
  });
}

}  // namespace

BsdfTableValues integrate_bsdf_tables() {
  const std::size_t n = std::size_t(kTableSize) * kTableSize;
  BsdfTableValues t{std::vector<float>(n), std::vector<float>(n), std::vector<float>(n)};
  integrate_ggx(t.ggx_e1, t.ggx_e2);
  integrate_sheen(t.sheen_e);
  return t;
}

}  // namespace liondance::render
