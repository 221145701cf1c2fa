#pragma once
// Pixel filters by filter importance sampling: a sample's film offset is drawn from the filter
// itself (separable, tabulated), so every sample has weight 1 and touches only its own pixel.

#include <vector>

#include "render/math.h"
#include "render/scene.h"

namespace liondance::render {

// The filter's 1D profile at offset x (pixels) from the pixel centre; 0 outside width / 2.
float filter_profile(const PixelFilter& filter, float x);

class FilterSampler {
 public:
  explicit FilterSampler(const PixelFilter& filter);
  // An offset from the pixel centre in pixels, distributed as the (tabulated) filter.
  Vec2 sample(Vec2 u) const;
  float radius() const { return radius_; }

 private:
  float offset(float u) const;

  float radius_;
  // The inverse of the tabulated profile's CDF at kInverse + 1 evenly spaced u, in [0, 1]
  // of the support: a sample is one lookup and a lerp instead of a binary search.
  std::vector<float> inverse_;
};

}  // namespace liondance::render
