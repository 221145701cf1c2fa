#pragma once
// Analytic two-bone inverse kinematics (hip-knee-ankle, shoulder-elbow-wrist) with a pole
// vector that chooses the plane the middle joint bends in.

#include "anim/math.h"

namespace liondance::anim {

struct TwoBoneSolution {
  Vec3 middle;        // knee or elbow, world
  Vec3 end;           // where the end joint lands (the target when reached)
  Quat upper;         // world rotation of the upper segment's frame (limb along local -z)
  Quat lower;         // world rotation of the lower segment's frame
  double bend = 0.0;  // angle between the segments, radians (0 = straight)
  bool reached = true;
};

// The chain root (hip, shoulder) sits at `root`; segments of length `upper_length` and
// `lower_length`; the end joint should reach `target`. The middle joint is displaced towards
// `pole` (its component perpendicular to root -> target). The segment frames have local z
// pointing back up the limb and share the hinge as local y: with `hinge_sign` = +1 the lower
// segment turns about +y by +bend (a knee bending backwards), with -1 by -bend (an elbow).
// When the target is out of reach (farther than the two lengths, or nearer than their
// difference) `reached` is false and the limb points at it, as straight (or folded) as it goes.
TwoBoneSolution solve_two_bone(Vec3 root, Vec3 target, double upper_length, double lower_length,
                               Vec3 pole, double hinge_sign);

}  // namespace liondance::anim
