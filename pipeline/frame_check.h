#pragma once
// Is a frame on disk complete? Used by --resume and by the farm's assemble step: a frame
// counts only when OpenEXR reads every pixel of every channel back at the expected size (read
// with OpenEXR itself, so that resuming never loads OpenImageIO: core/image_io.h).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "shot/shot.h"

namespace liondance::pipeline {

struct FrameCheck {
  bool ok = false;
  std::string problem;  // why not, in words ("missing", "truncated: ...", "640x360, expected ...")
  std::uint64_t pixel_hash = 0;  // FNV-1a of every channel's float bits (valid when ok)
};

// The channels every complete frame of a shot has: R, G, B, A and one of each AOV the render
// settings ask for (albedo.R, N.X, Z, P.X, variance.R, samples.Y).
std::vector<std::string> expected_channels(const shot::RenderInput& render);

// `channels`: names that must be present (e.g. "R", "G", "B", "A", "N.X"); empty: any.
FrameCheck check_frame(const std::filesystem::path& path, int width, int height,
                       const std::vector<std::string>& channels = {});

}  // namespace liondance::pipeline
