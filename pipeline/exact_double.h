#pragma once
// A double as C99 hex-float text ("%a"): strtod reads it back bit for bit, so cache keys and
// cached values are exact.

#include <cstdio>
#include <string>

namespace liondance::pipeline {

inline std::string exact_double(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

}  // namespace liondance::pipeline
