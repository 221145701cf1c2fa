#include "pipeline/frame_list.h"

#include <charconv>
#include <cstdint>
#include <unordered_map>

namespace liondance::pipeline {

namespace {

// A non-negative whole number filling all of `s` (digits only).
bool parse_number(std::string_view s, std::int64_t& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string_view::npos) return false;
  // More digits than any int64: too large all the same.
  if (s.size() > 18) {
    out = std::int64_t(kMaxFrameNumber) + 1;
    return true;
  }
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<int> parse_frame_list(const std::string& text, std::size_t max_frames) {
  std::vector<int> frames;
  std::unordered_map<int, std::string> seen;  // frame -> the item that gave it
  std::string_view rest = text;
  if (trim(rest).empty()) throw FrameListError("empty frame list");
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view raw = rest.substr(0, comma);
    const std::string_view item = trim(raw);
    const std::string name(item);
    auto bad = [&](const std::string& why) {
      throw FrameListError("frame list \"" + text + "\": item \"" + name + "\": " + why);
    };
    if (item.empty()) bad("empty item (two commas in a row, or a trailing comma?)");
    std::int64_t first = 0, last = 0, step = 1;
    const std::size_t x = item.find('x');
    const std::string_view range = item.substr(0, x);
    if (x != std::string_view::npos && !parse_number(item.substr(x + 1), step))
      bad("the step after 'x' must be a whole number");
    if (step < 1) bad("the step must be at least 1");
    if (step > kMaxFrameNumber) bad("the step must be at most " + std::to_string(kMaxFrameNumber));
    // A '-' after the first character separates the range (frames are non-negative).
    const std::size_t dash = range.find('-', 1);
    if (dash == std::string_view::npos) {
      if (range.size() > 0 && range[0] == '-') bad("frame numbers must not be negative");
      if (!parse_number(range, first)) bad("expected a frame number or a range A-B");
      if (x != std::string_view::npos) bad("a step needs a range (A-BxS)");
      last = first;
    } else {
      if (range[0] == '-') bad("frame numbers must not be negative");
      if (!parse_number(range.substr(0, dash), first) ||
          !parse_number(range.substr(dash + 1), last))
        bad("expected a range A-B of frame numbers");
    }
    for (std::int64_t f : {first, last})
      if (f > kMaxFrameNumber)
        bad("frame numbers must be at most " + std::to_string(kMaxFrameNumber));
    const std::int64_t dir = last >= first ? 1 : -1;
    for (std::int64_t f = first; dir > 0 ? f <= last : f >= last; f += dir * step) {
      auto [it, fresh] = seen.emplace(int(f), name);
      if (!fresh)
        bad("frame " + std::to_string(f) + " is already in item \"" + it->second +
            "\" (no frame twice)");
      frames.push_back(int(f));
      if (frames.size() > max_frames) bad("more than " + std::to_string(max_frames) + " frames");
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return frames;
}

std::string format_frame_list(const std::vector<int>& frames) {
  std::string out;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i + 1;
    const int step = j < frames.size() ? frames[j] - frames[i] : 0;
    if (step > 0)
      while (j + 1 < frames.size() && frames[j + 1] - frames[j] == step)
        ++j;
    if (!out.empty()) out += ',';
    if (step > 0 && j > i + 1) {
      out += std::to_string(frames[i]) + "-" + std::to_string(frames[j]);
      if (step > 1) out += "x" + std::to_string(step);
      i = j + 1;
    } else {
      out += std::to_string(frames[i]);
      i += 1;
    }
  }
  return out;
}

}  // namespace liondance::pipeline
