// The grip by construction: the dancers' hips where the planner's grip model (planner/troupe.h)
// assumes them, so that any stance the planner finds legal under it holds the belt
// (docs/anim.md, "The grip").

#include <algorithm>
#include <cmath>

#include "anim/posture.h"

namespace liondance::anim::posture {

namespace {

constexpr double kBandSoft = 0.02;  // metres: the bands' smooth edges
// and the tail dancer's hips' way to the belt, which can move fast (a partner jumping).
constexpr double kBeltSoft = 0.08;
// The tail dancer's hands reach for the belt from this share of the arm (the trunk fit's aim),
// with the trunk bent this far for a low belt and as its key has it for a high one.
constexpr double kReach = 0.85;
constexpr double kLowBend = 70.0 * kDegree;
constexpr double kBeyond = 0.10;     // metres
constexpr double kLegMargin = 0.04;  // the hips rise this far short of the legs' reach

// The shoulders' midpoint relative to the pelvis for the trunk bent to `bend` (pelvis and chest
// together) as the trunk fit bends it.
Vec3 shoulders_at(const Skeleton& tail, const KeyPosture& k, double bend, double hip_room) {
  const KeyPosture q = bend_trunk(k, bend - (k.pelvis_pitch + k.chest_pitch), hip_room);
  const Vec3 mid = 0.5 * (tail.offsets[kLShoulder] + tail.offsets[kRShoulder]);
  return chest_world(tail, q).apply(mid) - q.pelvis;
}

}  // namespace

void keep_hips_in_band(KeyPosture& k, double plates, double low, double high) {
  k.pelvis.z =
      smooth_min(smooth_max(k.pelvis.z, plates + low, kBandSoft), plates + high, kBandSoft);
}

void hips_to_the_belt(const Skeleton& tail, KeyPosture& k, const std::array<Vec3, 2>& grips,
                      double plates, double low, double high, PelvisBounds legs, double hip_room) {
  const Vec3 g = 0.5 * (grips[0] + grips[1]);
  const Vec3 to_grip = flat(g - k.pelvis);
  const double ahead = length(to_grip);
  const Vec3 dir = normalize(to_grip, heading(k.yaw));
  const double want = kReach * tail.arm() + grip_hand(tail);
  // The heights of the pelvis from which the shoulders, bent so, are within `want` of the belt:
  // the vertical room sqrt(want^2 - dx^2) either side of the belt's height. A belt further ahead
  // than that is left to the trunk's bend (sinking would not bring it nearer): the sinking fades
  // out over kBeyond.
  auto room = [&](Vec3 s) {
    const double dx = ahead - dot(flat(s), dir);
    return std::sqrt(std::max(want * want - dx * dx, 0.0));
  };
  // Whether the trunk bent for a low belt reaches the belt's distance at all.
  auto within = [&](Vec3 s) { return smooth5((want - (ahead - dot(flat(s), dir))) / kBeyond); };
  const Vec3 bent =
      shoulders_at(tail, k, std::max(kLowBend, k.pelvis_pitch + k.chest_pitch), hip_room);
  const double highest = g.z - bent.z + room(bent);
  const Vec3 upright = shoulders_at(tail, k, k.pelvis_pitch + k.chest_pitch, hip_room);
  const double lowest = g.z - upright.z - room(upright);
  // Down to a low belt, up to a high one, only as far as the band and the legs allow.
  const double floor = std::max(plates + low, legs.low),
               ceiling = std::min(plates + high, legs.high - kLegMargin);
  const double z0 = k.pelvis.z;
  const double down = smooth_min(z0, smooth_max(highest, floor, kBandSoft), kBeltSoft);
  const double z1 = z0 + within(bent) * (down - z0);
  k.pelvis.z = smooth_min(smooth_max(z1, smooth_min(lowest, ceiling, kBandSoft), kBeltSoft),
                          std::max(z1, ceiling), kBandSoft);
}

}  // namespace liondance::anim::posture
