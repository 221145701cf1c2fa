#pragma once
// Frame lists as users type them on farms: "1-100x2,120,130-125" (ranges, steps, single
// frames, reversed ranges), in the order given, never a frame twice.

#include <stdexcept>
#include <string>
#include <vector>

namespace liondance::pipeline {

// The largest frame number (and step) a list may hold: nine digits, well inside int.
inline constexpr int kMaxFrameNumber = 999999999;

class FrameListError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Items separated by commas: N, A-B, A-BxS (every S-th frame from A towards B; A > B runs
// backwards). Negative frame numbers are not allowed, nor any above kMaxFrameNumber. A frame that
// appears again is an error naming both items. At most `max_frames` frames (a typo like
// 1-1000000000 is an error, not a hang). Throws FrameListError with the offending item.
std::vector<int> parse_frame_list(const std::string& text, std::size_t max_frames = 1000000);

// "1-48", "1-9x2,12": the shortest list that parses back to `frames` (ascending runs with a
// common step are folded).
std::string format_frame_list(const std::vector<int>& frames);

}  // namespace liondance::pipeline
