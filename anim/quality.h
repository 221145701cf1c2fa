#pragma once
// Measured quality of a performance, sampled over its whole length (docs/anim.md, "Quality").

#include <array>
#include <optional>
#include <string>

#include "anim/performance.h"

namespace liondance::anim {

struct QualityOptions {
  double fps = 24.0;
  // Samples per frame: the measures run at fps * oversample, over the performance's
  // check_span and slowed with the tempo by its check_rate.
  int oversample = 4;
};

struct QualityReport {
  double fps = 0.0;
  int samples = 0;
  double seconds = 0.0;          // the whole shot
  double sampled_seconds = 0.0;  // of it, the check_span (the rest repeats the standing)
  int oversample = 0;
  double rate = 0.0;  // samples per second (check_rate of fps * oversample)

  // Feet
  // Largest move of a planted foot from its lock: the toe edge's middle, and the sole's centre
  // too while the heel is down.
  double planted_slide_mm = 0.0;
  double max_heel_raise_deg = 0.0;  // planted feet pivot about the toe edge when the ankle is
                                    // bent up too far
  // Largest horizontal offset of a planted sole from where its plant places it (the plate
  // centre; beside its partner when both feet share the plate): raised heels and pivots move it.
  double plate_offset_mm = 0.0;
  int sole_outside_plate = 0;   // planted foot-samples with a sole corner off its plate
  int soles_overlapping = 0;    // samples with a dancer's two soles overlapping on one plate
  double penetration_mm = 0.0;  // deepest a sole goes into a pile (cylinder) or the ground
  // Lowest a swinging or flying sole passes above a plate under it (other than the swing's own
  // two, or the jumping dancer's take-off and landing plates); +infinity when none does.
  double min_swing_clearance_m = 0.0;

  // Bodies
  int ik_failures = 0;       // limb-samples whose target was out of reach
  int limit_violations = 0;  // DOF-samples outside the joint limits
  double worst_limit_excess_deg = 0.0;
  std::string worst_limit_dof;       // e.g. "tail:l_ankle.a(y)"
  double min_body_distance_m = 0.0;  // capsule model, head vs tail dancer; < 0 overlaps
  double interpenetration_mm = 0.0;  // max(0, -min_body_distance)
  std::string closest_parts;         // e.g. "tail:head / head:waist"
  double max_grip_gap_mm = 0.0;      // tail dancer's hands short of the head dancer's waist
  // The high stand (anim/high_stand.h): samples with the head dancer on the tail dancer's
  // thighs, how deep its soles go into them, and how far a sole's lowest point stays above its
  // thigh (it should rest on it).
  int thigh_samples = 0;
  double thigh_penetration_mm = 0.0;
  double thigh_gap_mm = 0.0;
  // Share of the samples where they stop more than kGripOffMm short (the hands visibly off).
  double grip_off_fraction = 0.0;
  static constexpr double kGripOffMm = 50.0;
  // The one test for "the hands are off the waist".
  static bool hands_off_waist(const DancerPoses& p) { return 1e3 * p.grip_gap > kGripOffMm; }

  // Smoothness
  double max_joint_jerk = 0.0;  // m/s^3, world joint positions (third differences)
  // A pop: a joint jerking harder than this from one 96 Hz sample to the next (a knee flipping,
  // a trunk jumping between two fits) is faulty.
  static constexpr double kPopJerk = 150000.0;
  // Dimensionless squared jerk of each swinging sole, (T^5 / L^2) * integral |x'''|^2 dt
  // (T duration, L path length; 720 for a straight minimum-jerk move).
  double max_dimensionless_jerk = 0.0;
  double mean_dimensionless_jerk = 0.0;

  // Hook for the costume: the largest stretch of the lion's cloth, filled by the costume code.
  std::optional<double> costume_stretch;
};

// Third differences of every joint's world position over samples dt apart: add() gives the
// largest joint jerk at the latest sample (m/s^3; 0 until four samples are in).
class JerkTracker {
 public:
  double add(const DancerPoses& p, double dt);
  double max() const { return max_; }

 private:
  std::array<std::array<Vec3, 2 * kJointCount>, 4> ring_{};
  int count_ = 0;
  double max_ = 0.0;
};

QualityReport measure_quality(const Performance& performance, const QualityOptions& options = {});

// How deep the deepest sole goes into a pile (its cylinder) or the ground at pose p, m (0 when
// every foot is clear).
double foot_penetration(const Performance& performance, const DancerPoses& p);

// One "name: value unit" line per measure.
std::string describe(const QualityReport& report);

}  // namespace liondance::anim
