#pragma once
// The one-line account of a rehearsal that `plan` and `animate` both print after their summary.

#include <string>

#include "anim/rehearsal.h"

namespace liondance::cli {

// "; rehearsed: performs cleanly" or "; rehearsed: 2 replans round 3 steps, 0 faulty samples
// left (of 41)", then ", 3 grip replans: hands off the waist in 12 samples (of 69)" when the
// grip rounds replanned.
std::string rehearsal_summary(const anim::Rehearsal& rehearsal);

}  // namespace liondance::cli
