#include "compare/flip.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "compare/image.h"

namespace liondance::compare {

namespace {

constexpr double kPi = std::numbers::pi;

// The paper's constants: colour compression exponent and error redistribution, feature exponent
// and the feature detector's width in degrees.
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95, kQf = 0.5, kFeatureWidth = 0.082;

// Linear Rec.709 (sRGB primaries, D65) to CIE XYZ and back.
constexpr double kRgbToXyz[3][3] = {{0.4124564, 0.3575761, 0.1804375},
                                    {0.2126729, 0.7151522, 0.0721750},
                                    {0.0193339, 0.1191920, 0.9503041}};
constexpr double kXyzToRgb[3][3] = {{3.2404542, -1.5371385, -0.4985314},
                                    {-0.9692660, 1.8760108, 0.0415560},
                                    {0.0556434, -0.2040259, 1.0572252}};
// The reference white is linear RGB (1,1,1) in XYZ: the rows' sums.
constexpr double kWhite[3] = {kRgbToXyz[0][0] + kRgbToXyz[0][1] + kRgbToXyz[0][2],
                              kRgbToXyz[1][0] + kRgbToXyz[1][1] + kRgbToXyz[1][2],
                              kRgbToXyz[2][0] + kRgbToXyz[2][1] + kRgbToXyz[2][2]};

struct Vec3 {
  double v[3];
};

Vec3 mul(const double m[3][3], const Vec3& a) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i)
    r.v[i] = m[i][0] * a.v[0] + m[i][1] * a.v[1] + m[i][2] * a.v[2];
  return r;
}

// YCxCz: CIELAB without the cube root, linear in XYZ, so spatial filtering there is meaningful.
Vec3 xyz_to_ycxcz(const Vec3& xyz) {
  const double x = xyz.v[0] / kWhite[0], y = xyz.v[1] / kWhite[1], z = xyz.v[2] / kWhite[2];
  return {{116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)}};
}

Vec3 ycxcz_to_xyz(const Vec3& c) {
  const double y = (c.v[0] + 16.0) / 116.0;
  return {{(c.v[1] / 500.0 + y) * kWhite[0], y * kWhite[1], (y - c.v[2] / 200.0) * kWhite[2]}};
}

double lab_f(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

Vec3 xyz_to_lab(const Vec3& xyz) {
  const double fx = lab_f(xyz.v[0] / kWhite[0]), fy = lab_f(xyz.v[1] / kWhite[1]),
               fz = lab_f(xyz.v[2] / kWhite[2]);
  return {{116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)}};
}

// Hunt effect: chroma looks weaker at low luminance, so a and b scale with L / 100.
Vec3 hunt(const Vec3& lab) {
  return {{lab.v[0], 0.01 * lab.v[0] * lab.v[1], 0.01 * lab.v[0] * lab.v[2]}};
}

// HyAB: city-block in lightness, Euclidean in chroma; better than Euclidean for large errors.
double hyab(const Vec3& a, const Vec3& b) {
  return std::fabs(a.v[0] - b.v[0]) + std::hypot(a.v[1] - b.v[1], a.v[2] - b.v[2]);
}

Vec3 linear_rgb_to_hunt_lab(const Vec3& rgb) {
  return hunt(xyz_to_lab(mul(kRgbToXyz, rgb)));
}

// One channel of an image, rows from the top.
struct Plane {
  int width = 0, height = 0;
  std::vector<float> v;
};

// Filters with kx along rows and ky along columns (both of odd length, centred), repeating the
// edge pixels beyond the border. Both passes run along whole rows, so the inner loops vectorise.
Plane convolve(const Plane& in, const std::vector<double>& kx, const std::vector<double>& ky) {
  const int rx = int(kx.size() / 2), ry = int(ky.size() / 2);
  const std::size_t w = std::size_t(in.width);
  Plane tmp{in.width, in.height, std::vector<float>(in.v.size())};
  std::vector<float> padded(w + 2 * std::size_t(rx));
  for (int y = 0; y < in.height; ++y) {
    const float* row = &in.v[std::size_t(y) * w];
    for (std::size_t i = 0; i < padded.size(); ++i)
      padded[i] = row[std::size_t(std::clamp(int(i) - rx, 0, in.width - 1))];
    float* out = &tmp.v[std::size_t(y) * w];
    for (std::size_t x = 0; x < w; ++x) {
      float s = 0.0f;
      for (std::size_t i = 0; i < kx.size(); ++i)
        s += float(kx[i]) * padded[x + i];
      out[x] = s;
    }
  }
  Plane result{in.width, in.height, std::vector<float>(in.v.size(), 0.0f)};
  for (int y = 0; y < in.height; ++y) {
    float* out = &result.v[std::size_t(y) * w];
    for (int i = -ry; i <= ry; ++i) {
      const float k = float(ky[std::size_t(i + ry)]);
      const float* row = &tmp.v[std::size_t(std::clamp(y + i, 0, in.height - 1)) * w];
      for (std::size_t x = 0; x < w; ++x)
        out[x] += k * row[x];
    }
  }
  return result;
}

// Contrast sensitivity of one opponent channel as a sum of (at most two) Gaussians in visual
// angle: a sqrt(pi / b) exp(-pi^2 d^2 / b), parameters from the paper.
struct Csf {
  double a1, b1, a2, b2;
};
constexpr Csf kCsf[3] = {{1.0, 0.0047, 0.0, 1e-5},    // achromatic
                         {1.0, 0.0053, 0.0, 1e-5},    // red-green
                         {34.1, 0.04, 13.5, 0.025}};  // blue-yellow

// Filters a YCxCz channel with its CSF. The 2D kernel is a weighted sum of separable Gaussians,
// all on one radius (3 sigma of the widest), normalised to sum to 1 as a whole.
Plane csf_filter(const Plane& in, const Csf& csf, double ppd) {
  const double widest = 0.04;  // the largest b of all three channels
  const int radius = int(std::ceil(3.0 * std::sqrt(widest / (2.0 * kPi * kPi)) * ppd));
  const double dx = 1.0 / ppd;  // degrees per pixel
  struct Term {
    double weight;
    std::vector<double> g;
  };
  std::vector<Term> terms;
  double total = 0.0;
  for (auto [a, b] : {std::pair{csf.a1, csf.b1}, std::pair{csf.a2, csf.b2}}) {
    if (a == 0.0) continue;
    Term t{a * std::sqrt(kPi / b), {}};
    double line = 0.0;
    for (int i = -radius; i <= radius; ++i) {
      const double d = i * dx;
      t.g.push_back(std::exp(-kPi * kPi * d * d / b));
      line += t.g.back();
    }
    total += t.weight * line * line;
    terms.push_back(std::move(t));
  }
  Plane out{in.width, in.height, std::vector<float>(in.v.size(), 0.0f)};
  for (const Term& t : terms) {
    const Plane part = convolve(in, t.g, t.g);
    const double w = t.weight / total;
    for (std::size_t i = 0; i < out.v.size(); ++i)
      out.v[i] += float(w * part.v[i]);
  }
  return out;
}

// Edge (first derivative) or point (second derivative) detector of a Gaussian with the paper's
// sigma = 0.5 * 0.082 deg. Positive weights sum to 1 and negative ones to -1; the smoothing
// factor across the derivative sums to 1, so the separable product keeps that normalisation.
struct FeatureKernels {
  std::vector<double> smooth, edge, point;
};

FeatureKernels feature_kernels(double ppd) {
  const double sigma = 0.5 * kFeatureWidth * ppd;
  const int radius = int(std::ceil(3.0 * sigma));
  FeatureKernels k;
  for (int i = -radius; i <= radius; ++i) {
    const double g = std::exp(-double(i * i) / (2.0 * sigma * sigma));
    k.smooth.push_back(g);
    k.edge.push_back(-i * g);
    k.point.push_back((double(i * i) / (sigma * sigma) - 1.0) * g);
  }
  auto normalise = [](std::vector<double>& v) {
    double pos = 0.0, neg = 0.0;
    for (double w : v)
      (w > 0 ? pos : neg) += w;
    for (double& w : v)
      w = w > 0 ? w / pos : (w < 0 ? w / -neg : 0.0);
  };
  double sum = 0.0;
  for (double w : k.smooth)
    sum += w;
  for (double& w : k.smooth)
    w /= sum;
  normalise(k.edge);
  normalise(k.point);
  return k;
}

// Gradient magnitudes of edges and points of the achromatic channel.
struct Features {
  Plane edges, points;
};

Features detect_features(const Plane& achromatic, const FeatureKernels& k) {
  auto magnitude = [&](const std::vector<double>& d) {
    Plane gx = convolve(achromatic, d, k.smooth), gy = convolve(achromatic, k.smooth, d);
    for (std::size_t i = 0; i < gx.v.size(); ++i)
      gx.v[i] = std::hypot(gx.v[i], gy.v[i]);
    return gx;
  };
  return {magnitude(k.edge), magnitude(k.point)};
}

// The display image in YCxCz, one plane per channel.
std::array<Plane, 3> to_ycxcz(const std::vector<float>& srgb, int width, int height) {
  std::array<Plane, 3> planes;
  for (Plane& p : planes)
    p = {width, height, std::vector<float>(std::size_t(width) * std::size_t(height))};
  for (std::size_t i = 0; i < planes[0].v.size(); ++i) {
    Vec3 rgb{};
    for (int c = 0; c < 3; ++c)
      rgb.v[c] = srgb_decode(srgb[i * 3 + std::size_t(c)]);
    const Vec3 ycc = xyz_to_ycxcz(mul(kRgbToXyz, rgb));
    for (int c = 0; c < 3; ++c)
      planes[std::size_t(c)].v[i] = float(ycc.v[c]);
  }
  return planes;
}

// What the observer sees of each pixel after the CSF, in Hunt-adjusted L*a*b*.
std::vector<Vec3> perceived_colours(const std::array<Plane, 3>& ycxcz, double ppd) {
  std::array<Plane, 3> filtered;
  for (std::size_t c = 0; c < 3; ++c)
    filtered[c] = csf_filter(ycxcz[c], kCsf[c], ppd);
  std::vector<Vec3> lab(ycxcz[0].v.size());
  for (std::size_t i = 0; i < lab.size(); ++i) {
    Vec3 rgb =
        mul(kXyzToRgb, ycxcz_to_xyz({{filtered[0].v[i], filtered[1].v[i], filtered[2].v[i]}}));
    for (double& v : rgb.v)
      v = std::clamp(v, 0.0, 1.0);  // filtering can leave the gamut
    lab[i] = linear_rgb_to_hunt_lab(rgb);
  }
  return lab;
}

}  // namespace

double pixels_per_degree(double distance_m, double width_m, int width_px) {
  return distance_m * (double(width_px) / width_m) * (kPi / 180.0);
}

double default_pixels_per_degree() {
  return pixels_per_degree(0.7, 0.7, 3840);
}

FlipResult flip(const std::vector<float>& test, const std::vector<float>& reference, int width,
                int height, const FlipOptions& options) {
  const std::size_t n = std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0));
  if (n == 0 || test.size() != n * 3 || reference.size() != n * 3)
    throw std::invalid_argument("flip: the images must both be " + std::to_string(width) + "x" +
                                std::to_string(height) + " RGB");
  if (!(options.pixels_per_degree >= kMinPixelsPerDegree &&
        options.pixels_per_degree <= kMaxPixelsPerDegree)) {
    std::ostringstream message;
    message << "flip: pixels per degree must be in [" << kMinPixelsPerDegree << ", "
            << kMaxPixelsPerDegree << "], got " << options.pixels_per_degree;
    throw std::invalid_argument(message.str());
  }
  const double ppd = options.pixels_per_degree;

  // Colour pipeline: YCxCz, CSF filtering, Hunt-adjusted L*a*b*, HyAB
  const std::array<Plane, 3> ref_ycc = to_ycxcz(reference, width, height);
  const std::array<Plane, 3> test_ycc = to_ycxcz(test, width, height);
  const std::vector<Vec3> ref_lab = perceived_colours(ref_ycc, ppd);
  const std::vector<Vec3> test_lab = perceived_colours(test_ycc, ppd);
  // The largest difference is taken between pure green and pure blue, as in the paper
  const double cmax = std::pow(
      hyab(linear_rgb_to_hunt_lab({{0.0, 1.0, 0.0}}), linear_rgb_to_hunt_lab({{0.0, 0.0, 1.0}})),
      kQc);
  const double pccmax = kPc * cmax;

  // Feature pipeline on the normalised achromatic channel, (Yy + 16) / 116 = Y / Yn
  auto achromatic = [](const Plane& y) {
    Plane a = y;
    for (float& v : a.v)
      v = (v + 16.0f) / 116.0f;
    return a;
  };
  const FeatureKernels kernels = feature_kernels(ppd);
  const Features ref_f = detect_features(achromatic(ref_ycc[0]), kernels);
  const Features test_f = detect_features(achromatic(test_ycc[0]), kernels);

  FlipResult r;
  r.width = width;
  r.height = height;
  r.error.resize(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    // Compress the colour difference, then map [0, pc cmax) to [0, pt) and the rest to [pt, 1]
    const double dc = std::pow(hyab(ref_lab[i], test_lab[i]), kQc);
    double colour =
        dc < pccmax ? kPt / pccmax * dc : kPt + (dc - pccmax) / (cmax - pccmax) * (1 - kPt);
    colour = std::min(colour, 1.0);
    const double edge = std::fabs(double(ref_f.edges.v[i]) - test_f.edges.v[i]);
    const double point = std::fabs(double(ref_f.points.v[i]) - test_f.points.v[i]);
    const double feature = std::pow(std::max(edge, point) / std::numbers::sqrt2, kQf);
    // Feature differences raise the error: colour^(1 - feature)
    const double e = std::pow(colour, 1.0 - std::min(feature, 1.0));
    r.error[i] = float(e);
    sum += e;
    if (e > r.stats.max || r.stats.max_x < 0) {
      r.stats.max = e;
      r.stats.max_x = int(i % std::size_t(width));
      r.stats.max_y = int(i / std::size_t(width));
    }
  }
  r.stats.mean = sum / double(n);

  // Weighted median: the value where the running sum of the sorted values reaches half the total
  std::vector<float> sorted = r.error;
  std::sort(sorted.begin(), sorted.end());
  double running = 0.0;
  for (float v : sorted) {
    running += v;
    if (running >= 0.5 * sum) {
      r.stats.weighted_median = v;
      break;
    }
  }
  if (sum == 0.0) r.stats.weighted_median = 0.0;
  return r;
}

std::array<float, 3> heatmap_colour(float error) {
  // Magma-like control points at 0, 1/4, 1/2, 3/4, 1 (sRGB-encoded), linearly interpolated
  static constexpr float kPoints[5][3] = {{0.001f, 0.000f, 0.016f},
                                          {0.316f, 0.071f, 0.485f},
                                          {0.716f, 0.215f, 0.475f},
                                          {0.987f, 0.536f, 0.382f},
                                          {0.987f, 0.991f, 0.750f}};
  const float t = std::isnan(error) ? 1.0f : std::clamp(error, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(int(t), 3);
  const float f = t - float(i);
  std::array<float, 3> rgb{};
  for (int c = 0; c < 3; ++c)
    rgb[std::size_t(c)] = kPoints[i][c] + f * (kPoints[i + 1][c] - kPoints[i][c]);
  return rgb;
}

void write_flip_heatmap(const std::filesystem::path& path, const FlipResult& result) {
  std::vector<float> rgb(result.error.size() * 3);
  for (std::size_t i = 0; i < result.error.size(); ++i) {
    const std::array<float, 3> c = heatmap_colour(result.error[i]);
    std::copy(c.begin(), c.end(), rgb.begin() + std::ptrdiff_t(i * 3));
  }
  write_8bit(path, result.width, result.height, 3, rgb.data());
}

}  // namespace liondance::compare
