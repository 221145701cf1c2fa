#include "render/distribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liondance::render {

Distribution1D::Distribution1D(const std::vector<double>& weights) : size_(weights.size()) {
  if (weights.empty()) throw std::invalid_argument("Distribution1D: no weights");
  // Accumulate in double so the table is exact enough for millions of entries.
  cdf_.assign(size_ + 1, 0.0);
  for (size_t i = 0; i < size_; ++i) {
    const double w = weights[i];
    cdf_[i + 1] = cdf_[i] + (w > 0 && std::isfinite(w) ? w : 0.0);
  }
  double total = cdf_.back();
  if (!std::isfinite(total)) {
    // Finite weights whose sum overflows: the same distribution from weights scaled down.
    const double scale = 0x1p-64;
    for (size_t i = 0; i < size_; ++i) {
      const double w = weights[i];
      cdf_[i + 1] = cdf_[i] + (w > 0 && std::isfinite(w) ? w * scale : 0.0);
    }
    total = cdf_.back() / scale;
  }
  integral_ = float(total / double(size_));
  if (total <= 0) {
    for (size_t i = 0; i <= size_; ++i)
      cdf_[i] = double(i) / double(size_);
    integral_ = 0;  // remembers that the weights were all zero
    return;
  }
  const double sum = cdf_.back();
  for (double& c : cdf_)
    c /= sum;
  cdf_.back() = 1.0;
}

size_t Distribution1D::sample_discrete(float u, float* probability, float* remapped) const {
  // The last bin whose cdf start is <= u, skipping empty bins.
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), double(u));
  size_t i = size_t(std::max<std::ptrdiff_t>(0, (it - cdf_.begin()) - 1));
  i = std::min(i, size_ - 1);
  while (cdf_[i + 1] - cdf_[i] <= 0 && i > 0)
    --i;
  const double p = cdf_[i + 1] - cdf_[i];
  if (probability) *probability = float(p);
  if (remapped) *remapped = std::min(float((double(u) - cdf_[i]) / p), 0x1.fffffep-1f);
  return i;
}

float Distribution1D::discrete_probability(size_t i) const {
  return float(cdf_[i + 1] - cdf_[i]);
}

float Distribution1D::sample_continuous(float u, float* pdf, size_t* bin) const {
  float remapped = 0;
  float p = 0;
  const size_t i = sample_discrete(u, &p, &remapped);
  if (pdf) *pdf = p * float(size_);
  if (bin) *bin = i;
  return std::min((float(i) + remapped) / float(size_), 0x1.fffffep-1f);
}

float Distribution1D::pdf(float x) const {
  if (!(x >= 0 && x < 1)) return 0;
  const size_t i = std::min(size_t(x * float(size_)), size_ - 1);
  return discrete_probability(i) * float(size_);
}

Distribution2D::Distribution2D(const std::vector<float>& weights, int width, int height) {
  if (width <= 0 || height <= 0 || weights.size() != size_t(width) * size_t(height))
    throw std::invalid_argument("Distribution2D: table size does not match width*height");
  std::vector<double> row_sums(static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) {
    const std::vector<double> row(weights.begin() + std::ptrdiff_t(y) * width,
                                  weights.begin() + std::ptrdiff_t(y + 1) * width);
    conditional_.emplace_back(row);
    row_sums[size_t(y)] = conditional_.back().integral();
  }
  marginal_ = Distribution1D(row_sums);
}

Vec2 Distribution2D::sample(Vec2 u, float* pdf) const {
  float pdf_v = 0, pdf_u = 0;
  size_t row = 0;
  const float v = marginal_.sample_continuous(u.y, &pdf_v, &row);
  const float x = conditional_[row].sample_continuous(u.x, &pdf_u);
  if (pdf) *pdf = pdf_v * pdf_u;
  return {x, v};
}

float Distribution2D::pdf(Vec2 p) const {
  if (!(p.y >= 0 && p.y < 1)) return 0;
  const size_t row = std::min(size_t(p.y * float(conditional_.size())), conditional_.size() - 1);
  return marginal_.pdf(p.y) * conditional_[row].pdf(p.x);
}

}  // namespace liondance::render
