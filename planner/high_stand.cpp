#include "planner/high_stand.h"

#include <algorithm>
#include <cmath>

#include "planner/text.h"

namespace liondance::planner {

const char* finish_name(Finish f) {
  return f == Finish::kHighStand ? "high_stand" : "none";
}

std::optional<Finish> finish_from_name(const std::string& name) {
  if (name == "none") return Finish::kNone;
  if (name == "high_stand") return Finish::kHighStand;
  return std::nullopt;
}

const char* high_stand_id(HighStandCondition c) {
  switch (c) {
    case HighStandCondition::kHorseStance:
      return "H1";
    case HighStandCondition::kJumpUp:
      return "H2";
    case HighStandCondition::kHold:
      return "H3";
    case HighStandCondition::kClear:
      return "H4";
  }
  return "H?";
}

const char* high_stand_name(HighStandCondition c) {
  switch (c) {
    case HighStandCondition::kHorseStance:
      return "horse stance";
    case HighStandCondition::kJumpUp:
      return "jump up";
    case HighStandCondition::kHold:
      return "hold";
    case HighStandCondition::kClear:
      return "clear";
  }
  return "unknown";
}

namespace {

using M = HighStandModel;

const char* side_name(int side) {
  return side == 0 ? "left" : "right";
}

}  // namespace

HighStandCheck check_high_stand(const Piles& piles, const Limits& limits, const Troupe& troupe,
                                const Configuration& q) {
  HighStandCheck out;
  auto fail = [&](HighStandCondition c, std::string detail) {
    out.violations.push_back({c, std::move(detail)});
  };
  const Performer& tail = troupe.tail;
  const Performer& head = troupe.head;
  const double kt = tail.scale(), kh = head.scale();
  const double tail_shank = (Proportions::kKnee - Proportions::kAnkle) * tail.height;
  const double tail_thigh = (Proportions::kHip - Proportions::kKnee) * tail.height;
  const double head_shank = (Proportions::kKnee - Proportions::kAnkle) * head.height;
  const double head_thigh = (Proportions::kHip - Proportions::kKnee) * head.height;
  const double tail_hip_w = Proportions::kHipHalfWidth * tail.height;
  const double head_hip_w = Proportions::kHipHalfWidth * head.height;

  // The lion's frame: T the tail dancer's feet midpoint, d towards the head dancer's, l its left.
  auto ground = [&](int leg) { return piles[q[leg]].ground(); };
  auto plate = [&](int leg) { return piles[q[leg]].height; };
  const Vec2 H = 0.5 * (ground(kHeadLeft) + ground(kHeadRight));
  const Vec2 T = 0.5 * (ground(kTailLeft) + ground(kTailRight));
  const double sep = length(H - T);
  const Vec2 d = sep > 1e-9 ? (1.0 / sep) * (H - T) : Vec2{1.0, 0.0};
  const Vec2 l{-d.y, d.x};
  HighStandPose& pose = out.pose;
  pose.heading = std::atan2(d.y, d.x);
  const double tail_plates = 0.5 * (plate(kTailLeft) + plate(kTailRight));

  // H1: the tail dancer's feet side by side and level (or sharing one plate), its knees over them
  // with its thighs level: the hips at knee height, behind the knees by what the thigh leaves.
  const bool shared = q[kTailLeft] == q[kTailRight];
  std::array<double, 2> foot_x{}, foot_y{};
  for (int side = 0; side < 2; ++side) {
    const Vec2 p = ground(kTailLeft + side) - T;
    foot_x[side] = shared ? 0.0 : dot(p, d);
    foot_y[side] = shared ? (side == 0 ? 1.0 : -1.0) * M::kSharedFeet * kt : dot(p, l);
  }
  if (!shared) {
    const double spread = length(ground(kTailLeft) - ground(kTailRight));
    const double stagger = std::fabs(foot_x[0] - foot_x[1]);
    if (stagger > M::kStagger * spread)
      fail(HighStandCondition::kHorseStance,
           format_text("tail dancer's feet %.2f m apart along the heading (a horse stance has "
                       "them side by side: at most %.2f m)",
                       stagger, M::kStagger * spread));
    const double gap = std::fabs(plate(kTailLeft) - plate(kTailRight));
    if (gap > M::kLevel)
      fail(HighStandCondition::kHorseStance,
           format_text("tail dancer's plates %.2f m apart in height (its thighs carry the head "
                       "dancer level within %.2f m)",
                       gap, M::kLevel));
  }
  const double hip_z = tail_plates + tail.ankle() + tail_shank;
  pose.tail_hip_height = tail.ankle() + tail_shank;
  std::array<Point3, 2> knee{};
  double back_sum = 0.0;
  bool knees_fit = true;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const double sole_ahead = M::kSoleAhead * tail.height;
    knee[side] = {foot_x[side] - sole_ahead, foot_y[side],
                  plate(kTailLeft + side) + tail.ankle() + tail_shank};
    const double across = foot_y[side] - s * tail_hip_w, up = hip_z - knee[side].z;
    const double room = tail_thigh * tail_thigh - across * across - up * up;
    if (room < 0.0) {
      knees_fit = false;
      fail(HighStandCondition::kHorseStance,
           std::string("tail dancer's ") + side_name(side) + " knee cannot stand over its foot: " +
               format_text("%.2f m out from the hip (thigh %.2f m)", across, tail_thigh));
      continue;
    }
    back_sum += knee[side].x - std::sqrt(room);
  }
  if (!knees_fit) return out;
  const double hip_x = 0.5 * back_sum;
  pose.thighs_back = 0.5 * (knee[0].x + knee[1].x) - hip_x;
  auto world = [&](double x, double y, double z) {
    const Vec2 g = T + x * d + y * l;
    return Point3{g.x, g.y, z};
  };
  {
    const Vec2 g = T + hip_x * d;
    pose.tail_hips = {g.x, g.y, hip_z};
  }

  // The head dancer's soles on the thighs' tops, kStandAlong from hip to knee.
  std::array<Point3, 2> sole{};  // lion frame
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const Point3 hip{hip_x, s * tail_hip_w, hip_z};
    sole[side] = {hip.x + M::kStandAlong * (knee[side].x - hip.x),
                  hip.y + M::kStandAlong * (knee[side].y - hip.y),
                  hip.z + M::kStandAlong * (knee[side].z - hip.z) + M::kThighRadius * kt};
    pose.head_sole[side] = world(sole[side].x, sole[side].y, sole[side].z);
  }

  // H2: each head dancer's foot jumps from its plate onto its thigh (L3's jump limits).
  for (int side = 0; side < 2; ++side) {
    const Pile& from = piles[q[kHeadLeft + side]];
    const Point3& to = pose.head_sole[side];
    pose.jump[side] = std::hypot(to.x - from.x, to.y - from.y);
    pose.climb[side] = to.z - from.height;
  }
  if (!limits.jumps()) {
    fail(HighStandCondition::kJumpUp, "jumps are off (max_jump 0): the head dancer cannot get up");
  } else {
    for (int side = 0; side < 2; ++side) {
      const std::string who = std::string("head dancer's ") + side_name(side) + " foot ";
      if (pose.jump[side] > limits.max_jump)
        fail(HighStandCondition::kJumpUp,
             who + format_text("jumps %.2f m to the thigh (max_jump %g)", pose.jump[side],
                               limits.max_jump));
      if (pose.climb[side] > limits.max_jump_up)
        fail(HighStandCondition::kJumpUp,
             who + format_text("climbs %.2f m to the thigh (max_jump_up %g)", pose.climb[side],
                               limits.max_jump_up));
      if (-pose.climb[side] > limits.max_jump_down)
        fail(HighStandCondition::kJumpUp,
             who + format_text("drops %.2f m to the thigh (max_jump_down %g)", -pose.climb[side],
                               limits.max_jump_down));
    }
  }

  // The head dancer standing on them: its ankles behind the soles, its hips over the ankles'
  // midpoint at Troupe::stand of its leg (the lower of its two legs decides).
  std::array<Point3, 2> ankle{};
  for (int side = 0; side < 2; ++side)
    ankle[side] = {sole[side].x - M::kSoleAhead * head.height, sole[side].y,
                   sole[side].z + head.ankle()};
  const double mid_x = 0.5 * (ankle[0].x + ankle[1].x), mid_y = 0.5 * (ankle[0].y + ankle[1].y);
  double head_hip_z = 1e300;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const double across = mid_y + s * head_hip_w - ankle[side].y, along = mid_x - ankle[side].x;
    const double reach = troupe.stand * head.leg();
    head_hip_z = std::min(
        head_hip_z,
        ankle[side].z + std::sqrt(std::max(0.0, reach * reach - across * across - along * along)));
  }
  pose.head_hip_height = head_hip_z - tail_plates;

  // H3: the tail dancer, upright, holds the back of the head dancer's thighs above the knees.
  const double shoulder_z = hip_z + tail.trunk();
  const double shoulder_w = Proportions::kShoulderHalfWidth * tail.height;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const Point3 hip{mid_x, mid_y + s * head_hip_w, head_hip_z};
    const double share = (head_shank + M::kGripShare * head_thigh) / head.leg();
    const Point3 grip{ankle[side].x + share * (hip.x - ankle[side].x) -
                          (M::kThighRadius * kh + M::kHandRadius * kt),
                      ankle[side].y + share * (hip.y - ankle[side].y),
                      ankle[side].z + share * (hip.z - ankle[side].z)};
    const double reach = std::sqrt((grip.x - hip_x) * (grip.x - hip_x) +
                                   (grip.y - s * shoulder_w) * (grip.y - s * shoulder_w) +
                                   (grip.z - shoulder_z) * (grip.z - shoulder_z)) /
                         tail.arm();
    pose.hold = std::max(pose.hold, reach);
    if (reach > troupe.reach)
      fail(HighStandCondition::kHold,
           format_text(
               "tail dancer's hand %.2f of its arm from the head dancer's thigh (reach %.2f)",
               reach, troupe.reach));
    if (reach < M::kMinHold)
      fail(HighStandCondition::kHold,
           format_text("tail dancer's hand %.2f of its arm from the head dancer's thigh (its "
                       "elbow folds to %.2f at most)",
                       reach, M::kMinHold));
  }

  // H4: the tail dancer's head (and trunk) behind the head dancer's legs.
  const double legs_x = mid_x;
  const double head_gap =
      legs_x - (hip_x + M::kHeadAhead * kt) - M::kHeadRadius * kt - M::kThighRadius * kh;
  const double chest_gap = legs_x - hip_x - 0.15 * kt - M::kShankRadius * kh;
  pose.clearance = std::min(head_gap, chest_gap);
  if (pose.clearance < 0.0)
    fail(HighStandCondition::kClear,
         format_text("the head dancer's legs %.3f m into the tail dancer's head or chest (its "
                     "hips only %.2f m behind its knees)",
                     -pose.clearance, pose.thighs_back));
  return out;
}

std::string describe(const std::vector<HighStandViolation>& violations) {
  std::string out;
  for (const HighStandViolation& v : violations) {
    if (!out.empty()) out += "; ";
    out += std::string(high_stand_id(v.condition)) + " (" + high_stand_name(v.condition) +
           "): " + v.detail;
  }
  return out;
}

}  // namespace liondance::planner
