#pragma once
// Numbers in messages (the planner library does not link fmt): printf-style, and the shortest
// text that reads back exactly (what the shot reader and the rhythm's ranges quote).

#include <charconv>
#include <cstdio>
#include <string>

namespace liondance::planner {

inline std::string format_text(const char* format, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

inline std::string shortest_text(double x) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

}  // namespace liondance::planner
