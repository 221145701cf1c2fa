#pragma once
// What decides a frame's pixels, digested part by part and recorded in the frame (EXR string
// attributes), so that `render --resume` and the farm's checks know a frame rendered with other
// settings, another shot, other assets or another build for stale, and can say which part
// differs. The parts: the render settings (after command-line overrides), the camera, the
// lighting, the animation (rhythm, fps, first frame, characters), the plan key (the planner's
// whole input, generated piles included), the bytes of the asset files and of the colour
// config, the build (the binary's bytes and the pinned Embree kernels) and the frame number.
// The performance cache's key is a function of the plan, animation and build parts. Not in it:
// the output pattern, the frame list, the preview display and view, the thread count (a frame's
// pixels are the same for any thread count).

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "shot/shot.h"

namespace liondance::pipeline {

// The EXR attributes: the digest of all parts, and the parts themselves ("render=<hex>;...").
inline constexpr const char* kFrameDigestAttribute = "liondance:frameDigest";
inline constexpr const char* kFrameDigestPartsAttribute = "liondance:frameDigestParts";

struct FrameDigest {
  std::vector<std::pair<std::string, std::string>> parts;  // (name, hex); "" for unknown

  std::string value() const;  // 16 hex digits over every part
  std::string text() const;   // "render=<hex>;camera=<hex>;..."
};

// FNV-1a 64 of a file's bytes (hex) and its size, the form executable_digest has; "" when the
// file cannot be read.
std::string file_digest(const std::filesystem::path& file);

// The parts every frame of a shot shares, computed once (the asset files are read here).
class ShotDigest {
 public:
  // `build`: the digest of the binary that renders (executable_digest() in the renderer,
  // file_digest of the farm's binary when checking a farm's frames; "" when unknown: that part
  // is then not compared).
  ShotDigest(const shot::Shot& shot, const std::string& build);
  FrameDigest frame(int frame) const;

 private:
  FrameDigest shared_;
};

// Why a frame recorded with `recorded_parts` (the parts attribute; "" when the frame has none)
// is stale for `expected`: "rendered with other render settings, lighting", or "" when every
// part known on both sides matches.
std::string stale_reason(const FrameDigest& expected, const std::string& recorded_parts);

}  // namespace liondance::pipeline
