#include "planner/configuration.h"

namespace liondance::planner {

const char* leg_name(int leg) {
  static const char* const names[kLegCount] = {"head-left", "head-right", "tail-left",
                                               "tail-right"};
  return leg >= 0 && leg < kLegCount ? names[leg] : "unknown";
}

std::string to_string(const Configuration& q) {
  return "[" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]) +
         ", " + std::to_string(q[3]) + "]";
}

}  // namespace liondance::planner
