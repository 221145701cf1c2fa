// The albedo tables compiled in at build time (render/bsdf_tables.h) are the quadrature's values,
// and the quadrature gives the same bits whatever the thread count.

#include "render/bsdf_tables.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/task_arena.h>

#include <cstring>

#include "render/bsdf.h"

namespace lr = liondance::render;

namespace {

TEST(BsdfTables, QuadratureIsTheSameOnOneThreadAndOnTwo) {
  lr::BsdfTableValues one, two;
  tbb::task_arena(1).execute([&] { one = lr::integrate_bsdf_tables(); });
  tbb::task_arena(2).execute([&] { two = lr::integrate_bsdf_tables(); });
  const std::size_t bytes = one.ggx_e1.size() * sizeof(float);
  ASSERT_EQ(one.ggx_e1.size(), std::size_t(lr::kTableSize * lr::kTableSize));
  EXPECT_EQ(std::memcmp(one.ggx_e1.data(), two.ggx_e1.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(one.ggx_e2.data(), two.ggx_e2.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(one.sheen_e.data(), two.sheen_e.data(), bytes), 0);
}

TEST(BsdfTables, CompiledTablesHoldTheQuadratureAtEveryNode) {
  const lr::BsdfTableValues t = lr::integrate_bsdf_tables();
  const int n = lr::kTableSize;
  int checked = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float mu = float(i) / float(n - 1), r = float(j) / float(n - 1);
      const std::size_t k = std::size_t(j * n + i);
      // At a node the bilinear lookup is the node's value (up to the rounding of mu * (n - 1)).
      EXPECT_NEAR(lr::ggx::albedo(mu, r * r, 1.0f, 1.0f), t.ggx_e1[k], 2e-6f) << i << "," << j;
      EXPECT_NEAR(lr::ggx::albedo(mu, r * r, 0.0f, 1.0f), t.ggx_e2[k], 2e-6f) << i << "," << j;
      EXPECT_NEAR(lr::sheen::albedo(mu, r * r), t.sheen_e[k], 2e-6f) << i << "," << j;
      ++checked;
    }
  EXPECT_EQ(checked, n * n);
  // And they are albedos (Ggx.TabulatedAlbedoMatchesSampling checks them against sampling).
  for (const auto* table : {&t.ggx_e1, &t.ggx_e2, &t.sheen_e})
    for (float v : *table) {
      EXPECT_GE(v, 0.0f);
      EXPECT_LE(v, 1.0f);
    }
}

}  // namespace
