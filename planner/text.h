#pragma once
// printf-style numbers in the planner's messages (the planner library does not link fmt).

#include <cstdio>
#include <string>

namespace liondance::planner {

inline std::string format_text(const char* format, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

}  // namespace liondance::planner
