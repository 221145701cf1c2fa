#include "render/environment_map.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/image_io.h"
#include "render/limits.h"

namespace liondance::render {

Environment load_environment_map(const std::filesystem::path& file, const ColourConfig& colour,
                                 const EnvironmentMapOptions& options,
                                 std::vector<std::string>* warnings) {
  auto fail = [&](const std::string& problem) {
    return std::invalid_argument(file.string() + ": environment map: " + problem);
  };
  if (!(options.intensity >= 0 && std::isfinite(options.intensity)))
    throw fail(fmt::format("intensity {} (must be finite and >= 0)", options.intensity));
  if (!std::isfinite(options.rotation_degrees))
    throw fail(fmt::format("rotation {} degrees (must be finite)", options.rotation_degrees));
  if (!std::filesystem::is_regular_file(file)) throw fail("no such file");
  image_io::Codec& codec = image_io::codec();  // a PluginError says where it looked
  image_io::Raster image;
  try {
    image = codec.read(file, 3);  // the first three channels, as float
  } catch (const std::exception& e) {
    throw fail(e.what());
  }
  if (image.width < 2 || image.height < 1 || image.width < image.height)
    throw fail(
        fmt::format("{}x{} is not a lat-long image (width >= height)", image.width, image.height));
  if (image.file_channels < 3)
    throw fail(fmt::format("{} channels, RGB needed", image.file_channels));
  std::vector<float>& rgb = image.pixels;
  for (std::size_t i = 0; i < rgb.size(); ++i)
    if (!std::isfinite(rgb[i])) {
      const std::size_t pixel = i / 3;
      throw fail(fmt::format("holds NaN or infinite pixels (the first at x {}, y {})",
                             pixel % std::size_t(image.width), pixel / std::size_t(image.width)));
    }

  // Into the working space.
  std::string space = options.colour_space;
  if (space.empty()) {
    const std::string tagged = colour.colour_space(image.colour_space);
    space = !tagged.empty() && !colour.is_data(tagged) ? tagged : colour.linear_rec709();
  }
  if (colour.colour_space(space).empty()) throw fail("unknown colour space '" + space + "'");
  colour.convert(rgb.data(), std::size_t(image.width) * std::size_t(image.height), 3, space,
                 colour.working_space());

  // What the renderer cannot use: negative light, and radiance beyond what it represents
  const double largest = options.intensity > 0 ? double(kMaxRadiance) / options.intensity : 0.0;
  std::size_t negative = 0, huge = 0;
  for (float& v : rgb) {
    if (!(v >= 0)) {  // a conversion of a huge value may also give NaN
      v = 0;
      ++negative;
    } else if (double(v) > largest && options.intensity > 0) {
      v = float(largest);
      ++huge;
    }
  }
  if (warnings && negative > 0)
    warnings->push_back(
        fmt::format("{}: environment map: {} channel values below 0 in {} were set to 0",
                    file.string(), negative, colour.working_space()));
  if (warnings && huge > 0)
    warnings->push_back(
        fmt::format("{}: environment map: {} channel values above {:g} (times the intensity) "
                    "were clamped to it",
                    file.string(), huge, double(kMaxRadiance)));

  Environment env;
  env.type = Environment::Type::kImage;
  env.image_width = image.width;
  env.image_height = image.height;
  env.image_rgb = std::move(rgb);
  env.intensity = options.intensity;
  const double turn = std::fmod(options.rotation_degrees, 360.0);  // exact, for any finite angle
  env.rotation = Mat4::rotate({0, 1, 0}, float(turn * 3.14159265358979323846 / 180.0));
  return env;
}

}  // namespace liondance::render
