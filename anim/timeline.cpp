// The timeline of a performance: which move each transition is, when it runs (from the rhythm,
// a jump as long as its flight needs), where each foot stands and when (plants), and the stance
// action graph's edges (docs/anim.md, "Rhythm", "Moves", "Actions").

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "anim/performance.h"
#include "anim/posture.h"

namespace liondance::anim {

using namespace posture;

namespace {

constexpr double kTurnOut = 15.0 * kDegree;  // toes turned out, each foot
// Both feet on one plate stand side by side, their toes parallel, each turning by up to
// kSharedTurn without crossing the line between them, this much clear of it (x H / 1.75).
constexpr double kSharedTurn = 5.0 * kDegree;
constexpr double kSharedGap = 0.004;
// A planted foot pivots on its ball where the lion turns further than this from the heading the
// foot was set for.
constexpr double kPivotComfort = 20.0 * kDegree;
constexpr double kPlateMargin = 0.002;  // a pivoting sole's corners stay this far inside the rim
// A jump: the hips above the ankles at take-off and at landing (x leg length), the lowest the
// crouch before and the absorption after take each dancer (the head dancer inside its band, the
// tail dancer about as deep, keeping its hands at the belt), and how far the feet are drawn up
// mid-flight.
constexpr double kTakeOffExtension = 0.86;
constexpr double kLandingExtension = 0.88;
constexpr std::array<double, 2> kJumpCrouch{0.81, 0.78};
constexpr double kTuck = 0.22;
constexpr double kTakeOffRise = 0.10;  // the pelvis above its stance's key as it leaves and lands
constexpr double kPhaseReach = 0.25;   // the push's and absorption's most across (x H / 1.75)
constexpr double kLandingBack = 0.10;  // the pelvis lands behind the feet (x H / 1.75) ...
// ... and its momentum carries it forward over them as it absorbs.
constexpr double kFlightLift = 0.04;  // feet over other plates by the clearance and this

double turn_out(int leg) {
  return leg % 2 == 0 ? kTurnOut : -kTurnOut;
}

}  // namespace

void Performance::validate_input() const {
  validate(rhythm_);
  if (configurations_.empty()) throw std::invalid_argument("performance: no configurations");
  for (std::size_t i = 0; i < configurations_.size(); ++i) {
    const planner::Configuration& q = configurations_[i];
    for (int leg = 0; leg < planner::kLegCount; ++leg)
      if (q[leg] >= piles_.size())
        throw std::invalid_argument("performance: configuration " + std::to_string(i) +
                                    " names pile " + std::to_string(q[leg]) + " of " +
                                    std::to_string(piles_.size()));
    for (int a : {0, 1})
      for (int b : {2, 3})
        if (q[a] == q[b])
          throw std::invalid_argument("performance: configuration " + std::to_string(i) +
                                      " puts feet of both dancers on pile " + std::to_string(q[a]));
    if (i == 0) continue;
    if (!planner::transition_kind(configurations_[i - 1], q)) {
      int moved = 0;
      for (int leg = 0; leg < planner::kLegCount; ++leg)
        moved += q[leg] != configurations_[i - 1][leg];
      throw std::invalid_argument(
          "performance: transition " + std::to_string(i - 1) + " moves " + std::to_string(moved) +
          " legs (a move is one leg, both legs of one dancer, or all four)");
    }
  }
}

double Performance::step_begin(std::size_t step) const {
  if (transitions_.empty()) return rhythm_.lead_in_seconds();
  return step < transitions_.size() ? transitions_[step].t_begin : transitions_.back().t_end;
}

double Performance::duration() const {
  return step_begin(steps()) + high_stand_seconds_ + rhythm_.hold_seconds();
}

int Performance::frame_count(double fps) const {
  return anim::frame_count(duration(), fps);
}

CheckSpan Performance::check_span() const {
  // Whole beats left out: of the lead-in before its last kHeldBeatsChecked (and up to one more),
  // of the hold after its first.
  auto left_out = [](double beats) {
    return beats > kHeldBeatsChecked ? std::floor(beats - kHeldBeatsChecked) : 0.0;
  };
  const double beat = rhythm_.seconds_per_beat();
  const double before = left_out(rhythm_.lead_in_beats) * beat;
  const double after = left_out(rhythm_.hold_beats) * beat;
  return {before, duration() - (before + after)};
}

double Performance::check_rate(double rate) const {
  const double beat = rhythm_.seconds_per_beat(), checked = 60.0 / kCheckedBpm;
  return beat > checked ? rate * (checked / beat) : rate;
}

// Plants: where each foot stands (the times come with the timing) -------------------------
void Performance::build_plants() {
  const std::size_t n = configurations_.size();
  // The lion's heading per configuration: from the tail dancer's feet to the head dancer's.
  facing_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = configurations_[i];
    auto at = [&](int leg) { return piles_[q[leg]].ground(); };
    const planner::Vec2 d = 0.5 * (at(0) + at(1)) - 0.5 * (at(2) + at(3));
    const double yaw = det_atan2(d.y, d.x);
    facing_[i] = i == 0 ? yaw : wrap_near(yaw, facing_[i - 1]);
  }
  plant_of_.assign(n, {});
  plants_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) plant_of_[i] = plant_of_[i - 1];
    for (int leg = 0; leg < 4; ++leg) {
      if (i > 0 && configurations_[i][leg] == configurations_[i - 1][leg]) continue;
      const planner::Pile& p = piles_[configurations_[i][leg]];
      Plant plant;
      plant.leg = leg;
      plant.pile = configurations_[i][leg];
      plant.place = {p.x, p.y, p.height};
      plant.t_land = -kInf;
      plant.t_lift = kInf;
      plant.first = i;
      plants_.push_back(std::move(plant));
      plant_of_[i][leg] = int(plants_.size() - 1);
    }
  }
  // A planted foot points along the lion's mean heading over the configurations it stands in
  // (the whole plan is known), so a turning lion twists hips and ankles least. Feet sharing a
  // plate stand side by side across the dancer's heading where they share it, toes parallel.
  std::vector<double> sum(plants_.size(), 0.0), shared_sum(plants_.size(), 0.0);
  std::vector<int> count(plants_.size(), 0), shared_count(plants_.size(), 0);
  for (std::size_t i = 0; i < n; ++i)
    for (int leg = 0; leg < 4; ++leg) {
      const int p = plant_of_[i][leg];
      plants_[p].yaws.push_back(0.0);
      if (configurations_[i][leg] == configurations_[i][leg ^ 1]) {
        shared_sum[p] += facing_[i];
        ++shared_count[p];
      } else {
        sum[p] += facing_[i];
        ++count[p];
      }
    }
  for (std::size_t k = 0; k < plants_.size(); ++k) {
    Plant& p = plants_[k];
    p.shared = shared_count[k] > 0;
    if (p.shared) {
      p.shared_yaw = shared_sum[k] / shared_count[k];
      const Skeleton& s = skeletons_[dancer_of_leg(p.leg)];
      const double offset = 0.5 * s.foot_width() + 0.5 * s.foot_length() * det_sin(kSharedTurn) +
                            kSharedGap * s.scale();
      const Vec3 left{-det_sin(p.shared_yaw), det_cos(p.shared_yaw), 0.0};
      p.place += (p.leg % 2 == 0 ? offset : -offset) * left;
    }
    p.heading = count[k] > 0 ? sum[k] / count[k] : p.shared_yaw;
    p.yaw = p.heading + turn_out(p.leg);
    settle_plant(p);
  }
}

// A plant's heading in each configuration it stands in: its own where the feet stand on two
// plates, turning with the lion only beyond kPivotComfort from the heading it was chosen for;
// toes parallel to its partner's where they share the plate. Its lock is where the sole's
// centre stands on its place at the middle of those headings.
void Performance::settle_plant(Plant& p) const {
  double lo = kInf, hi = -kInf;
  for (std::size_t k = 0; k < p.yaws.size(); ++k) {
    const std::size_t i = p.first + k;
    double yaw = p.shared_yaw;
    if (configurations_[i][p.leg] != configurations_[i][p.leg ^ 1]) {
      const double turn = facing_[i] - p.heading;
      yaw = p.yaw + (turn > kPivotComfort    ? turn - kPivotComfort
                     : turn < -kPivotComfort ? turn + kPivotComfort
                                             : 0.0);
    }
    if (k > 0) yaw = wrap_near(yaw, p.yaws[k - 1]);
    p.yaws[k] = yaw;
    lo = std::min(lo, yaw);
    hi = std::max(hi, yaw);
  }
  p.lock_yaw = p.shared ? p.shared_yaw : lo == hi ? lo : 0.5 * (lo + hi);
  const Skeleton& s = skeletons_[dancer_of_leg(p.leg)];
  const double half = 0.5 * s.foot_length();
  p.toe = p.place + half * heading(p.lock_yaw);
  // Pivoting about the toe swings the heel round: the headings keep every sole corner on the
  // plate, closer to the lock's heading where they would not (a bisection on their share).
  const planner::Pile& pile = piles_[p.pile];
  auto on_plate = [&](double share) {
    for (double raw : p.yaws) {
      const double yaw = p.lock_yaw + share * (raw - p.lock_yaw);
      const Vec3 f = heading(yaw), l{-f.y, f.x, 0.0};
      const Vec3 c = p.toe - half * f;
      for (double a : {-1.0, 1.0})
        for (double b : {-1.0, 1.0}) {
          const Vec3 q = c + (a * half) * f + (b * 0.5 * s.foot_width()) * l;
          if (std::hypot(q.x - pile.x, q.y - pile.y) > pile.radius - kPlateMargin) return false;
        }
    }
    return true;
  };
  if (lo != hi && !on_plate(1.0)) {
    double fits = 0.0, fails = 1.0;
    for (int round = 0; round < 30; ++round) {
      const double mid = 0.5 * (fits + fails);
      (on_plate(mid) ? fits : fails) = mid;
    }
    for (double& yaw : p.yaws)
      yaw = p.lock_yaw + fits * (yaw - p.lock_yaw);
  }
  p.sole = plant_sole(p, p.yaws.front());
}

Vec3 Performance::plant_sole(const Plant& p, double yaw) const {
  if (yaw == p.lock_yaw) return p.place;
  return p.toe - (0.5 * skeletons_[dancer_of_leg(p.leg)].foot_length()) * heading(yaw);
}

double Performance::stand_yaw(std::size_t i, int leg) const {
  const Plant& p = plants_[plant_of_[i][leg]];
  return p.yaws[i - p.first];
}

Vec3 Performance::stand_sole(std::size_t i, int leg) const {
  const Plant& p = plants_[plant_of_[i][leg]];
  return plant_sole(p, p.yaws[i - p.first]);
}

// Jumps: where the dancer leaves and lands, and its pelvis over the feet then --------------
FlightPath Performance::flight_path(std::size_t i, int d) const {
  const Skeleton& s = skeletons_[d];
  FlightPath path;
  for (int side = 0; side < 2; ++side) {
    path.sole_from[side] = stand_sole(i, 2 * d + side);
    path.sole_to[side] = stand_sole(i + 1, 2 * d + side);
  }
  const Vec3 from_mid = 0.5 * (path.sole_from[0] + path.sole_from[1]);
  const Vec3 to_mid = 0.5 * (path.sole_to[0] + path.sole_to[1]);
  const Vec3 along = normalize(flat(to_mid - from_mid), heading(facing_[i + 1]));
  const double low_from = std::min(path.sole_from[0].z, path.sole_from[1].z);
  const double low_to = std::min(path.sole_to[0].z, path.sole_to[1].z);
  path.pelvis_off = flat(from_mid);
  path.pelvis_off.z = low_from + s.ankle_height() + kTakeOffExtension * s.leg();
  path.pelvis_land = flat(to_mid) - (kLandingBack * s.scale()) * along;
  path.pelvis_land.z = low_to + s.ankle_height() + kLandingExtension * s.leg();
  path.tuck = kTuck * s.leg();
  path.rise = kTakeOffRise * s.scale();
  path.phase_reach = kPhaseReach * s.scale();
  path.half_sole = 0.5 * std::hypot(s.foot_length(), s.foot_width());
  path.clearance = kClearance + kFlightLift;
  return path;
}

// The crouch and the absorbed pelvis: reached from and left at rest, covering the push's and the
// absorption's depth at half the flight's speed (over the feet; flight_pelvis adds the keys'
// lean).
void Performance::shape_flight(Flight& f) const {
  // The push gains the launch speed from rest: the pelvis travels half the push's time at it.
  // The tail dancer in the lion's jump sinks straight down instead, its hips staying over its
  // feet where the grip model has them (planner/troupe.h), and gains its speed as it rises.
  Vec3 v = f.launch_velocity();
  if (f.dancer == kTailDancer && transitions_[f.step].kind == planner::MoveKind::kLionJump)
    v = {0.0, 0.0, v.z};
  f.pelvis_crouch = f.path.pelvis_off - (0.5 * (f.t_off - f.t_crouch)) * v;
  f.pelvis_absorbed = f.path.pelvis_land + (0.5 * (f.t_absorbed - f.t_land)) * f.landing_velocity();
}

// Timing: steps take the rhythm's step, jumps what their flights need ------------------------
void Performance::build_timing() {
  const std::size_t n = configurations_.size();
  transitions_.assign(n - 1, {});
  flights_.clear();
  const double T = rhythm_.step_seconds(), beat = rhythm_.seconds_per_beat();
  double steps_before = 0.0, jump_beats = 0.0;  // whole step counts keep a walk's times exact
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Transition& tr = transitions_[i];
    tr.kind = *planner::transition_kind(configurations_[i], configurations_[i + 1]);
    tr.t_begin = rhythm_.lead_in_seconds() + steps_before * T + jump_beats * beat;
    if (tr.kind == planner::MoveKind::kStep) {
      while (configurations_[i + 1][tr.leg] == configurations_[i][tr.leg])
        ++tr.leg;
      tr.dancer = dancer_of_leg(tr.leg);
      tr.t_end = tr.t_begin + T;
      steps_before += 1.0;
      continue;
    }
    tr.dancer = configurations_[i + 1][0] != configurations_[i][0] ? kHeadDancer : kTailDancer;
    tr.leg = 2 * tr.dancer;
    // Each jumping dancer's flight: its path from the plants, its airtime and phases.
    std::array<FlightTiming, 2> timing{};
    for (int d = 0; d < 2; ++d) {
      if (configurations_[i + 1][2 * d] == configurations_[i][2 * d]) continue;
      Flight f;
      f.step = int(i);
      f.dancer = d;
      for (int side = 0; side < 2; ++side) {
        f.from[side] = configurations_[i][2 * d + side];
        f.to[side] = configurations_[i + 1][2 * d + side];
      }
      f.path = flight_path(i, d);
      timing[d].airtime = flight_airtime(f.path, piles_, f.from, f.to, &f.corridor);
      tr.flight[d] = int(flights_.size());
      flights_.push_back(std::move(f));
    }
    // In the lion's jump both dancers fly as long, the tail dancer a fixed share of the flight
    // behind: the stances between are those the planner checks the flight at.
    if (tr.kind == planner::MoveKind::kLionJump)
      timing[0].airtime = timing[1].airtime = std::max(timing[0].airtime, timing[1].airtime);
    for (int d = 0; d < 2; ++d) {
      if (tr.flight[d] < 0) continue;
      const double leg = skeletons_[d].leg();
      timing[d] = flight_timing(flights_[tr.flight[d]].path, timing[d].airtime,
                                (kTakeOffExtension - kJumpCrouch[d]) * leg,
                                (kLandingExtension - kJumpCrouch[d]) * leg);
    }
    // Take-off times from the transition's start: the head dancer leads the lion's jump, the
    // tail dancer leaving lion_jump_lag of the head dancer's flight after it.
    std::array<double, 2> off{};
    double needed = 0.0;
    if (tr.kind == planner::MoveKind::kLionJump) {
      off[0] = timing[0].crouch + timing[0].push;
      off[1] = off[0] + rhythm_.lion_jump_lag * timing[0].airtime;
      const double short_by = timing[1].crouch + timing[1].push - off[1];
      if (short_by > 0.0) off[0] += short_by, off[1] += short_by;
    } else {
      off[tr.dancer] = timing[tr.dancer].crouch + timing[tr.dancer].push;
    }
    for (int d = 0; d < 2; ++d)
      if (tr.flight[d] >= 0)
        needed =
            std::max(needed, off[d] + timing[d].airtime + timing[d].absorb + timing[d].recover);
    // Whole beats, at least a step's: the spare time lengthens the crouch and the recovery.
    const double beats = std::max(rhythm_.beats_per_step, std::ceil(needed / beat - 1e-9));
    const double length = beats * beat, spare = 0.5 * std::max(length - needed, 0.0);
    tr.t_end = tr.t_begin + length;
    jump_beats += beats;
    for (int d = 0; d < 2; ++d) {
      if (tr.flight[d] < 0) continue;
      Flight& f = flights_[tr.flight[d]];
      f.t_begin = tr.t_begin;
      f.t_off = tr.t_begin + off[d] + spare;
      f.t_crouch = f.t_off - timing[d].push;
      f.t_land = f.t_off + timing[d].airtime;
      f.t_absorbed = f.t_land + timing[d].absorb;
      f.t_end = tr.t_end;
      shape_flight(f);
    }
  }
  if (!std::isfinite(duration()))
    throw std::invalid_argument("performance: " + std::to_string(steps()) +
                                " steps would last longer than can be timed");
  // When each foot lands and lifts.
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Transition& tr = transitions_[i];
    for (int leg = 0; leg < 4; ++leg) {
      if (configurations_[i + 1][leg] == configurations_[i][leg]) continue;
      double lift = 0.0, land = 0.0;
      if (tr.kind == planner::MoveKind::kStep) {
        lift = tr.t_begin + rhythm_.anticipation * T;
        land = tr.t_begin + (1.0 - rhythm_.settle) * T;
      } else {
        const Flight& f = flights_[tr.flight[dancer_of_leg(leg)]];
        lift = f.t_off;
        land = f.t_land;
      }
      plants_[plant_of_[i][leg]].t_lift = lift;
      plants_[plant_of_[i + 1][leg]].t_land = land;
    }
  }
}

// Actions: one edge of the stance action graph per stepping or jumping dancer and move.
void Performance::build_actions() {
  actions_.clear();
  for (std::size_t i = 0; i < transitions_.size(); ++i) {
    const Transition& tr = transitions_[i];
    for (int d = 0; d < 2; ++d) {
      if (tr.kind == planner::MoveKind::kStep && d != tr.dancer) continue;
      if (tr.kind != planner::MoveKind::kStep && tr.flight[d] < 0) continue;
      double lift = 0.0, land = 0.0;
      if (tr.kind == planner::MoveKind::kStep) {
        lift = swings_[tr.swing].t_lift;
        land = swings_[tr.swing].t_land;
      } else {
        lift = flights_[tr.flight[d]].t_off;
        land = flights_[tr.flight[d]].t_land;
      }
      actions_.push_back({int(i), d, tr.kind == planner::MoveKind::kStep ? tr.leg : 2 * d,
                          keys_[i][d].stance, keys_[i + 1][d].stance, tr.t_begin, lift, land,
                          tr.t_end, tr.kind});
    }
  }
}

Performance::Located Performance::locate(double t) const {
  if (steps() == 0) return {0, 0.0};
  if (!(t > transitions_.front().t_begin)) return {0, 0.0};
  if (t >= transitions_.back().t_end) return {steps() - 1, 1.0};
  // The last transition beginning at or before t.
  const auto it =
      std::upper_bound(transitions_.begin(), transitions_.end(), t,
                       [](double time, const Transition& tr) { return time < tr.t_begin; });
  const std::size_t i = std::size_t(it - transitions_.begin()) - 1;
  const Transition& tr = transitions_[i];
  return {i, clamp01((t - tr.t_begin) / (tr.t_end - tr.t_begin))};
}

}  // namespace liondance::anim
