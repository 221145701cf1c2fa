// libFuzzer target: any text as a frame list. Accepted lists never repeat a frame, stay within
// the limit, and format back to a list that parses to the same frames.

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "pipeline/frame_list.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  constexpr std::size_t kMaxFrames = 100000;
  std::vector<int> frames;
  try {
    frames = liondance::pipeline::parse_frame_list(text, kMaxFrames);
  } catch (const liondance::pipeline::FrameListError&) {
    return 0;
  }
  if (frames.size() > kMaxFrames) __builtin_trap();
  const std::set<int> unique(frames.begin(), frames.end());
  if (unique.size() != frames.size()) __builtin_trap();
  for (int f : frames)
    if (f < 0) __builtin_trap();
  const std::string formatted = liondance::pipeline::format_frame_list(frames);
  if (!frames.empty() && liondance::pipeline::parse_frame_list(formatted, kMaxFrames) != frames)
    __builtin_trap();
  return 0;
}
