#include "render/colour.h"

#include <OpenColorIO/OpenColorIO.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace OCIO = OCIO_NAMESPACE;

namespace liondance::render {

struct ColourConfig::Impl {
  OCIO::ConstConfigRcPtr config;
  std::string source;
  std::string working_space;

  OCIO::ConstColorSpaceRcPtr space(std::string_view name) const {
    return config->getColorSpace(std::string(name).c_str());
  }
  // The canonical space name, or std::invalid_argument naming the config.
  std::string require(std::string_view name) const {
    OCIO::ConstColorSpaceRcPtr cs = space(name);
    if (!cs)
      throw std::invalid_argument("unknown colour space '" + std::string(name) +
                                  "' in OCIO config " + source);
    return cs->getName();
  }
  OCIO::ConstCPUProcessorRcPtr processor(std::string_view from, std::string_view to) const {
    return config->getProcessor(require(from).c_str(), require(to).c_str())
        ->getDefaultCPUProcessor();
  }
};

namespace {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;  // rows

Vec3 mul(const Mat3& m, const Vec3& v) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i)
    r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}

Mat3 inverse(const Mat3& m) {
  double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Mat3 r{};
  r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  return r;
}

using Xy = std::array<double, 2>;

Vec3 xy_to_xyz(const Xy& c) {
  return {c[0] / c[1], 1.0, (1.0 - c[0] - c[1]) / c[1]};
}

Xy xyz_to_xy(const Vec3& v) {
  double sum = v[0] + v[1] + v[2];
  return {v[0] / sum, v[1] / sum};
}

// A gamut with its white: the published values (conventions.md, the standards).
struct Gamut {
  Xy red, green, blue, white;
};

constexpr Xy kD65{0.3127, 0.3290};
constexpr Xy kAcesWhite{0.32168, 0.33767};
const Gamut kKnownGamuts[] = {
    {{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, kD65},               // Rec.709 / sRGB
    {{0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, kAcesWhite},   // ACES AP1 (ACEScg)
    {{0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.0770}, kAcesWhite},  // ACES AP0
    {{0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}, kD65},         // P3-D65
    {{0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046}, kD65},         // Rec.2020
};

// RGB -> XYZ of a gamut (columns are the primaries scaled so that RGB white is Y = 1).
Mat3 rgb_to_xyz(const Gamut& g) {
  Vec3 r = xy_to_xyz(g.red), gr = xy_to_xyz(g.green), b = xy_to_xyz(g.blue);
  Mat3 p{{{r[0], gr[0], b[0]}, {r[1], gr[1], b[1]}, {r[2], gr[2], b[2]}}};
  Vec3 s = mul(inverse(p), xy_to_xyz(g.white));
  for (auto& row : p)
    for (int j = 0; j < 3; ++j)
      row[j] *= s[j];
  return p;
}

// Bradford chromatic adaptation from one white to another, in XYZ.
Mat3 bradford(const Xy& from, const Xy& to) {
  const Mat3 m{{{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};
  Vec3 a = mul(m, xy_to_xyz(from)), b = mul(m, xy_to_xyz(to));
  Mat3 d{{{b[0] / a[0], 0, 0}, {0, b[1] / a[1], 0}, {0, 0, b[2] / a[2]}}};
  return mul(inverse(m), mul(d, m));
}

double distance(const Xy& a, const Xy& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

Chromaticities to_float(const Gamut& g) {
  auto f = [](const Xy& c) { return std::array<float, 2>{float(c[0]), float(c[1])}; };
  return {f(g.red), f(g.green), f(g.blue), f(g.white)};
}

}  // namespace

ColourConfig ColourConfig::load(const std::filesystem::path& path) {
  std::filesystem::path file = path;
  if (file.empty()) {
    const char* env = std::getenv("OCIO");
    if (env && *env) file = env;
  }
  if (file.empty()) file = default_config_path();
  if (file.empty())
    throw std::invalid_argument(
        "no OCIO config: pass one, set OCIO, or install share/liondance/ocio/config.ocio");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw std::invalid_argument("OCIO config " + file.string() + ": no such file");

  auto impl = std::make_shared<Impl>();
  impl->source = file.string();
  try {
    impl->config = OCIO::Config::CreateFromFile(impl->source.c_str());
    impl->config->validate();
  } catch (const OCIO::Exception& e) {
    throw std::invalid_argument("OCIO config " + impl->source + ": " + e.what());
  }
  OCIO::ConstColorSpaceRcPtr linear = impl->config->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
  if (!linear)
    throw std::invalid_argument("OCIO config " + impl->source + " has no scene_linear role");
  impl->working_space = linear->getName();
  return ColourConfig(std::move(impl));
}

std::filesystem::path ColourConfig::default_config_path() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path installed =
        exe.parent_path().parent_path() / "share" / "liondance" / "ocio" / "config.ocio";
    if (std::filesystem::is_regular_file(installed, ec)) return installed;
  }
#ifdef LIONDANCE_OCIO_CONFIG
  std::filesystem::path source_tree = LIONDANCE_OCIO_CONFIG;
  if (std::filesystem::is_regular_file(source_tree, ec)) return source_tree;
#endif
  return {};
}

ColourConfig::~ColourConfig() = default;

const std::string& ColourConfig::source() const {
  return impl_->source;
}

const std::string& ColourConfig::working_space() const {
  return impl_->working_space;
}

std::string ColourConfig::role(std::string_view role) const {
  std::string name(role);
  if (!impl_->config->hasRole(name.c_str())) return {};
  OCIO::ConstColorSpaceRcPtr cs = impl_->config->getColorSpace(name.c_str());
  return cs ? cs->getName() : std::string();
}

std::string ColourConfig::colour_space(std::string_view name) const {
  OCIO::ConstColorSpaceRcPtr cs = impl_->space(name);
  return cs ? cs->getName() : std::string();
}

std::string ColourConfig::linear_rec709() const {
  for (const char* name : {"Linear Rec.709 (sRGB)", "lin_rec709", "Utility - Linear - sRGB",
                           "Linear", "linear", "lin_srgb"}) {
    std::string found = colour_space(name);
    if (!found.empty() && !is_data(found)) return found;
  }
  const Chromaticities want = to_float(kKnownGamuts[0]);
  auto near = [](const std::array<float, 2>& a, const std::array<float, 2>& b) {
    return std::abs(a[0] - b[0]) < 1e-3f && std::abs(a[1] - b[1]) < 1e-3f;
  };
  const OCIO::Config& config = *impl_->config;
  for (int i = 0; i < config.getNumColorSpaces(); ++i) {
    std::string name = config.getColorSpaceNameByIndex(i);
    OCIO::ConstColorSpaceRcPtr cs = config.getColorSpace(name.c_str());
    if (!cs || cs->isData() || cs->getReferenceSpaceType() != OCIO::REFERENCE_SPACE_SCENE) continue;
    try {
      // Linear: doubling the input doubles the working-space value
      std::array<float, 3> one = convert({0.25f, 0.5f, 0.125f}, name, working_space());
      std::array<float, 3> two = convert({0.5f, 1.0f, 0.25f}, name, working_space());
      bool linear = true;
      for (int c = 0; c < 3; ++c)
        linear = linear && std::abs(two[c] - 2 * one[c]) <= 1e-4f * (1 + std::abs(two[c]));
      if (!linear) continue;
      Chromaticities c = chromaticities(name);
      if (near(c.red, want.red) && near(c.green, want.green) && near(c.blue, want.blue) &&
          near(c.white, want.white))
        return name;
    } catch (const std::exception&) {
      continue;  // a space the config cannot convert from
    }
  }
  return {};
}

bool ColourConfig::is_data(std::string_view space) const {
  return impl_->space(impl_->require(space))->isData();
}

Chromaticities ColourConfig::chromaticities(std::string_view space) const {
  std::string name = impl_->require(space);
  if (is_data(name))
    throw std::invalid_argument("colour space '" + name + "' holds data, not colour");

  // Route to XYZ: ACES2065-1 times the AP0 matrix of SMPTE ST 2065-1, else the config's XYZ.
  std::string target = role("aces_interchange");
  Mat3 to_xyz{{{0.9525523959, 0.0, 0.0000936786},
               {0.3439664498, 0.7281660966, -0.0721325464},
               {0.0, 0.0, 1.0088251844}}};
  if (target.empty()) {
    target = role("cie_xyz_d65_interchange");
    to_xyz = Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  }
  if (target.empty()) {
    // No route to XYZ (older configs): well-known names only
    struct Named {
      const char* name;
      int gamut;
    };
    const Named kNames[] = {
        {"ACEScg", 1}, {"Linear ACEScg", 1},  {"ACES2065-1", 2}, {"Linear ACES", 2},
        {"Linear", 0}, {"Linear Rec.709", 0}, {"lin_rec709", 0}, {"Linear Rec.709 (sRGB)", 0}};
    for (const Named& n : kNames)
      if (name == n.name) return to_float(kKnownGamuts[n.gamut]);
    throw std::invalid_argument("OCIO config " + impl_->source +
                                " has neither an aces_interchange nor a "
                                "cie_xyz_d65_interchange role: cannot derive the chromaticities "
                                "of '" +
                                name + "'");
  }

  // Black, R, G, B, white; subtracting black keeps per-channel encodings (sRGB, log) exact.
  float probe[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  convert(&probe[0][0], 5, 3, name, target);
  Xy derived[4];
  for (int i = 0; i < 4; ++i) {
    Vec3 rgb{probe[i + 1][0] - probe[0][0], probe[i + 1][1] - probe[0][1],
             probe[i + 1][2] - probe[0][2]};
    derived[i] = xyz_to_xy(mul(to_xyz, rgb));
  }

  // A known gamut, adapted to the derived white the way the config adapts, reads as itself.
  constexpr double kTolerance = 2e-3;
  for (const Gamut& g : kKnownGamuts) {
    Mat3 m = mul(bradford(g.white, derived[3]), rgb_to_xyz(g));
    bool match = true;
    for (int i = 0; i < 3 && match; ++i) {
      Vec3 unit{};
      unit[i] = 1.0;
      match = distance(xyz_to_xy(mul(m, unit)), derived[i]) < kTolerance;
    }
    if (match) return to_float(g);
  }
  return to_float(Gamut{derived[0], derived[1], derived[2], derived[3]});
}

void ColourConfig::convert(float* pixels, std::size_t count, int channels, std::string_view from,
                           std::string_view to) const {
  if (channels != 3 && channels != 4)
    throw std::invalid_argument("colour conversion needs 3 or 4 channels");
  if (count == 0) return;
  OCIO::PackedImageDesc image(pixels, long(count), 1, channels);
  impl_->processor(from, to)->apply(image);
}

std::array<float, 3> ColourConfig::convert(std::array<float, 3> rgb, std::string_view from,
                                           std::string_view to) const {
  impl_->processor(from, to)->applyRGB(rgb.data());
  return rgb;
}

void ColourConfig::apply_display_view(float* pixels, std::size_t count, int channels,
                                      std::string_view from, std::string_view display,
                                      std::string_view view) const {
  if (channels != 3 && channels != 4)
    throw std::invalid_argument("display transform needs 3 or 4 channels");
  std::string source = impl_->require(from), d(display), v(view);
  OCIO::ConstProcessorRcPtr processor;
  try {
    processor = impl_->config->getProcessor(source.c_str(), d.c_str(), v.c_str(),
                                            OCIO::TRANSFORM_DIR_FORWARD);
  } catch (const OCIO::Exception& e) {
    throw std::invalid_argument("display '" + d + "' view '" + v + "' in OCIO config " +
                                impl_->source + ": " + e.what());
  }
  if (count == 0) return;
  OCIO::PackedImageDesc image(pixels, long(count), 1, channels);
  processor->getDefaultCPUProcessor()->apply(image);
}

std::vector<std::string> ColourConfig::displays() const {
  std::vector<std::string> out;
  for (int i = 0; i < impl_->config->getNumDisplays(); ++i)
    out.emplace_back(impl_->config->getDisplay(i));
  return out;
}

std::vector<std::string> ColourConfig::views(std::string_view display) const {
  std::vector<std::string> out;
  std::string d(display);
  for (const std::string& known : displays())
    if (known == d)
      for (int i = 0; i < impl_->config->getNumViews(d.c_str()); ++i)
        out.emplace_back(impl_->config->getView(d.c_str(), i));
  return out;
}

std::string ColourConfig::default_display() const {
  return impl_->config->getDefaultDisplay();
}

std::string ColourConfig::default_view(std::string_view display) const {
  return impl_->config->getDefaultView(std::string(display).c_str());
}

}  // namespace liondance::render
