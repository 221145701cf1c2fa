#pragma once
// Is a frame on disk complete and current? Used by --resume and by the farm's status and
// assemble steps: a frame counts only when OpenEXR reads every pixel of every channel back at
// the expected size (read with OpenEXR itself, so that resuming never loads OpenImageIO:
// core/image_io.h) and, when the caller knows what the frame should have been rendered with,
// its recorded digest (frame_digest.h) matches.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/frame_digest.h"
#include "shot/shot.h"

namespace liondance::pipeline {

struct FrameCheck {
  bool ok = false;
  std::string problem;  // why not, in words ("missing", "truncated: ...", "640x360, expected ...")
  std::uint64_t pixel_hash = 0;  // FNV-1a of every channel's float bits (valid when whole)
  bool stale = false;            // whole, but rendered with something else (problem says what)
  // What the frame records of its making: its digest parts ("" when none) and its spp (0).
  std::string digest_parts;
  int samples_per_pixel = 0;
};

// The channels every complete frame of a shot has: R, G, B, A and one of each AOV the render
// settings ask for (albedo.R, N.X, Z, P.X, variance.R, samples.Y).
std::vector<std::string> expected_channels(const shot::RenderInput& render);

// `channels`: names that must be present (e.g. "R", "G", "B", "A", "N.X"); empty: any.
// `expected`: the digest the frame must record; a whole frame whose digest differs is not ok,
// with `stale` set and the problem "stale: rendered with other <parts>". Null: not compared.
FrameCheck check_frame(const std::filesystem::path& path, int width, int height,
                       const std::vector<std::string>& channels = {},
                       const FrameDigest* expected = nullptr);

}  // namespace liondance::pipeline
