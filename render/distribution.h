#pragma once
// Piecewise-constant distributions for importance sampling: 1D (light selection by power,
// pixel filters) and 2D (environment maps: a marginal over rows, a conditional per row).

#include <cstddef>
#include <vector>

#include "render/math.h"

namespace liondance::render {

class Distribution1D {
 public:
  Distribution1D() = default;
  // `weights` >= 0 (negative or non-finite ones count as 0). All zero: uniform. In double, so
  // that light powers far beyond a float's range still give finite probabilities.
  explicit Distribution1D(const std::vector<double>& weights);

  size_t size() const { return size_; }
  float integral() const { return integral_; }  // sum of the weights / size (the mean)

  // A bin chosen with probability weight/sum; `remapped` returns u rescaled into [0, 1).
  size_t sample_discrete(float u, float* probability, float* remapped = nullptr) const;
  float discrete_probability(size_t i) const;
  // A continuous x in [0, 1) with density pdf (w.r.t. x); `bin` receives its bin.
  float sample_continuous(float u, float* pdf, size_t* bin = nullptr) const;
  float pdf(float x) const;  // density at x in [0, 1)

 private:
  size_t size_ = 0;
  std::vector<double> cdf_;  // size()+1 entries, cdf_[0] = 0, cdf_.back() = 1
  float integral_ = 0;
};

// A density over [0,1)^2 proportional to a width x height table of weights (row-major, row v).
class Distribution2D {
 public:
  Distribution2D() = default;
  Distribution2D(const std::vector<float>& weights, int width, int height);

  // (u, v) in [0,1)^2 and its density w.r.t. du dv.
  Vec2 sample(Vec2 u, float* pdf) const;
  float pdf(Vec2 p) const;
  bool empty() const { return conditional_.empty(); }

 private:
  std::vector<Distribution1D> conditional_;  // one per row
  Distribution1D marginal_;
};

}  // namespace liondance::render
