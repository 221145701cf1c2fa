#pragma once
// Timing of the dance, after RhyCAP (Chen & Li 2005): tempo, exaggeration and timing.
// docs/anim.md, "Rhythm".

#include <cstddef>
#include <span>
#include <string>

namespace liondance::anim {

struct Rhythm {
  double bpm = 100.0;           // tempo of the drum, beats per minute
  double beats_per_step = 2.0;  // one footstep (raise, move pelvis, lower) takes this many beats
  // Exaggeration: 0 is a plain walk, 1 the default performance, up to 2 a showy one. Scales
  // the pelvis dip and sway during a step, the extra leg lift above the clearance, the trunk
  // sway and the lion head's nod on the beat.
  double exaggeration = 1.0;
  // Timing, as fractions of a step: the free foot stays down for `anticipation` (the pelvis
  // dips and shifts its weight first) and lands `settle` before the step's end (the body
  // settles onto it).
  double anticipation = 0.15;
  double settle = 0.15;
  // The lion's jump: the tail dancer leaves this share of the head dancer's flight after it. Not
  // a rhythm field of its own: shot files give it once, as lion.limits.lion_jump_lag, the lag
  // the planner checks the flight with, and the shot reader copies it here.
  double lion_jump_lag = 0.0;
  double lead_in_beats = 2.0;  // standing in the start stance before the first step
  double hold_beats = 2.0;     // standing in the goal stance after the last one

  double seconds_per_beat() const { return 60.0 / bpm; }
  double step_seconds() const { return beats_per_step * seconds_per_beat(); }
  double lead_in_seconds() const { return lead_in_beats * seconds_per_beat(); }
  double hold_seconds() const { return hold_beats * seconds_per_beat(); }
  // Length of a shot of `steps` footsteps.
  double shot_seconds(std::size_t steps) const {
    return lead_in_seconds() + double(steps) * step_seconds() + hold_seconds();
  }
};

// A rhythm field's name in a shot file (lion.rhythm) and its allowed range: one table for
// validate and the shot reader.
struct RhythmField {
  const char* name;
  double Rhythm::*member;
  double min, max;  // inclusive, except min when above_min
  bool above_min;   // a tempo or a step length of 0 is none

  bool admits(double value) const;  // false for NaN
  std::string range() const;        // "(0, 400]", "[0, 2]"
};
std::span<const RhythmField> rhythm_fields();

// Throws std::invalid_argument naming the first field outside its range (rhythm_fields), or for
// a tempo so slow that the lead-in, a step and the hold do not add up to a finite time.
void validate(const Rhythm& rhythm);

// Frames that cover [0, seconds] at `fps`: frame f shows t = f / fps, the last one t <= seconds.
// Throws std::invalid_argument, saying what to shorten, when they would not fit an int.
int frame_count(double seconds, double fps);

}  // namespace liondance::anim
