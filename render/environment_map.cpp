#include "render/environment_map.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace liondance::render {

Environment load_environment_map(const std::filesystem::path& file, const ColourConfig& colour,
                                 const EnvironmentMapOptions& options) {
  auto fail = [&](const std::string& problem) {
    return std::invalid_argument(file.string() + ": environment map: " + problem);
  };
  if (!std::filesystem::is_regular_file(file)) throw fail("no such file");
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw fail(OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 2 || spec.height < 1 || spec.width < spec.height)
    throw fail(
        fmt::format("{}x{} is not a lat-long image (width >= height)", spec.width, spec.height));
  if (spec.nchannels < 3) throw fail(fmt::format("{} channels, RGB needed", spec.nchannels));

  // Read the first three channels as float, whatever the file stores.
  std::vector<float> rgb(std::size_t(spec.width) * std::size_t(spec.height) * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, rgb.data())) throw fail(in->geterror());
  in->close();
  for (float v : rgb)
    if (!std::isfinite(v)) throw fail("holds NaN or infinite pixels");

  // Into the working space.
  std::string space = options.colour_space;
  if (space.empty()) {
    const std::string tagged = colour.colour_space(spec.get_string_attribute("oiio:ColorSpace"));
    space = !tagged.empty() && !colour.is_data(tagged) ? tagged : colour.linear_rec709();
  }
  if (colour.colour_space(space).empty()) throw fail("unknown colour space '" + space + "'");
  colour.convert(rgb.data(), std::size_t(spec.width) * std::size_t(spec.height), 3, space,
                 colour.working_space());

  Environment env;
  env.type = Environment::Type::kImage;
  env.image_width = spec.width;
  env.image_height = spec.height;
  env.image_rgb = std::move(rgb);
  env.intensity = options.intensity;
  env.rotation = Mat4::rotate({0, 1, 0}, options.rotation_degrees * 3.14159265358979f / 180.0f);
  return env;
}

}  // namespace liondance::render
