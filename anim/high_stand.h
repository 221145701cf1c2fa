#pragma once
// The high stand, performed: after the last configuration the tail dancer sinks into a deep
// horse stance, the head dancer jumps back and up onto its thighs (a flight of flight.h), its
// feet planted on the thighs and riding with them, and rises to stand with the lion head raised;
// the tail dancer's hands go from the belt to the back of the head dancer's thighs. Held to the
// end of the shot. docs/anim.md, "The high stand"; the condition is planner/high_stand.h.

#include <array>

#include "anim/flight.h"
#include "anim/math.h"
#include "anim/performance.h"
#include "planner/high_stand.h"

namespace liondance::anim {

struct HighStand {
  planner::HighStandPose model;  // the planner's numbers for this configuration
  // The head dancer's jump: its crouch from t_begin (the last transition's end), take-off,
  // landing on the thighs, absorption, and the rise to standing by its t_end.
  Flight flight;
  double t_begin = 0.0;
  double t_stood = 0.0;  // standing tall, the lion head up (flight.t_end)
  double t_end = 0.0;    // the high stand's end; the shot's hold follows
  // Per dancer: the last configuration's key and the high stand's.
  std::array<KeyPosture, 2> from{};
  std::array<KeyPosture, 2> to{};
  std::array<Vec3, 2> sole_on_thigh{};  // where the head dancer's soles land (left, right)
  std::array<double, 2> foot_yaw{};     // and their headings there
};

// How the head dancer's soles sit on the tail dancer's thighs in a pose: the deepest any point of
// a sole goes into a thigh, and the widest gap left under the sole's lowest point (m), while they
// stand on them (`on` false, both 0, otherwise).
struct ThighContact {
  bool on = false;
  double penetration = 0.0;
  double gap = 0.0;
};
ThighContact thigh_contact(const Performance& performance, const DancerPoses& pose, double t);

}  // namespace liondance::anim
