#pragma once
// Footsteps to the motion of both dancers: key postures per configuration, actions in a stance
// action graph, swings over the piles, and pose_at(t), a pure function of t.
// docs/anim.md has the posture rules, the action graph and the swing curves.

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "anim/flight.h"
#include "anim/math.h"
#include "anim/rhythm.h"
#include "anim/skeleton.h"
#include "planner/configuration.h"
#include "planner/move.h"
#include "planner/pile.h"
#include "planner/troupe.h"

namespace liondance::anim {

struct HighStand;  // anim/high_stand.h

enum Dancer : int { kHeadDancer = 0, kTailDancer = 1 };
inline int dancer_of_leg(int leg) {
  return leg / 2;
}

// Martial-art stances of one dancer, from where its two feet stand (docs/anim.md).
enum class Stance {
  kReady,     // bing bu: feet close (< 0.45 m), upright
  kHorse,     // ma bu: feet side by side and wide, pelvis low between them
  kBowLeft,   // gong bu, left foot forward: weight shifted onto the front foot
  kBowRight,  // gong bu, right foot forward
  kEmpty,     // xu bu: one foot on a plate much higher (> 0.30 m) than the other
};
inline constexpr int kStanceCount = 5;
const char* stance_name(Stance s);  // "ready", "horse", "bow-left", "bow-right", "empty"

// Where one foot is held while it stands on a plate. Its lock, the middle of the toe edge, does
// not move; where the lion turns far from the foot's heading the foot pivots about it (on its
// ball), from one configuration's heading to the next's.
struct Plant {
  int leg = 0;
  planner::PileIndex pile = 0;
  Vec3 sole;  // the sole's centre on the plate top as the foot lands
  // The foot's heading, radians about +z, where the dancer's two feet stand on two plates (the
  // searched value); on a shared plate it is shared_yaw, toes parallel to its partner's.
  double yaw = 0.0;
  double t_land = 0.0;
  double t_lift = 0.0;  // +infinity for the last plant
  bool shared = false;  // the dancer's other foot stands on this plate too, at some moment
  // Where the sole's centre is placed: the plate centre, or beside its partner on a shared
  // plate; it stands there at the lock's heading (lock_yaw), the middle of its headings.
  Vec3 place;
  Vec3 toe;  // the lock
  double lock_yaw = 0.0;
  double shared_yaw = 0.0;
  double heading = 0.0;      // the lion's mean heading where the feet stand on two plates
  std::size_t first = 0;     // the configuration it lands in
  std::vector<double> yaws;  // its heading per configuration from `first`
};

// How one transition (configurations[i] -> [i + 1]) moves the lion: a step of one leg, a
// dancer's jump (both its feet), or the lion's jump (all four; the head dancer first).
struct Transition {
  planner::MoveKind kind = planner::MoveKind::kStep;
  int dancer = 0;  // the stepping or jumping dancer (the head dancer for the lion's jump)
  int leg = 0;     // a step's leg
  double t_begin = 0.0;
  double t_end = 0.0;
  int swing = -1;                     // a step's swing (index into Performance::swings())
  std::array<int, 2> flight{-1, -1};  // per dancer, its flight (index into flights()) or -1
};

// One swing of a free foot from plate to plate.
struct Swing {
  int step = 0;  // index of the footstep (transition) in the plan
  int leg = 0;
  planner::PileIndex from = 0;
  planner::PileIndex to = 0;
  double t_lift = 0.0;
  double t_land = 0.0;
  Vec3 sole_from;
  Vec3 sole_to;
  double yaw_from = 0.0;
  double yaw_to = 0.0;
  double apex = 0.0;         // sole height while it crosses (z)
  double rise_end = 0.35;    // swing phase (0 lift, 1 land) when the sole reaches the apex
  double fall_begin = 0.65;  // and when it starts down
  double highest = 0.0;      // highest plate top under the swing corridor (from/to included)
  double drop = 0.0;         // the sole kept at least this x leg length under the hip (relaxed)
  std::vector<planner::PileIndex> corridor;  // piles other than from/to under the corridor
};

// One edge taken in the stance action graph: the stepping dancer's controller chain.
struct Action {
  int step = 0;
  int dancer = 0;
  int leg = 0;
  Stance from = Stance::kReady;
  Stance to = Stance::kReady;
  double t_begin = 0.0;  // anticipate: dip and shift the weight onto the support foot
  double t_lift = 0.0;   // raise the free leg (and move the pelvis); a jump's take-off
  double t_land = 0.0;   // lower the free leg onto its plate; then settle
  double t_end = 0.0;
  planner::MoveKind kind = planner::MoveKind::kStep;  // a jump moves both the dancer's legs
};

// The points and frames the costume (and the renderer, through it) needs, per frame.
struct Anchors {
  Transform lion_head;  // the lion-head prop: origin at its centre, x forward, z up
  Vec3 head_left_shoulder;
  Vec3 head_right_shoulder;
  Transform head_pelvis;
  Transform tail_pelvis;
  Vec3 tail_back;            // on the tail dancer's back, between the shoulder blades
  Vec3 tail_point;           // where the lion's tail hangs from: behind the tail dancer's pelvis
  std::array<Vec3, 2> grip;  // where the tail dancer's hands hold the head dancer's waist
};

// Where a foot is at a moment: planted (locked on plant `plant`) or swinging.
struct FootState {
  bool planted = true;
  int plant = 0;    // index into Performance::plants() when planted
  int swing = -1;   // index into Performance::swings() when swinging
  int flight = -1;  // index into Performance::flights() when in the air
  Vec3 sole;        // target position of the sole's centre (for a level foot)
  double yaw = 0.0;
  // 0 while planted (the sole level at `yaw`); rising to 1 mid-swing, where the foot follows
  // the shank (neutral ankle) instead of staying level.
  double relax = 0.0;
};

struct DancerPoses {
  std::array<Pose, 2> pose;                                 // [head dancer, tail dancer]
  std::array<std::array<Transform, kJointCount>, 2> world;  // forward_kinematics of pose
  Anchors anchors;
  std::array<FootState, 4> feet;  // legs in the planner's order
  int unreached = 0;  // limbs (legs, head dancer's arms) whose IK target was out of reach
  std::array<int, 2> unreached_by{};  // the same, per dancer
  // Heel raise of each foot, radians: the foot pivots about its toe edge (which keeps its
  // place) when the ankle would otherwise bend up too far; 0 for a flat foot.
  std::array<double, 4> heel_raise{};
  double grip_gap = 0.0;  // how far the tail dancer's hands stop short of the waist, metres
};

// The trunk of one dancer in a key posture; interpolated component-wise between keys.
struct KeyPosture {
  Vec3 pelvis;
  double yaw = 0.0;           // heading of the pelvis (and the lion)
  double pelvis_pitch = 0.0;  // forward tilt
  double pelvis_roll = 0.0;   // + raises the left hip
  double chest_pitch = 0.0;
  double chest_roll = 0.0;
  double head_pitch = 0.0;
  Stance stance = Stance::kReady;
};

// The outcome of a Performance's searches (its key postures and the feet's refined yaws):
// enough to rebuild the same performance without searching again.
struct PerformanceSearch {
  std::vector<std::array<KeyPosture, 2>> keys;  // per configuration: head dancer, tail dancer
  std::vector<double> plant_yaws;               // per plant
};

// The part of a performance its checks sample (the quality report, the searches' own checks):
// [begin, begin + seconds]. The stance held before the first step and after the last changes only
// with the lion head's nod, which repeats every beat, so of a lead-in longer than
// Performance::kHeldBeatsChecked (+1) only its last whole beats are sampled, and of such a hold its
// first: a check's work follows the steps, not the shot's length. Leaving out whole beats keeps the
// nod's phase: the samples are those of the same shot with a shorter lead-in and hold.
struct CheckSpan {
  double begin = 0.0;
  double seconds = 0.0;
};

class Performance {
 public:
  static constexpr double kClearance = 0.10;  // sole above every plate under the swing corridor
  static constexpr double kHeldBeatsChecked = 4.0;  // CheckSpan
  // Below this tempo (a beat longer than a second) the checks sample per beat what they sample
  // per second at it: check_rate.
  static constexpr double kCheckedBpm = 60.0;

  // `configurations` as the planner returns them (start first); consecutive ones differ by a
  // move: one leg (a step), both legs of one dancer (its jump) or all four (the lion's jump).
  // Throws std::invalid_argument for an empty list, a pile index out of range, a transition
  // that is no move, feet of both dancers on one pile, or a bad rhythm.
  Performance(planner::Piles piles, std::vector<planner::Configuration> configurations,
              const Rhythm& rhythm = {}, const Skeleton& head = make_skeleton(),
              const Skeleton& tail = make_skeleton());

  // The same performance again from an earlier one's search() (same piles, configurations,
  // rhythm and skeletons): bitwise the same poses, without the searches (a farm task starts
  // faster). Throws std::invalid_argument when the search does not fit the configurations.
  Performance(planner::Piles piles, std::vector<planner::Configuration> configurations,
              const Rhythm& rhythm, const PerformanceSearch& search,
              const Skeleton& head = make_skeleton(), const Skeleton& tail = make_skeleton());
  PerformanceSearch search() const;

  // Both dancers at time t (seconds; clamped to [0, duration()]). Depends on t and the
  // constructor's inputs only: any frame alone, in any order, gives bitwise the same result.
  DancerPoses pose_at(double t) const;

  double duration() const;
  int frame_count(double fps) const;  // frames 0 .. at t = f / fps covering the shot

  CheckSpan check_span() const;
  // Samples per second for a check asking for `rate`: `rate`, and at a tempo below kCheckedBpm
  // `rate` per beat of that tempo's, so fewer per second. Each step moves the same way at any
  // tempo, only slower, and a check (a joint past its range, a sole in a pile) needs its
  // samples per move, not per second.
  double check_rate(double rate) const;
  // Poses the searches evaluated while building this performance (their work; 0 when rebuilt
  // from a search).
  std::size_t search_poses() const { return search_poses_; }
  // Transitions, each a step or a jump (the name stays from the paper's footsteps).
  std::size_t steps() const { return configurations_.size() - 1; }
  double step_begin(std::size_t step) const;  // the key posture times are step_begin(0..steps)
  // A step takes the rhythm's step; a jump as many whole beats (at least a step's) as its
  // crouch, push, flight, absorption and recovery need.
  const std::vector<Transition>& transitions() const { return transitions_; }

  const planner::Piles& piles() const { return piles_; }
  const std::vector<planner::Configuration>& configurations() const { return configurations_; }
  const Rhythm& rhythm() const { return rhythm_; }
  const Skeleton& skeleton(int dancer) const { return skeletons_[dancer]; }
  const std::vector<Plant>& plants() const { return plants_; }
  const std::vector<Swing>& swings() const { return swings_; }
  const std::vector<Flight>& flights() const { return flights_; }
  const std::vector<Action>& actions() const { return actions_; }
  const KeyPosture& key(std::size_t configuration, int dancer) const {
    return keys_[configuration][dancer];
  }
  // Foot of `leg` at time t (planted or swinging), without posing the bodies.
  FootState foot_at(int leg, double t) const;

  // The high stand after the last configuration (anim/high_stand.h): the head dancer jumps up
  // onto the tail dancer's thighs and stands there to the end of the shot. Throws
  // std::invalid_argument where the last configuration does not admit it (planner/high_stand.h).
  void finish_in_high_stand();
  const HighStand* high_stand() const { return high_stand_.get(); }

 private:
  struct Located {
    std::size_t step;
    double u;  // phase in the step, [0, 1]
  };
  Located locate(double t) const;
  // pose_at, optionally without the tail dancer (the head dancer's key search needs only it).
  // `held`, when given, gets each dancer's pelvis as the grip model places it before the
  // adjustments every moment repeats (the head dancer's sit-back): hold_keys reads it.
  DancerPoses evaluate(double t, bool with_tail, std::array<Vec3, 2>* held = nullptr) const;
  DancerPoses search_pose(double t, bool with_tail);  // evaluate, counted in search_poses_
  // `raw`: a jump flies from the keys themselves, not from held_ (hold_key computing it).
  KeyPosture blended(int dancer, Located at, double t, bool raw = false) const;
  void build_plants();
  void build_timing();  // transitions_ and flights_ from the plants' places, then plant times
  void settle_plant(Plant& p) const;  // its headings per configuration and its lock, from yaw
  double stand_yaw(std::size_t configuration, int leg) const;
  Vec3 stand_sole(std::size_t configuration, int leg) const;
  Vec3 plant_sole(const Plant& p, double yaw) const;  // the sole's centre at a heading
  FlightPath flight_path(std::size_t step, int dancer) const;
  void shape_flight(Flight& f) const;      // its pelvis from its path and times
  std::vector<double> choose_foot_yaws();  // returns the rule's yaws
  void refine_foot_yaws(const std::vector<double>& rule_yaw);
  // The plain posture rule for dancer d in configuration i (docs/anim.md, "Posture rules"), with
  // the search's free parameters.
  KeyPosture rule_key(std::size_t configuration, int dancer, double bend, double shift,
                      double dip) const;
  void validate_input() const;
  void build_keys();
  void build_actions();
  void build_swings();
  // Where each dancer's pelvis stands in each configuration once the grip model has placed it
  // (the head dancer's band, the tail dancer's hips at the belt): a jump leaves from and lands
  // on these, so the dancers fly between two stances that hold the belt. hold_key redoes one
  // configuration's (the key search, after changing its key).
  void hold_keys();
  void hold_key(std::size_t configuration);

  // Where the dancers' feet midpoints stand at a moment (blended over a step as the trunks are,
  // over a jump as its flights carry the feet):
  // their separation, the head dancer's plates above the tail dancer's, and each one's plates.
  struct Footing {
    double separation = 0.0;
    double dz = 0.0;
    std::array<double, 2> plates{};
  };
  Footing footing(Located at, double t) const;
  // How far dancer d is into a jump's flight, 0 standing to 1 in the air (C2 but at the push's
  // start and the absorption's end, where it is C1).
  double airborne(int d, Located at, double t) const;

  planner::Piles piles_;
  std::vector<planner::Configuration> configurations_;
  Rhythm rhythm_;
  std::array<Skeleton, 2> skeletons_;
  // The performers as the planner sees them (planner/troupe.h), at the skeletons' heights: the
  // grip model the dancers' hips are posed for.
  planner::Troupe troupe_;
  planner::GripReach grip_;
  std::vector<double> facing_;                // lion heading per configuration (unwrapped)
  std::vector<std::array<int, 4>> plant_of_;  // per configuration, each leg's plant
  std::vector<Plant> plants_;
  std::vector<Transition> transitions_;
  std::vector<Swing> swings_;    // one per step
  std::vector<Flight> flights_;  // one per jumping dancer per jump
  std::vector<Action> actions_;
  std::vector<std::array<KeyPosture, 2>> keys_;
  std::vector<std::array<Vec3, 2>> held_;  // hold_keys
  std::size_t search_poses_ = 0;

  // The high stand (high_stand.cpp): evaluate goes there after step_begin(steps()).
  DancerPoses evaluate_high_stand(double t) const;
  std::shared_ptr<const HighStand> high_stand_;
  double high_stand_seconds_ = 0.0;
};

// The middle of the sole's front (toe) edge in the foot frame: where a planted foot is locked
// (with a flat foot the whole sole is locked with it).
Vec3 toe_offset(const Skeleton& skeleton);

// Points of a dancer's sole (a grid over the bottom of the foot box) for a foot frame.
std::vector<Vec3> sole_points(const Skeleton& skeleton, const Transform& ankle, int nx = 5,
                              int ny = 3);

}  // namespace liondance::anim
