#include "render/environment_map.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/image_io.h"

namespace liondance::render {

Environment load_environment_map(const std::filesystem::path& file, const ColourConfig& colour,
                                 const EnvironmentMapOptions& options) {
  auto fail = [&](const std::string& problem) {
    return std::invalid_argument(file.string() + ": environment map: " + problem);
  };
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
  for (float v : rgb)
    if (!std::isfinite(v)) throw fail("holds NaN or infinite pixels");

  // Into the working space.
  std::string space = options.colour_space;
  if (space.empty()) {
    const std::string tagged = colour.colour_space(image.colour_space);
    space = !tagged.empty() && !colour.is_data(tagged) ? tagged : colour.linear_rec709();
  }
  if (colour.colour_space(space).empty()) throw fail("unknown colour space '" + space + "'");
  colour.convert(rgb.data(), std::size_t(image.width) * std::size_t(image.height), 3, space,
                 colour.working_space());

  Environment env;
  env.type = Environment::Type::kImage;
  env.image_width = image.width;
  env.image_height = image.height;
  env.image_rgb = std::move(rgb);
  env.intensity = options.intensity;
  env.rotation = Mat4::rotate({0, 1, 0}, options.rotation_degrees * 3.14159265358979f / 180.0f);
  return env;
}

}  // namespace liondance::render
