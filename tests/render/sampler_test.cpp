#include "render/sampler.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace lr = liondance::render;

namespace {

TEST(Sobol, FirstDimensionsMatchTheKnownSequence) {
  // Dimension 0 is van der Corput; dimension 1 the classic second Sobol dimension.
  const float expect0[] = {0, 0.5f, 0.25f, 0.75f};
  for (uint32_t i = 0; i < 4; ++i)
    EXPECT_EQ(lr::sobol::to_unit_float(lr::sobol::sample(i, 0)), expect0[i]);
  const float expect1[] = {0, 0.5f, 0.75f, 0.25f};
  for (uint32_t i = 0; i < 4; ++i)
    EXPECT_EQ(lr::sobol::to_unit_float(lr::sobol::sample(i, 1)), expect1[i]);
}

TEST(Sampler, ValuesLieInTheUnitInterval) {
  for (uint32_t i = 0; i < 2000; ++i) {
    lr::Sampler s(3, 5, i, 1, 42);
    const lr::Sample4 c = s.get4d();
    for (float v : c.v) {
      ASSERT_GE(v, 0.0f);
      ASSERT_LT(v, 1.0f);
    }
    for (int k = 0; k < 20; ++k) {
      const float a = s.get1d();
      const lr::Vec2 b = s.get2d();
      ASSERT_TRUE(a >= 0 && a < 1 && b.x >= 0 && b.x < 1 && b.y >= 0 && b.y < 1);
    }
  }
}

// Every elementary interval of area 2^-k holds exactly one of the first 2^k points.
void expect_net(const std::vector<lr::Vec2>& points, int k) {
  for (int a = 0; a <= k; ++a) {
    const int nx = 1 << a, ny = 1 << (k - a);
    std::vector<int> counts(size_t(nx * ny), 0);
    for (const lr::Vec2& p : points)
      ++counts[size_t(int(p.y * float(ny)) * nx + int(p.x * float(nx)))];
    for (int c : counts)
      ASSERT_EQ(c, 1) << "k " << k << " shape " << nx << "x" << ny;
  }
}

TEST(Sampler, EachSlotStratifiesAsAZeroTwoNet) {
  for (int k = 1; k <= 8; ++k) {
    std::vector<lr::Vec2> camera, bounce;
    for (uint32_t i = 0; i < (1u << k); ++i) {
      lr::Sampler s(10, 20, i, 3, 9);
      const lr::Sample4 c = s.get4d();
      camera.push_back({c.v[0], c.v[1]});
      s.get1d();
      bounce.push_back(s.get2d());
    }
    expect_net(camera, k);
    expect_net(bounce, k);
  }
}

TEST(Sampler, DeterministicAndDecorrelatedAcrossPixelsFramesAndSeeds) {
  const auto first = [](int x, int y, uint32_t i, int frame, uint32_t seed) {
    lr::Sampler s(x, y, i, frame, seed);
    s.get4d();
    return s.get2d().x;
  };
  EXPECT_EQ(first(1, 2, 3, 4, 5), first(1, 2, 3, 4, 5));
  std::set<float> distinct;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      distinct.insert(first(x, y, 0, 0, 0));
  EXPECT_GT(distinct.size(), 60u);
  EXPECT_NE(first(1, 2, 3, 4, 5), first(1, 2, 3, 5, 5));
  EXPECT_NE(first(1, 2, 3, 4, 5), first(1, 2, 3, 4, 6));
  // Slots of the same sample differ from each other too.
  lr::Sampler s(0, 0, 0, 0, 0);
  EXPECT_NE(s.get1d(), s.get1d());
}

TEST(Sampler, ScramblingIsUnbiasedOnAverage) {
  // Mean of one slot over many pixels and samples is 1/2.
  double sum = 0;
  int n = 0;
  for (int x = 0; x < 64; ++x)
    for (uint32_t i = 0; i < 16; ++i, ++n) {
      lr::Sampler s(x, 0, i, 0, 0);
      sum += s.get1d();
    }
  EXPECT_NEAR(sum / n, 0.5, 0.02);
}

}  // namespace
