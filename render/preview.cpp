#include "render/preview.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/image_io.h"

namespace liondance::render {

bool preview_format_supported(const std::filesystem::path& path) {
  return path.has_extension() && image_io::codec().can_write(path.string());
}

PreviewView resolve_preview_view(const ColourConfig& config, const PreviewView& requested) {
  auto has = [](const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  PreviewView v = requested;
  if (v.display.empty())
    v.display = has(config.displays(), "sRGB") ? "sRGB" : config.default_display();
  if (v.view.empty())
    v.view = has(config.views(v.display), "ACES 1.0 - SDR Video") ? "ACES 1.0 - SDR Video"
                                                                  : config.default_view(v.display);
  return v;
}

void write_preview(const std::filesystem::path& path, int width, int height, int channels,
                   const float* pixels, const ColourConfig& config, const std::string& space,
                   const PreviewView& view) {
  if (width <= 0 || height <= 0 || !pixels)
    throw std::invalid_argument("preview " + path.string() + ": empty image");
  if (channels != 3 && channels != 4)
    throw std::invalid_argument("preview " + path.string() + ": needs 3 or 4 channels");
  image_io::Codec& codec = image_io::codec();
  if (!codec.can_write(path.string()))
    throw std::invalid_argument("preview " + path.string() +
                                ": no image format for that extension (use .png or .jpg)");

  // Display-referred RGB through the view transform
  std::size_t count = std::size_t(width) * std::size_t(height);
  image_io::Raster image;
  image.width = width;
  image.height = height;
  image.channels = {"R", "G", "B"};
  std::vector<float>& rgb = image.pixels;
  rgb.resize(count * 3);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c)
      rgb[i * 3 + std::size_t(c)] = pixels[i * std::size_t(channels) + std::size_t(c)];
  PreviewView v = resolve_preview_view(config, view);
  config.apply_display_view(rgb.data(), count, 3, space, v.display, v.view);

  // 8 bits, quantised by OpenImageIO (clamped, rounded), encoded in memory and written atomically
  image_io::write_file(path, image, image_io::Depth::kUInt8,
                       {{"oiio:ColorSpace", v.display},
                        {"Software", "liondance"},
                        {"ImageDescription", "view: " + v.display + " / " + v.view}});
}

}  // namespace liondance::render
