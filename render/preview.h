#pragma once
// A review image (PNG, JPEG, anything OpenImageIO writes 8-bit) of scene-linear pixels through
// an OpenColorIO display/view transform, written atomically.

#include <filesystem>
#include <string>

#include "render/colour.h"

namespace liondance::render {

struct PreviewView {
  // Empty = display "sRGB" when the config has it, else the config's default display.
  std::string display;
  // Empty = "ACES 1.0 - SDR Video" when the display has it, else the display's default view.
  std::string view;
};

// True when OpenImageIO can write an image with the extension of `path` (.png, .jpg, ...).
bool preview_format_supported(const std::filesystem::path& path);

// The display and view that `requested` resolves to in `config`.
PreviewView resolve_preview_view(const ColourConfig& config, const PreviewView& requested = {});

// Writes `pixels` (width * height * channels floats, channels 3 or 4, rows from the top, in
// colour space `space`) as an 8-bit RGB image whose format follows the extension of `path`.
// Alpha is dropped. Throws std::invalid_argument for an unknown extension, display or view
// and std::runtime_error naming the file when writing fails.
void write_preview(const std::filesystem::path& path, int width, int height, int channels,
                   const float* pixels, const ColourConfig& config, const std::string& space,
                   const PreviewView& view = {});

}  // namespace liondance::render
