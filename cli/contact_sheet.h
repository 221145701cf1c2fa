#pragma once
// A quick look at the motion without the path tracer: a few frames side by side, each as a
// side view (from -y, x to the right, z up) over a top view (x right, y up), flat-shaded by a
// small z-buffer rasteriser, written as PNG (or any format OpenImageIO writes).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace liondance::cli {

struct SheetMesh {
  std::vector<float> positions;  // world, z up, 3 floats a vertex
  std::vector<std::uint32_t> indices;
  std::array<float, 3> colour{0.8f, 0.8f, 0.8f};  // display-referred sRGB-ish, 0..1
};

struct SheetFrame {
  std::string label;  // e.g. "frame 12  t 0.50 s"
  std::vector<SheetMesh> meshes;
};

struct SheetOptions {
  int cell_width = 480;  // pixels per frame column
  double margin = 0.4;   // metres around the scene bounds
  std::string title;     // drawn above the frames when a font is available
};

// Throws std::runtime_error naming the path when the image cannot be written.
void write_contact_sheet(const std::filesystem::path& path, const std::vector<SheetFrame>& frames,
                         const SheetOptions& options = {});

}  // namespace liondance::cli
