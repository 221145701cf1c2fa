#pragma once
// Mitsuba-style statistical comparison: instead of a fixed threshold, a per-pixel z-test of the
// test image against the reference mean, using the reference's per-pixel variance of the mean.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "compare/difference.h"
#include "compare/image.h"

namespace liondance::compare {

struct StatisticalOptions {
  double alpha = 0.01;                // significance of the whole image, Sidak-split over pixels
  double min_accept_percent = 99.75;  // PASS when at least this share of pixels accept
};

struct StatisticalResult {
  Verdict verdict = Verdict::kPass;
  std::vector<std::string> channels;  // the channels tested
  std::size_t pixels = 0;
  std::size_t accepted = 0;  // pixels whose channels all accept
  double accept_percent = 100.0;
  double pixel_alpha = 0.0;  // 1 - (1 - alpha)^(1 / pixels)
  double min_p_value = 1.0;
  int min_p_x = -1, min_p_y = -1;
};

// Splits the channels `layer.*` (e.g. "variance.R") off `image`: returns the other channels and
// the layer's, the latter renamed without the prefix ("R"). The layer is empty when absent.
std::pair<Image, Image> split_layer(const Image& image, const std::string& layer);

// `test` and `mean` have equal size and channels (by index); `variance` has the same size and
// provides a channel of the same name for some of them (others are not tested). Throws
// std::invalid_argument when sizes differ or no channel has a variance. When `p_values` is given
// it receives the two-sided p-value of each pixel and tested channel.
StatisticalResult statistical_test(const Image& test, const Image& mean, const Image& variance,
                                   const StatisticalOptions& options = {},
                                   Image* p_values = nullptr);

}  // namespace liondance::compare
