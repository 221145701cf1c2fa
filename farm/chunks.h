#pragma once
// A frame list cut into chunks of frames per task, in the list's order; the last chunk is short
// when the count does not divide evenly.

#include <string>
#include <vector>

namespace liondance::farm {

// Throws std::invalid_argument when `frames_per_chunk` < 1.
std::vector<std::vector<int>> split_chunks(const std::vector<int>& frames, int frames_per_chunk);

// Each chunk as a frame list a task passes to `liondance render --frames` ("1-8", "9-11x2").
std::vector<std::string> chunk_lists(const std::vector<std::vector<int>>& chunks);

}  // namespace liondance::farm
