#pragma once
// The high stand: the head dancer standing on the tail dancer's thighs, the lion head raised, a
// pose a plan can end on. Whether a configuration admits it (the tail dancer's plates hold a deep
// horse stance, the head dancer can jump up onto its thighs, the bodies stack within the tail
// dancer's arms and clear of each other) and where the pose puts the feet; from the performers
// (planner/troupe.h) and the jump limits (planner/limits.h). docs/planner.md, "The high stand".

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "planner/configuration.h"
#include "planner/limits.h"
#include "planner/pile.h"
#include "planner/troupe.h"

namespace liondance::planner {

// How a plan ends: standing in its goal configuration, or going on into the high stand.
enum class Finish { kNone, kHighStand };
const char* finish_name(Finish f);  // "none", "high_stand"
std::optional<Finish> finish_from_name(const std::string& name);

enum class HighStandCondition {
  kHorseStance,  // H1 the tail dancer's plates hold a deep horse stance
  kJumpUp,       // H2 each head dancer's foot can jump from its plate onto a thigh
  kHold,         // H3 the tail dancer's hands reach the head dancer's thighs
  kClear,        // H4 the tail dancer's head and trunk clear of the head dancer's legs
};
const char* high_stand_id(HighStandCondition c);    // "H1" ... "H4"
const char* high_stand_name(HighStandCondition c);  // "horse stance", ...

struct HighStandViolation {
  HighStandCondition condition;
  std::string
      detail;  // e.g. "head dancer's left foot climbs 0.70 m to the thigh (max_jump_up 0.6)"
};

struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// The pose's key numbers (world, metres). The model: the tail dancer's shins vertical over its
// ankles, its thighs level, its hips behind its knees by what the thighs' length leaves after
// the feet's sideways spread; the head dancer's soles on the thighs' tops kStandAlong of the way
// from hip to knee, its legs at Troupe::stand of their length.
struct HighStandPose {
  double heading = 0.0;             // the lion's heading (d), radians from +x
  std::array<Point3, 2> head_sole;  // the head dancer's sole centres on the thighs (left, right)
  Point3 tail_hips;                 // the midpoint of the tail dancer's hip joints
  double tail_hip_height = 0.0;     // the tail dancer's hip joints above its plates (their mean)
  double thighs_back = 0.0;         // its hips behind its knees along the heading (f)
  double head_hip_height = 0.0;     // the head dancer's hip joints above the tail dancer's plates
  std::array<double, 2> jump{};     // per head foot: horizontal distance plate -> thigh
  std::array<double, 2> climb{};    // per head foot: thigh top above its plate
  double hold = 0.0;       // the tail dancer's shoulder to the thigh grip / arm (worse side)
  double clearance = 0.0;  // the tail dancer's head to the head dancer's legs (surfaces)
};

struct HighStandCheck {
  std::vector<HighStandViolation> violations;  // in condition order; empty when admitted
  HighStandPose pose;                          // as far as it could be computed
  bool admits() const { return violations.empty(); }
};

// Model constants (x stature / 1.75 where lengths).
struct HighStandModel {
  static constexpr double kStandAlong = 0.9;     // sole centres this share from hip to knee
  static constexpr double kThighRadius = 0.08;   // the thighs' flesh over the bone (anim/body.cpp)
  static constexpr double kShankRadius = 0.055;  // the shanks' (anim/body.cpp)
  static constexpr double kHeadRadius = 0.11;    // the skull (anim/body.cpp)
  static constexpr double kHeadAhead = 0.02;     // the skull's centre ahead of the neck
  static constexpr double kHandRadius = 0.045;   // the tail dancer's closed hand
  static constexpr double kSoleAhead = 0.0456;   // sole centre ahead of the ankle, x stature
  static constexpr double kSharedFeet = 0.064;   // feet sharing a plate: each sole this far out
  static constexpr double kGripShare = 0.75;     // the grip this share up the head dancer's thigh
  static constexpr double kMinHold = 0.5;        // nearer, the elbow folds past the animator's 0.38
  static constexpr double kStagger = 0.35;       // feet side by side: stagger <= this x spread
  static constexpr double kLevel = 0.10;         // m: the two tail plates' height gap at most
};

// Whether q admits the high stand, and its key numbers.
HighStandCheck check_high_stand(const Piles& piles, const Limits& limits, const Troupe& troupe,
                                const Configuration& q);

// One short sentence: "H2 (jump up): ...; H4 (...): ...".
std::string describe(const std::vector<HighStandViolation>& violations);

}  // namespace liondance::planner
