// Rhythm parameters: checking them, and counting frames.

#include "anim/rhythm.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "planner/text.h"

namespace liondance::anim {

std::span<const RhythmField> rhythm_fields() {
  static constexpr RhythmField kFields[] = {
      {"bpm", &Rhythm::bpm, 0.0, 400.0, true},
      {"beats_per_step", &Rhythm::beats_per_step, 0.0, 64.0, true},
      {"exaggeration", &Rhythm::exaggeration, 0.0, 2.0, false},
      {"anticipation", &Rhythm::anticipation, 0.0, 0.4, false},
      {"settle", &Rhythm::settle, 0.0, 0.4, false},
      {"lead_in_beats", &Rhythm::lead_in_beats, 0.0, 1e6, false},
      {"hold_beats", &Rhythm::hold_beats, 0.0, 1e6, false},
  };
  return kFields;
}

bool RhythmField::admits(double value) const {
  return (above_min ? value > min : value >= min) && value <= max;
}

std::string RhythmField::range() const {
  using planner::shortest_text;
  return (above_min ? "(" : "[") + shortest_text(min) + ", " + shortest_text(max) + "]";
}

void validate(const Rhythm& r) {
  for (const RhythmField& f : rhythm_fields()) {
    const double v = r.*f.member;
    if (f.admits(v)) continue;
    std::ostringstream what;
    what << "rhythm: " << f.name << " must be in " << f.range() << ", got " << v;
    throw std::invalid_argument(what.str());
  }
  // A tempo above 0 can still be too slow for a double to time (60 / 1e-310 is infinite).
  if (!std::isfinite(r.shot_seconds(0) + r.step_seconds())) {
    std::ostringstream what;
    what << "rhythm: at bpm " << r.bpm << " the shot would last longer than can be timed";
    throw std::invalid_argument(what.str());
  }
}

int frame_count(double seconds, double fps) {
  if (!(fps > 0.0) || !(seconds >= 0.0)) throw std::invalid_argument("frame_count: bad input");
  // A tiny tolerance so that 2.0 s at 24 fps gives 49 frames despite rounding.
  const double last = std::floor(seconds * fps + 1e-9);
  if (!(last < double(std::numeric_limits<int>::max()))) {
    std::ostringstream what;
    what << "a shot of " << seconds << " s at " << fps << " fps would have more frames than the "
         << std::numeric_limits<int>::max()
         << " a frame number can count: shorten lion.rhythm's lead_in_beats or hold_beats, raise "
            "its bpm, or lower fps";
    throw std::invalid_argument(what.str());
  }
  return int(last) + 1;
}

}  // namespace liondance::anim
