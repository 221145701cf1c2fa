#include "compare/statistical.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace liondance::compare {

std::pair<Image, Image> split_layer(const Image& image, const std::string& layer) {
  const std::string prefix = layer + ".";
  std::vector<int> rest, inside;
  for (int c = 0; c < image.channel_count(); ++c)
    (image.channels[std::size_t(c)].starts_with(prefix) ? inside : rest).push_back(c);
  std::pair<Image, Image> parts{select_channels(image, rest), select_channels(image, inside)};
  for (std::string& name : parts.second.channels)
    name = name.substr(prefix.size());
  return parts;
}

StatisticalResult statistical_test(const Image& test, const Image& mean, const Image& variance,
                                   const StatisticalOptions& options, Image* p_values) {
  if (test.width != mean.width || test.height != mean.height ||
      test.channel_count() != mean.channel_count())
    throw std::invalid_argument("statistical test: the test and reference images differ in size");
  if (variance.width != mean.width || variance.height != mean.height)
    throw std::invalid_argument("statistical test: the variance image is " +
                                std::to_string(variance.width) + "x" +
                                std::to_string(variance.height) + ", the reference " +
                                std::to_string(mean.width) + "x" + std::to_string(mean.height));

  // Pair each reference channel with its variance by name
  std::vector<std::pair<int, int>> tested;  // (image channel, variance channel)
  StatisticalResult r;
  for (int c = 0; c < mean.channel_count(); ++c) {
    const int v = variance.find_channel(mean.channels[std::size_t(c)]);
    if (v < 0) continue;
    tested.push_back({c, v});
    r.channels.push_back(mean.channels[std::size_t(c)]);
  }
  if (tested.empty())
    throw std::invalid_argument("statistical test: no reference channel has a variance");

  // Sidak: the per-pixel level that keeps the whole image's false rejection rate at alpha
  r.pixels = mean.pixel_count();
  r.pixel_alpha = -std::expm1(std::log1p(-options.alpha) / double(r.pixels));
  Image p_image;
  p_image.width = mean.width;
  p_image.height = mean.height;
  p_image.channels = r.channels;
  p_image.pixels.resize(r.pixels * tested.size());

  for (int y = 0; y < mean.height; ++y)
    for (int x = 0; x < mean.width; ++x) {
      bool accept = true;
      for (std::size_t k = 0; k < tested.size(); ++k) {
        const double t = test.at(x, y, tested[k].first), m = mean.at(x, y, tested[k].first);
        const double var = variance.at(x, y, tested[k].second);
        // Two-sided p-value of z = (t - m) / sqrt(var); no variance means exact equality
        double p;
        if (std::isnan(t) || std::isnan(m) || std::isnan(var) || var < 0.0)
          p = 0.0;
        else if (var == 0.0)
          p = t == m ? 1.0 : 0.0;
        else
          p = std::erfc(std::fabs(t - m) / std::sqrt(var) / std::numbers::sqrt2);
        p_image.pixels[(std::size_t(y) * std::size_t(mean.width) + std::size_t(x)) * tested.size() +
                       k] = float(p);
        if (p < r.min_p_value || r.min_p_x < 0) {
          r.min_p_value = p;
          r.min_p_x = x;
          r.min_p_y = y;
        }
        accept = accept && p >= r.pixel_alpha;
      }
      r.accepted += accept ? 1 : 0;
    }
  r.accept_percent = 100.0 * double(r.accepted) / double(r.pixels);
  // Compare counts, not rounded percentages: accepted * 100 >= min_percent * pixels
  r.verdict = double(r.accepted) * 100.0 >= options.min_accept_percent * double(r.pixels)
                  ? Verdict::kPass
                  : Verdict::kFailure;
  if (p_values) *p_values = std::move(p_image);
  return r;
}

}  // namespace liondance::compare
