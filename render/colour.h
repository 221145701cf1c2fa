#pragma once
// Colour management through OpenColorIO: which config, the working space, the chromaticities
// of a colour space, and conversions of float RGB(A) buffers between spaces and to a display.
// OCIO stays behind a pimpl so including this header costs nothing.

#include <array>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace liondance::render {

// CIE 1931 xy of the three primaries and the white point: what an EXR `chromaticities`
// attribute holds.
struct Chromaticities {
  std::array<float, 2> red{}, green{}, blue{}, white{};
};

// An OpenColorIO config, loaded once and shared: copies are cheap and every member is const and
// safe to call from many threads at once.
class ColourConfig {
 public:
  // The config to use: `path` when not empty, else the OCIO environment variable when set,
  // else the project's own config (see default_config_path). Throws std::invalid_argument
  // naming the file when it is missing or does not parse.
  static ColourConfig load(const std::filesystem::path& path = {});

  // The project's config: share/liondance/ocio/config.ocio beside the running executable
  // (an installed tree), else the source tree's render/ocio/config.ocio (compile definition
  // LIONDANCE_OCIO_CONFIG). Empty when neither exists.
  static std::filesystem::path default_config_path();

  ColourConfig(const ColourConfig&) = default;
  ColourConfig& operator=(const ColourConfig&) = default;
  ~ColourConfig();

  // Where the config came from (a file path).
  const std::string& source() const;

  // The working space: the colour space of the config's scene_linear role.
  const std::string& working_space() const;

  // The colour space a role names ("texture_paint", "data", ...); empty when the role is absent.
  std::string role(std::string_view role) const;

  // The config's canonical name of a colour space, role or alias; empty when unknown.
  std::string colour_space(std::string_view name) const;

  // The config's linear Rec.709 (sRGB primaries, D65) space, for glTF colour factors: a known
  // name or alias ("Linear Rec.709 (sRGB)", "lin_rec709", "Utility - Linear - sRGB", "Linear"),
  // else any space that is linear with Rec.709 chromaticities. Empty when there is none.
  std::string linear_rec709() const;

  // True for data spaces (isdata: true), which conversions leave alone.
  bool is_data(std::string_view space) const;

  // The chromaticities of `space`, derived from the config: black, the three unit primaries
  // and white are converted to CIE XYZ (through the aces_interchange role's AP0, else the
  // cie_xyz_d65_interchange role) and turned into xy. When the result is a well-known gamut
  // (Rec.709, ACEScg/AP1, ACES AP0, P3-D65, Rec.2020) seen through the config's Bradford
  // adaptation, that gamut's published values are returned with its own white. A config with
  // neither role is answered from a table of well-known names (ACEScg, ACES2065-1, Linear =
  // Rec.709). Throws std::invalid_argument for unknown and data spaces.
  Chromaticities chromaticities(std::string_view space) const;

  // Converts `count` pixels of `channels` (3 = RGB, 4 = RGBA; alpha is left alone) floats in
  // place from one colour space to another. Throws std::invalid_argument for unknown spaces.
  void convert(float* pixels, std::size_t count, int channels, std::string_view from,
               std::string_view to) const;
  std::array<float, 3> convert(std::array<float, 3> rgb, std::string_view from,
                               std::string_view to) const;

  // Applies the display/view transform (e.g. "sRGB", "ACES 1.0 - SDR Video") to pixels in
  // colour space `from`, in place. Display-referred output, ready to quantise.
  void apply_display_view(float* pixels, std::size_t count, int channels, std::string_view from,
                          std::string_view display, std::string_view view) const;

  // The config's displays, and the views of one (empty for an unknown display).
  std::vector<std::string> displays() const;
  std::vector<std::string> views(std::string_view display) const;

  // The config's default display, and that display's default view.
  std::string default_display() const;
  std::string default_view(std::string_view display) const;

  struct Impl;

 private:
  explicit ColourConfig(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace liondance::render
