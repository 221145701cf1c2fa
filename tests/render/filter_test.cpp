#include "render/filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/sampler.h"

namespace lr = liondance::render;

namespace {

// Second moment of the filter's profile over its support, by quadrature.
double profile_variance(const lr::PixelFilter& f) {
  double num = 0, den = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = ((i + 0.5) / n - 0.5) * f.width;
    const double w = lr::filter_profile(f, float(x));
    num += x * x * w;
    den += w;
  }
  return num / den;
}

TEST(FilterImportanceSampling, OffsetsFollowTheFilterAndStayInItsSupport) {
  for (const lr::FilterType type :
       {lr::FilterType::kBox, lr::FilterType::kGaussian, lr::FilterType::kBlackmanHarris})
    for (const float width : {1.0f, 1.5f, 3.0f}) {
      const lr::PixelFilter filter{type, width};
      const lr::FilterSampler sampler(filter);
      double sum = 0, sum2 = 0;
      const int n = 1 << 14;
      for (int i = 0; i < n; ++i) {
        lr::Sampler s(0, 0, uint32_t(i), 0, 0);
        const lr::Sample4 u = s.get4d();
        const lr::Vec2 d = sampler.sample({u.v[0], u.v[1]});
        ASSERT_LE(std::abs(d.x), 0.5f * width);
        ASSERT_LE(std::abs(d.y), 0.5f * width);
        sum += d.x;
        sum2 += double(d.x) * d.x;
      }
      EXPECT_NEAR(sum / n, 0, 0.01 * width);
      EXPECT_NEAR(sum2 / n, profile_variance(filter), 0.02 * profile_variance(filter))
          << int(type) << " width " << width;
    }
}

TEST(FilterImportanceSampling, ProfilesArePeakedAtTheCentreAndZeroOutside) {
  const lr::PixelFilter bh{lr::FilterType::kBlackmanHarris, 1.5f};
  EXPECT_NEAR(lr::filter_profile(bh, 0), 1.0, 1e-5);
  EXPECT_NEAR(lr::filter_profile(bh, 0.75f), 0.0, 1e-4);
  EXPECT_EQ(lr::filter_profile(bh, 0.8f), 0);
  const lr::PixelFilter g{lr::FilterType::kGaussian, 2};
  EXPECT_GT(lr::filter_profile(g, 0), lr::filter_profile(g, 0.5f));
  EXPECT_EQ(lr::filter_profile(g, 1.01f), 0);
}

}  // namespace
