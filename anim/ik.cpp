// Two-bone IK: the law of cosines without trigonometry, then frames from the hinge axis.

#include "anim/ik.h"

#include <algorithm>
#include <cmath>

namespace liondance::anim {

TwoBoneSolution solve_two_bone(Vec3 root, Vec3 target, double upper_length, double lower_length,
                               Vec3 pole, double hinge_sign) {
  TwoBoneSolution s;
  const double a = upper_length, b = lower_length;
  const Vec3 axis = normalize(target - root, {0.0, 0.0, -1.0});
  double d = distance(root, target);

  // Reach: clamp the distance into [|a - b|, a + b] and say so.
  const double tol = 1e-9;
  if (d > a + b + tol || d < std::fabs(a - b) - tol) s.reached = false;
  d = std::clamp(d, std::fabs(a - b), a + b);

  // Middle joint on the circle where the two spheres meet, on the pole's side.
  Vec3 p = reject(pole, axis);
  p = normalize(p, normalize(reject({1.0, 0.0, 0.0}, axis), {0.0, 1.0, 0.0}));
  const double x = d > 0.0 ? (a * a - b * b + d * d) / (2.0 * d) : 0.0;
  const double h = std::sqrt(std::max(0.0, a * a - x * x));
  s.middle = root + x * axis + h * p;
  const Vec3 t = normalize(s.middle - root, axis);
  const Vec3 target_clamped = root + d * axis;
  const Vec3 l = normalize(target_clamped - s.middle, axis);
  s.end = s.middle + b * l;
  s.bend = det_acos(dot(t, l));

  // Frames: z back up the segment, y the hinge, x = y cross z.
  const Vec3 hinge = hinge_sign * normalize(cross(p, axis), {0.0, 1.0, 0.0});
  const Vec3 zu = -t, zl = -l;
  const Vec3 yu = normalize(reject(hinge, zu), hinge);
  const Vec3 yl = normalize(reject(hinge, zl), hinge);
  s.upper = from_frame(cross(yu, zu), yu, zu);
  s.lower = from_frame(cross(yl, zl), yl, zl);
  return s;
}

}  // namespace liondance::anim
