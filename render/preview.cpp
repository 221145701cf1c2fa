#include "render/preview.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "render/output_file.h"

namespace liondance::render {

bool preview_format_supported(const std::filesystem::path& path) {
  return path.has_extension() && OIIO::ImageOutput::create(path.string()) != nullptr;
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
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path.string());
  if (!out)
    throw std::invalid_argument("preview " + path.string() +
                                ": no image format for that extension (use .png or .jpg)");

  // Display-referred RGB through the view transform
  std::size_t count = std::size_t(width) * std::size_t(height);
  std::vector<float> rgb(count * 3);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c)
      rgb[i * 3 + std::size_t(c)] = pixels[i * std::size_t(channels) + std::size_t(c)];
  PreviewView v = resolve_preview_view(config, view);
  config.apply_display_view(rgb.data(), count, 3, space, v.display, v.view);

  // 8 bits, quantised by OpenImageIO (clamped, rounded), into a temporary renamed over the target
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", v.display);
  spec.attribute("Software", "liondance");
  spec.attribute("ImageDescription", "view: " + v.display + " / " + v.view);
  TemporaryOutput temporary(path);
  if (!out->open(temporary.path().string(), spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) || !out->close())
    throw std::runtime_error("cannot write preview " + path.string() + ": " + out->geterror());
  temporary.commit();
}

}  // namespace liondance::render
