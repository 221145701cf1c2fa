// Rhythm parameters: checking them, and counting frames.

#include "anim/rhythm.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace liondance::anim {

void validate(const Rhythm& r) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("rhythm: " + what); };
  if (!(r.bpm > 0.0) || !std::isfinite(r.bpm)) fail("bpm must be positive");
  if (!(r.beats_per_step > 0.0) || !std::isfinite(r.beats_per_step))
    fail("beats_per_step must be positive");
  if (!(r.exaggeration >= 0.0 && r.exaggeration <= 2.0)) fail("exaggeration must be in [0, 2]");
  if (!(r.anticipation >= 0.0 && r.anticipation <= 0.4)) fail("anticipation must be in [0, 0.4]");
  if (!(r.settle >= 0.0 && r.settle <= 0.4)) fail("settle must be in [0, 0.4]");
  if (!(r.lead_in_beats >= 0.0) || !(r.hold_beats >= 0.0))
    fail("lead_in_beats and hold_beats must be >= 0");
}

int frame_count(double seconds, double fps) {
  if (!(fps > 0.0) || !(seconds >= 0.0)) throw std::invalid_argument("frame_count: bad input");
  // A tiny tolerance so that 2.0 s at 24 fps gives 49 frames despite rounding.
  return int(std::floor(seconds * fps + 1e-9)) + 1;
}

}  // namespace liondance::anim
