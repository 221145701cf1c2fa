#pragma once
// An HDR lat-long environment image (EXR, HDR, any float format OpenImageIO reads) as the
// renderer's Environment, converted into the working space.

#include <filesystem>
#include <string>
#include <vector>

#include "render/colour.h"
#include "render/scene.h"

namespace liondance::render {

struct EnvironmentMapOptions {
  // The image's colour space; empty: the file's own tag (oiio:ColorSpace, e.g. from an EXR's
  // colour-space attribute) when the config knows it, else linear Rec.709, what HDRI sites and
  // Blender write.
  std::string colour_space;
  float intensity = 1.0f;
  // About the world's up axis (+Y), counter-clockwise from above; any finite angle (reduced
  // modulo 360 in double).
  double rotation_degrees = 0.0;
};

// Throws std::invalid_argument naming the file when it is missing, unreadable, not 2:1-ish
// lat-long (width >= height required) or holds non-finite pixels, and for an intensity or
// rotation that is not finite (or an intensity < 0). Channels below 0 (in the working space)
// become 0, and channels whose radiance (times the intensity) would exceed kMaxRadiance
// (render/limits.h) are clamped to it: each adds a sentence naming the file and the count to
// `warnings` when given.
Environment load_environment_map(const std::filesystem::path& file, const ColourConfig& colour,
                                 const EnvironmentMapOptions& options = {},
                                 std::vector<std::string>* warnings = nullptr);

}  // namespace liondance::render
