#include "render/filter.h"

#include <algorithm>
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

FilterSampler::FilterSampler(const PixelFilter& filter) : radius_(0.5f * filter.width) {
  // CDF of the piecewise-constant tabulated profile, then its inverse on an even u grid.
  const std::vector<float> f = tabulate(filter);
  std::vector<double> cdf(f.size() + 1, 0.0);
  for (size_t i = 0; i < f.size(); ++i)
    cdf[i + 1] = cdf[i] + std::max(0.0, double(f[i]));
  if (!(cdf.back() > 0)) throw std::invalid_argument("pixel filter has no weight");
  constexpr int kInverse = 4096;
  inverse_.resize(kInverse + 1);
  size_t bin = 0;
  for (int k = 0; k <= kInverse; ++k) {
    const double target = cdf.back() * double(k) / kInverse;
    while (bin + 1 < f.size() && cdf[bin + 1] < target)
      ++bin;
    const double width = cdf[bin + 1] - cdf[bin];
    const double frac = width > 0 ? std::clamp((target - cdf[bin]) / width, 0.0, 1.0) : 0.0;
    inverse_[size_t(k)] = float((double(bin) + frac) / double(f.size()));
  }
}

float FilterSampler::offset(float u) const {
  const float x = u * float(inverse_.size() - 1);
  const size_t i = std::min(size_t(x), inverse_.size() - 2);
  const float t = x - float(i);
  const float v = inverse_[i] + (inverse_[i + 1] - inverse_[i]) * t;
  return (v - 0.5f) * 2 * radius_;
}

Vec2 FilterSampler::sample(Vec2 u) const {
  return {offset(u.x), offset(u.y)};
}

}  // namespace liondance::render
