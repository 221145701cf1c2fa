// Capsules around the skeleton's segments and their distances.

#include "anim/body.h"

#include <algorithm>
#include <cmath>

namespace liondance::anim {

const char* body_part_name(int part) {
  static const char* kNames[kBodyPartCount] = {
      "waist",     "chest",  "head",    "l_upper_arm", "l_forearm", "l_hand", "r_upper_arm",
      "r_forearm", "r_hand", "l_thigh", "l_shank",     "r_thigh",   "r_shank"};
  return part >= 0 && part < kBodyPartCount ? kNames[part] : "unknown";
}

double waist_radius(const Skeleton& s) {
  return 0.14 * s.scale();
}
double hand_radius(const Skeleton& s) {
  return 0.045 * s.scale();
}
double upper_arm_radius(const Skeleton& s) {
  return 0.05 * s.scale();
}
double forearm_radius(const Skeleton& s) {
  return 0.04 * s.scale();
}

Body body_capsules(const Skeleton& s, const std::array<Transform, kJointCount>& w) {
  const double k = s.scale();
  auto at = [&](int j) { return w[j].translation; };
  Body b;
  b[kPartPelvis] = {at(kPelvis), at(kChest), waist_radius(s)};
  b[kPartChest] = {at(kChest), at(kHead), 0.15 * k};
  const Vec3 skull = w[kHead].apply({0.02 * k, 0.0, 0.11 * k});
  b[kPartHead] = {skull, skull, 0.11 * k};
  b[kPartLUpperArm] = {at(kLShoulder), at(kLElbow), upper_arm_radius(s)};
  b[kPartLForearm] = {at(kLElbow), at(kLHand), forearm_radius(s)};
  b[kPartLHand] = {at(kLHand), at(kLHand), hand_radius(s)};
  b[kPartRUpperArm] = {at(kRShoulder), at(kRElbow), upper_arm_radius(s)};
  b[kPartRForearm] = {at(kRElbow), at(kRHand), forearm_radius(s)};
  b[kPartRHand] = {at(kRHand), at(kRHand), hand_radius(s)};
  b[kPartLThigh] = {at(kLHip), at(kLKnee), 0.08 * k};
  b[kPartLShank] = {at(kLKnee), at(kLAnkle), 0.055 * k};
  b[kPartRThigh] = {at(kRHip), at(kRKnee), 0.08 * k};
  b[kPartRShank] = {at(kRKnee), at(kRAnkle), 0.055 * k};
  return b;
}

double segment_distance(Vec3 p0, Vec3 p1, Vec3 q0, Vec3 q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  const double eps = 1e-18;
  double s = 0.0, t = 0.0;
  if (a <= eps && e <= eps) return length(r);
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2);
      const double denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return distance(p0 + s * d1, q0 + t * d2);
}

double capsule_distance(const Capsule& p, const Capsule& q) {
  return segment_distance(p.a, p.b, q.a, q.b) - p.radius - q.radius;
}

BodyContact body_distance(const Body& a, const Body& b) {
  BodyContact c;
  for (int i = 0; i < kBodyPartCount; ++i)
    for (int j = 0; j < kBodyPartCount; ++j) {
      const double d = capsule_distance(a[i], b[j]);
      if (d < c.distance) c = {d, i, j};
    }
  return c;
}

}  // namespace liondance::anim
