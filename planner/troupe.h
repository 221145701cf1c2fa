#pragma once
// The performers, as the planner and the animator both see them: the two dancers' proportions,
// the postures the grip model allows them, and the costume's length. The animator builds its
// skeletons from these (anim/skeleton.h); the planner derives its grip condition from them
// (Limits::grip). One description, two readers: a plan the planner finds legal is one the
// animator can hold together. docs/planner.md, "The performers".

#include <memory>
#include <vector>

namespace liondance::planner {

// Heights above the floor as fractions of stature, standing upright (Drillis & Contini; Winter,
// "Biomechanics and Motor Control of Human Movement", Fig. 4.1), and half-breadths.
struct Proportions {
  static constexpr double kHip = 0.530;       // greater trochanter ~ hip joint centre
  static constexpr double kChest = 0.650;     // thoraco-lumbar junction
  static constexpr double kNeck = 0.846;      // between shoulder (0.818) and chin (0.870)
  static constexpr double kShoulder = 0.818;  // acromion
  static constexpr double kElbow = 0.630;
  static constexpr double kWrist = 0.485;
  static constexpr double kKnee = 0.285;
  static constexpr double kAnkle = 0.039;
  static constexpr double kShoulderHalfWidth = 0.129;  // biacromial breadth 0.259 / 2
  static constexpr double kHipHalfWidth = 0.050;       // hip joint centres ~0.10 H apart
  static constexpr double kGripHand = 0.05;            // wrist to the middle of a closed hand
};

// One dancer's body, from its standing height.
struct Performer {
  double height = 1.75;

  double leg() const { return (Proportions::kHip - Proportions::kAnkle) * height; }
  double ankle() const { return Proportions::kAnkle * height; }  // ankle above the sole
  double trunk() const { return (Proportions::kShoulder - Proportions::kHip) * height; }
  // Shoulder to the middle of the closed hand, the arm straight.
  double arm() const {
    return (Proportions::kShoulder - Proportions::kWrist + Proportions::kGripHand) * height;
  }
  double scale() const { return height / 1.75; }

  friend bool operator==(const Performer&, const Performer&) = default;
};

inline constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

// The two dancers, the postures the grip model lets them take, and the costume.
struct Troupe {
  Performer head;
  Performer tail;
  // Hip height above the plate, as hip-to-ankle distance / leg length: the tail dancer's lowest
  // crouch (a deep squat, to hold a head dancer below it), the head dancer's (it carries the
  // lion head in a horse stance at most), and the highest stand (the knee never locks).
  double crouch = 0.60;
  double head_crouch = 0.80;
  double stand = 0.97;
  // The tail dancer's trunk forward of vertical (hips and spine together), radians: the flat
  // back of the lion's body.
  double lean_max = 1.5708;  // 90 degrees
  // The hand holds at most this share of the straight arm's reach from the shoulder.
  double reach = 0.98;
  // The grip on the back of the head dancer's belt: behind its hips and above them (x scale).
  double grip_back = 0.12;
  double grip_up = 0.12;
  // How far the head dancer may sit its hips back over its heels, towards the tail dancer,
  // leaning its trunk forward to balance the lion head (x scale): it gives the grip that much
  // more room, and the animator sits it back only as far as the grip needs (GripReach::sit_back).
  double head_sit_back = 0.15;
  // The knee's and the ankle's ranges (radians; AAOS, Greene & Heckman 1994; Norkin & White
  // 2016): the animator's joint limits (anim/skeleton.h) and the planner's leg reach (LegReach)
  // are both read from here.
  double knee_flexion_max = 150.0 * kRadiansPerDegree;
  double ankle_dorsiflexion_max = 45.0 * kRadiansPerDegree;
  double ankle_plantarflexion_max = 50.0 * kRadiansPerDegree;
  double ankle_inversion_max = 35.0 * kRadiansPerDegree;
  double ankle_eversion_max = 20.0 * kRadiansPerDegree;
  // The lion's body cloth from the back of the head to the tail dancer's hips: the dancers'
  // feet midpoints can never stand further apart than this less the head's overhang.
  double costume_length = 2.2;
  double head_overhang = 0.6;

  friend bool operator==(const Troupe&, const Troupe&) = default;
};

// Where the tail dancer's hands hold the waist from, for one moment: its hip height above its
// plates and its lean, and how far the hands stay short of the grip (0 when they hold it).
struct GripPose {
  double hip = 0.0;   // hip joints above the tail dancer's plates (m)
  double lean = 0.0;  // trunk forward of vertical (radians)
  double gap = 0.0;   // hand to grip, beyond the reach (m); 0 when held
};

// How the tail dancer holds a grip `ahead` metres in front of its hips (horizontally) and `up`
// metres above its plates: with its hips at `hip_rest` and the least lean that reaches; else
// with the hips anywhere in [hip_low, hip_high] (what its legs allow at that moment), as close
// to `hip_rest` as the least lean lets them; else the nearest miss. The animator poses the tail
// dancer with this; the planner's table below is built from it.
GripPose hold_grip(const Troupe& troupe, double ahead, double up, double hip_low, double hip_high,
                   double hip_rest);

// The grip condition the planner checks (L7): the horizontal distances between the dancers'
// feet midpoints at which the tail dancer holds the head dancer's belt, an interval
// [min_separation(dz), max_separation(dz)] for dz, the head dancer's plates above the tail
// dancer's. It assumes the head dancer's hips
// anywhere in its crouch-stand band (the worst case), the tail dancer's anywhere in its own,
// its hips over its feet. Default-constructed: disabled (the paper's model has no grip).
class GripReach {
 public:
  GripReach() = default;
  // Tabulated once per troupe and process (a few tens of ms), then shared.
  explicit GripReach(const Troupe& troupe);

  bool enabled() const { return table_ != nullptr; }
  // Empty (max < min, -infinity and +infinity) where no distance works; [-inf, +inf] when
  // disabled. Sampled every kDzStep; between samples the narrower neighbour holds. The maximum
  // counts the head dancer sitting back by up to Troupe::head_sit_back.
  double max_separation(double dz) const;
  double min_separation(double dz) const;
  bool holds(double separation, double dz) const;
  // How far the head dancer's hips sit back (towards the tail dancer, metres) at this
  // separation and dz: 0 while the tail dancer holds the belt without it, then as much as the
  // separation goes past that, up to Troupe::head_sit_back. The animator poses the head dancer
  // with it; the belt is then that much nearer the tail dancer.
  double sit_back(double separation, double dz) const;

  static constexpr double kDzMin = -3.5;  // metres; beyond the ends the end value holds
  static constexpr double kDzMax = 3.5;
  static constexpr double kDzStep = 0.01;

 private:
  struct Entry {
    double min;
    double max;  // with the head dancer's hips over its feet
  };
  std::shared_ptr<const std::vector<Entry>> table_;
  double sit_back_ = 0.0;  // the most the head dancer sits back
};

// The band of hip heights above their plates the grip table assumes for each dancer, metres;
// the animator keeps its dancers' hips inside it.
double hip_low(const Troupe& troupe, int dancer);  // 0 head dancer, 1 tail dancer
double hip_high(const Troupe& troupe, int dancer);

// The legs' reach (L4 with the performers' model): a dancer stands on two plates `spread`
// apart (horizontally) and `gap` apart in height when one hip height puts both ankles within
// its legs' span, from the knee folded to knee_flexion_max (hip to ankle
// sqrt(thigh^2 + shank^2 + 2 thigh shank cos(knee_flexion_max))) to standing at Troupe::stand.
// Default-constructed: disabled (the paper's model has max_height_gap alone).
class LegReach {
 public:
  LegReach() = default;
  explicit LegReach(const Troupe& troupe);

  bool enabled() const { return enabled_; }
  // The most height difference between dancer d's plates at this spread (-infinity when the
  // legs cannot span it at all; +infinity when disabled).
  double max_gap(int dancer, double spread) const;
  bool holds(int dancer, double spread, double gap) const { return gap <= max_gap(dancer, spread); }
  double shortest(int dancer) const { return shortest_[dancer]; }  // hip to ankle, knee folded
  double longest(int dancer) const { return longest_[dancer]; }    // standing

 private:
  bool enabled_ = false;
  double shortest_[2] = {0.0, 0.0};
  double longest_[2] = {0.0, 0.0};
};

// The farthest the dancers' feet midpoints may stand apart before the costume tears.
double costume_separation(const Troupe& troupe);

}  // namespace liondance::planner
