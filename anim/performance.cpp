// Footsteps to motion: a Performance is built once (the timeline, the key postures and the
// feet's headings) and pose_at(t) poses both dancers from them, a pure function of t.

#include "anim/performance.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "anim/body.h"
#include "anim/posture.h"

namespace liondance::anim {

using namespace posture;

namespace {

planner::Troupe performers(const Skeleton& head, const Skeleton& tail) {
  planner::Troupe t;
  t.head.height = head.height;
  t.tail.height = tail.height;
  return t;
}

}  // namespace

const char* stance_name(Stance s) {
  switch (s) {
    case Stance::kReady:
      return "ready";
    case Stance::kHorse:
      return "horse";
    case Stance::kBowLeft:
      return "bow-left";
    case Stance::kBowRight:
      return "bow-right";
    case Stance::kEmpty:
      return "empty";
  }
  return "unknown";
}

Vec3 toe_offset(const Skeleton& s) {
  return s.sole_centre_offset() + Vec3{0.5 * s.foot_length(), 0.0, 0.0};
}

std::vector<Vec3> sole_points(const Skeleton& s, const Transform& ankle, int nx, int ny) {
  std::vector<Vec3> out;
  const Vec3 c = s.sole_centre_offset();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x = nx > 1 ? (double(i) / (nx - 1) - 0.5) * s.foot_length() : 0.0;
      const double y = ny > 1 ? (double(j) / (ny - 1) - 0.5) * s.foot_width() : 0.0;
      out.push_back(ankle.apply(c + Vec3{x, y, 0.0}));
    }
  return out;
}

Performance::Performance(planner::Piles piles, std::vector<planner::Configuration> configurations,
                         const Rhythm& rhythm, const Skeleton& head, const Skeleton& tail)
    : piles_(std::move(piles)),
      configurations_(std::move(configurations)),
      rhythm_(rhythm),
      skeletons_{head, tail},
      troupe_(performers(head, tail)),
      grip_(troupe_) {
  validate_input();
  build_plants();
  build_timing();
  const std::vector<double> rule_yaw = choose_foot_yaws();
  build_swings();
  build_keys();
  build_actions();
  refine_foot_yaws(rule_yaw);
  hold_keys();
}

Performance::Performance(planner::Piles piles, std::vector<planner::Configuration> configurations,
                         const Rhythm& rhythm, const PerformanceSearch& search,
                         const Skeleton& head, const Skeleton& tail)
    : piles_(std::move(piles)),
      configurations_(std::move(configurations)),
      rhythm_(rhythm),
      skeletons_{head, tail},
      troupe_(performers(head, tail)),
      grip_(troupe_) {
  validate_input();
  build_plants();
  build_timing();
  if (search.keys.size() != configurations_.size() || search.plant_yaws.size() != plants_.size())
    throw std::invalid_argument(
        "performance: the search is for another plan (" + std::to_string(search.keys.size()) +
        " keys, " + std::to_string(search.plant_yaws.size()) + " plants; expected " +
        std::to_string(configurations_.size()) + " and " + std::to_string(plants_.size()) + ")");
  // The state the searching constructor ends in: final yaws, swings built from them, keys, and
  // actions (whose times do not depend on the yaws).
  for (std::size_t p = 0; p < plants_.size(); ++p) {
    plants_[p].yaw = search.plant_yaws[p];
    settle_plant(plants_[p]);
  }
  build_swings();
  keys_ = search.keys;
  build_actions();
  hold_keys();
}

PerformanceSearch Performance::search() const {
  PerformanceSearch s;
  s.keys = keys_;
  for (const Plant& p : plants_)
    s.plant_yaws.push_back(p.yaw);
  return s;
}

DancerPoses Performance::search_pose(double t, bool with_tail) {
  ++search_poses_;
  return evaluate(t, with_tail);
}

double Performance::airborne(int d, Located at, double t) const {
  if (steps() == 0) return 0.0;
  const int f = transitions_[at.step].flight[d];
  if (f < 0) return 0.0;
  // In the air, the stance's rules easing off over the push and back on over the absorption.
  const Flight& fl = flights_[f];
  return smooth5((t - fl.t_crouch) / (fl.t_off - fl.t_crouch)) *
         smooth5((fl.t_absorbed - t) / (fl.t_absorbed - fl.t_land));
}

Performance::Footing Performance::footing(Located at, double t) const {
  auto of = [&](std::size_t i) {
    const planner::Configuration& q = configurations_[i];
    Footing f;
    std::array<planner::Vec2, 2> mid;
    for (int d = 0; d < 2; ++d) {
      const planner::Pile& a = piles_[q[2 * d]];
      const planner::Pile& b = piles_[q[2 * d + 1]];
      mid[d] = 0.5 * (a.ground() + b.ground());
      f.plates[d] = 0.5 * (a.height + b.height);
    }
    f.separation = planner::length(mid[0] - mid[1]);
    f.dz = f.plates[0] - f.plates[1];
    return f;
  };
  const Footing a = of(at.step);
  if (steps() == 0) return a;
  const Footing b = of(at.step + 1);
  // A step moves the footing over the step; a jump over its flights (the feet are on the
  // plates they left until they take off, and on the new ones once they land).
  double s = smooth5(at.u);
  const Transition& tr = transitions_[at.step];
  if (tr.kind != planner::MoveKind::kStep) {
    double phase = 0.0;
    int flying = 0;
    for (int d = 0; d < 2; ++d)
      if (tr.flight[d] >= 0) phase += flight_phase(flights_[tr.flight[d]], t), ++flying;
    s = smooth5(phase / flying);
  }
  auto m = [s](double x, double y) { return x + s * (y - x); };
  return {m(a.separation, b.separation),
          m(a.dz, b.dz),
          {m(a.plates[0], b.plates[0]), m(a.plates[1], b.plates[1])}};
}

DancerPoses Performance::pose_at(double t) const {
  return evaluate(t, true);
}

void Performance::hold_keys() {
  held_.assign(configurations_.size(), {});
  for (std::size_t i = 0; i < configurations_.size(); ++i)
    hold_key(i);
}

void Performance::hold_key(std::size_t i) {
  // At a configuration's own time only its key counts (u = 0 of the move leaving it, u = 1 of
  // the last), so the others' held pelvises do not enter.
  evaluate(i < steps() ? transitions_[i].t_begin : step_begin(steps()), true, &held_[i]);
}

DancerPoses Performance::evaluate(double t, bool with_tail, std::array<Vec3, 2>* held) const {
  t = std::clamp(t, 0.0, duration());
  if (high_stand_ && t > step_begin(steps())) return evaluate_high_stand(t);
  DancerPoses out;
  const Located at = locate(t);
  for (int leg = 0; leg < 4; ++leg)
    out.feet[leg] = foot_at(leg, t);
  const double beats = t / rhythm_.seconds_per_beat();
  auto drops = [&](int first_leg) {
    std::array<double, 2> d{};
    for (int side = 0; side < 2; ++side)
      if (const int w = out.feet[first_leg + side].swing; w >= 0) d[side] = swings_[w].drop;
    return d;
  };

  // Head dancer: trunk, feet on their targets, hands on the lion head's handles.
  const Skeleton& hs = skeletons_[kHeadDancer];
  KeyPosture hk = blended(kHeadDancer, at, t, held != nullptr);
  Targets ht;
  for (int side = 0; side < 2; ++side) {
    ht.sole[side] = out.feet[side].sole;
    ht.foot_yaw[side] = out.feet[side].yaw;
    ht.relax[side] = out.feet[side].relax;
  }
  const Footing where = footing(at, t);
  // Its hips where the grip model has them: sat back towards the tail dancer as far as the
  // separation needs, inside its band (but in the air).
  hk.pelvis -= grip_.sit_back(where.separation, where.dz) * heading(hk.yaw);
  {
    const double z = hk.pelvis.z;
    keep_hips_in_band(hk, where.plates[0], planner::hip_low(troupe_, kHeadDancer),
                      planner::hip_high(troupe_, kHeadDancer));
    // A stance's band: not while a foot swings (its plate is neither left nor reached yet).
    const double stepping = std::max(out.feet[0].relax, out.feet[1].relax);
    hk.pelvis.z = z + (1.0 - airborne(kHeadDancer, at, t)) * (1.0 - stepping) * (hk.pelvis.z - z);
  }
  if (held)
    (*held)[kHeadDancer] = hk.pelvis + grip_.sit_back(where.separation, where.dz) * heading(hk.yaw);
  constrain_pelvis(hs, hk, ht.sole, ht.foot_yaw, ht.relax, drops(0));
  guard_hips(hs, hk, ht.sole, ht.foot_yaw);
  const Transform prop = lion_head(hs, hk, beats, rhythm_.exaggeration);
  head_arm_targets(hs, hk, prop, ht);
  std::array<double, 2> heel{};
  out.unreached_by[0] = pose_dancer(hs, hk, ht, out.pose[0], out.world[0], heel);
  out.heel_raise[0] = heel[0];
  out.heel_raise[1] = heel[1];
  if (!with_tail) return out;

  // Tail dancer: trunk, feet, hands on the head dancer's waist.
  const Skeleton& ts = skeletons_[kTailDancer];
  KeyPosture tk = blended(kTailDancer, at, t, held != nullptr);
  Targets tt;
  for (int side = 0; side < 2; ++side) {
    tt.sole[side] = out.feet[2 + side].sole;
    tt.foot_yaw[side] = out.feet[2 + side].yaw;
    tt.relax[side] = out.feet[2 + side].relax;
  }
  const PelvisBounds legs = constrain_pelvis(ts, tk, tt.sole, tt.foot_yaw, tt.relax, drops(2));
  const auto grips = grip_points(hs, ts, out.world[0][kPelvis]);
  {
    const double z = tk.pelvis.z;
    hips_to_the_belt(ts, tk, grips, where.plates[1], planner::hip_low(troupe_, kTailDancer),
                     planner::hip_high(troupe_, kTailDancer), legs,
                     hip_room(ts, tk, tt.sole, tt.foot_yaw));
    tk.pelvis.z = z + (1.0 - airborne(kTailDancer, at, t)) * (tk.pelvis.z - z);
  }
  if (held) (*held)[kTailDancer] = tk.pelvis;
  // The hips' room again where the pelvis has moved to the belt.
  fit_tail_trunk(ts, tk, grips, hip_room(ts, tk, tt.sole, tt.foot_yaw));
  guard_hips(ts, tk, tt.sole, tt.foot_yaw);
  tail_arm_targets(ts, tk, grips, body_capsules(hs, out.world[0]), tt, out.grip_gap);
  out.unreached_by[1] = pose_dancer(ts, tk, tt, out.pose[1], out.world[1], heel);
  out.heel_raise[2] = heel[0];
  out.heel_raise[3] = heel[1];
  out.unreached = out.unreached_by[0] + out.unreached_by[1];

  out.anchors = costume_anchors(ts, out.world, prop, grips);
  return out;
}

}  // namespace liondance::anim
