#include "render/filter.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace liondance::render {

float filter_profile(const PixelFilter& filter, float x) {
  const float r = 0.5f * filter.width;
  if (std::abs(x) > r) return 0;
  switch (filter.type) {
    case FilterType::kBox:
      return 1;
    case FilterType::kGaussian: {
      // sigma = width / 6, shifted so the profile reaches 0 at the support's edge.
      const float sigma = filter.width / 6;
      const auto g = [&](float t) { return std::exp(-t * t / (2 * sigma * sigma)); };
      return std::max(0.0f, g(x) - g(r));
    }
    case FilterType::kBlackmanHarris: {
      const float t = x / filter.width + 0.5f;
      return 0.35875f - 0.48829f * std::cos(2 * kPi * t) + 0.14128f * std::cos(4 * kPi * t) -
             0.01168f * std::cos(6 * kPi * t);
    }
  }
  return 0;
}

namespace {
constexpr int kFilterTable = 256;
std::vector<float> tabulate(const PixelFilter& filter) {
  if (!(filter.width > 0)) throw std::invalid_argument("pixel filter width must be > 0");
  std::vector<float> t(kFilterTable);
  for (int i = 0; i < kFilterTable; ++i) {
    const float x = ((float(i) + 0.5f) / kFilterTable - 0.5f) * filter.width;
    t[size_t(i)] = filter_profile(filter, x);
  }
  return t;
}
}  // namespace

FilterSampler::FilterSampler(const PixelFilter& filter)
    : radius_(0.5f * filter.width), table_(tabulate(filter)) {}

Vec2 FilterSampler::sample(Vec2 u) const {
  const float x = table_.sample_continuous(u.x, nullptr);
  const float y = table_.sample_continuous(u.y, nullptr);
  return {(x - 0.5f) * 2 * radius_, (y - 0.5f) * 2 * radius_};
}

}  // namespace liondance::render
