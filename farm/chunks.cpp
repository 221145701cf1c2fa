#include "farm/chunks.h"

#include <algorithm>
#include <stdexcept>

#include "pipeline/frame_list.h"

namespace liondance::farm {

std::vector<std::vector<int>> split_chunks(const std::vector<int>& frames, int frames_per_chunk) {
  if (frames_per_chunk < 1)
    throw std::invalid_argument("frames per chunk must be >= 1, got " +
                                std::to_string(frames_per_chunk));
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < frames.size(); i += std::size_t(frames_per_chunk)) {
    const std::size_t end = std::min(frames.size(), i + std::size_t(frames_per_chunk));
    out.emplace_back(frames.begin() + std::ptrdiff_t(i), frames.begin() + std::ptrdiff_t(end));
  }
  return out;
}

std::vector<std::string> chunk_lists(const std::vector<std::vector<int>>& chunks) {
  std::vector<std::string> out;
  out.reserve(chunks.size());
  for (const std::vector<int>& c : chunks)
    out.push_back(pipeline::format_frame_list(c));
  return out;
}

}  // namespace liondance::farm
