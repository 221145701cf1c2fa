#include "cast/costume_pattern.h"

#include <algorithm>
#include <cmath>

#include "anim/math.h"

namespace liondance::cast {

using anim::smooth5;

namespace {

constexpr int kScalesAlong = 36;   // rows of scales from head to tail (~8 cm each)
constexpr int kScalesAcross = 20;  // scales from hem to hem
constexpr double kHem = 0.06;      // trim width at each hem, in v
constexpr double kSpine = 0.035;   // half width of the spine's trim, in v

std::array<float, 3> mix(const std::array<float, 3>& a, const std::array<float, 3>& b, double t) {
  return {float(a[0] + (b[0] - a[0]) * t), float(a[1] + (b[1] - a[1]) * t),
          float(a[2] + (b[2] - a[2]) * t)};
}

std::uint8_t srgb8(float linear) {
  const double c = std::clamp(double(linear), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return std::uint8_t(std::lround(255.0 * s));
}

// Fish scales, overlapping towards the tail: rows along u, every other row shifted half a
// scale; a point shows the scale of the latest row whose disc holds it. Returns 0 in a scale's
// middle rising to 1 at its rim, and a shading term.
double scale_rim(double u, double v) {
  const double x = u * kScalesAlong, y = v * kScalesAcross;
  const double radius = 0.62;
  for (int row = int(std::floor(x)) + 1; row >= int(std::floor(x)) - 1; --row) {
    const double shift = (row & 1) ? 0.5 : 0.0;
    const double j = std::round(y - shift);
    for (double cy : {j + shift, j + shift - 1, j + shift + 1}) {
      const double dx = x - row, dy = y - cy;
      const double d = std::sqrt(dx * dx + dy * dy) / radius;
      if (d < 1.0 && dx <= 0.0) return d;  // the half disc facing the head
    }
  }
  return 1.0;
}

}  // namespace

const std::vector<CostumeScheme>& costume_schemes() {
  static const std::vector<CostumeScheme> schemes = {
      {"red_gold",
       {0.85f, 0.55f, 0.08f},
       {0.50f, 0.20f, 0.03f},
       {0.62f, 0.04f, 0.03f},
       {0.95f, 0.80f, 0.30f},
       {0.80f, 0.10f, 0.06f},
       {0.92f, 0.90f, 0.84f},
       {0.95f, 0.80f, 0.42f}},
      {"guan_yu",
       {0.60f, 0.05f, 0.04f},
       {0.08f, 0.02f, 0.02f},
       {0.05f, 0.35f, 0.10f},
       {0.90f, 0.75f, 0.25f},
       {0.70f, 0.06f, 0.05f},
       {0.05f, 0.05f, 0.05f},
       {0.08f, 0.30f, 0.10f}},
      {"zhang_fei",
       {0.05f, 0.05f, 0.05f},
       {0.45f, 0.45f, 0.45f},
       {0.85f, 0.85f, 0.80f},
       {0.60f, 0.05f, 0.04f},
       {0.06f, 0.06f, 0.06f},
       {0.90f, 0.90f, 0.88f},
       {0.05f, 0.05f, 0.05f}},
      {"liu_bei",
       {0.90f, 0.75f, 0.20f},
       {0.85f, 0.85f, 0.80f},
       {0.70f, 0.08f, 0.06f},
       {0.10f, 0.30f, 0.60f},
       {0.90f, 0.80f, 0.35f},
       {0.95f, 0.93f, 0.88f},
       {0.90f, 0.20f, 0.10f}},
  };
  return schemes;
}

const CostumeScheme& default_costume_scheme() {
  return costume_schemes().front();
}

const CostumeScheme* find_costume_scheme(const std::string& name) {
  for (const CostumeScheme& s : costume_schemes())
    if (s.name == name) return &s;
  return nullptr;
}

TextureImage cloth_texture(const CostumeScheme& scheme, int width, int height) {
  TextureImage image;
  image.name = "lion_cloth." + scheme.name;
  image.width = width;
  image.height = height;
  image.rgb.resize(std::size_t(3) * width * height);
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const double u = (px + 0.5) / width, v = (py + 0.5) / height;
      // Scales: lighter in the middle, a dark rim.
      const double d = scale_rim(u, v);
      std::array<float, 3> c = mix(scheme.scale, scheme.scale_edge, smooth5((d - 0.72) / 0.2));
      c = mix(c, {1, 1, 1}, 0.12 * (1 - d) * (1 - d));
      // Trims at the hems and along the spine, each edged by a thin line.
      const double hem = std::min(v, 1 - v), spine = std::abs(v - 0.5);
      auto band = [&](double at, double half) {
        if (at < half - 0.008)
          c = scheme.trim;
        else if (at < half)
          c = scheme.trim_line;
      };
      band(hem, kHem);
      band(spine, kSpine);
      const std::size_t i = 3 * (std::size_t(py) * width + px);
      for (int k = 0; k < 3; ++k)
        image.rgb[i + k] = srgb8(c[k]);
    }
  return image;
}

}  // namespace liondance::cast
