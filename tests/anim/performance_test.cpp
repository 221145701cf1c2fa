// The motion: determinism, continuity, feet on their plates, swings over the piles, posture
// rules, anchors, rhythm.

#include "anim/performance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "anim/quality.h"
#include "planner/troupe.h"
#include "tests/anim/anim_cases.h"

namespace liondance::anim {
namespace {

using planner::Configuration;
using planner::Pile;
using planner::Piles;

bool bit_identical(const DancerPoses& a, const DancerPoses& b) {
  return std::memcmp(&a.pose, &b.pose, sizeof a.pose) == 0 &&
         std::memcmp(&a.world, &b.world, sizeof a.world) == 0 &&
         std::memcmp(&a.anchors.lion_head, &b.anchors.lion_head, sizeof a.anchors.lion_head) == 0;
}

const Performance& competition() {
  static const Performance perf = [] {
    const auto c = testing::plan_case(planner::LayoutKind::kCompetition, 1);
    return Performance(c.layout.piles, c.plan.configurations);
  }();
  return perf;
}

// Four plates for a lion standing still: head dancer's feet at x = 1.1, tail's at x = 0.
Piles stance_piles(double spread, double height = 1.0) {
  return {{1.1, 0.5 * spread, height},
          {1.1, -0.5 * spread, height},
          {0.0, 0.25, height},
          {0.0, -0.25, height}};
}

TEST(Performance, PoseAtIsDeterministicAndOrderIndependent) {
  const Performance& perf = competition();
  const int frames = perf.frame_count(24.0);
  ASSERT_GT(frames, 100);
  std::vector<DancerPoses> forward;
  for (int f = 0; f < frames; ++f)
    forward.push_back(perf.pose_at(f / 24.0));
  // Backwards, and in a scrambled order: bit-identical.
  for (int f = frames - 1; f >= 0; --f)
    ASSERT_TRUE(bit_identical(perf.pose_at(f / 24.0), forward[f])) << "frame " << f;
  for (int k = 0; k < frames; ++k) {
    const int f = int((std::int64_t(k) * 7919) % frames);
    ASSERT_TRUE(bit_identical(perf.pose_at(f / 24.0), forward[f])) << "frame " << f;
  }
  // A second performance built from the same inputs gives the same frames.
  const auto c = testing::plan_case(planner::LayoutKind::kCompetition, 1);
  const Performance again(c.layout.piles, c.plan.configurations);
  for (int f = 0; f < frames; f += 17)
    ASSERT_TRUE(bit_identical(again.pose_at(f / 24.0), forward[f])) << "frame " << f;
}

// Velocities from the left and the right agree at every key posture, lift-off and landing.
TEST(Performance, MotionIsC1AcrossKeyBoundaries) {
  const Performance& perf = competition();
  std::vector<double> times;
  for (std::size_t i = 0; i <= perf.steps(); ++i)
    times.push_back(perf.step_begin(i));
  for (const Swing& w : perf.swings()) {
    times.push_back(w.t_lift);
    times.push_back(w.t_land);
  }
  const double h = 1e-5;
  double worst_jump = 0.0, worst_gap = 0.0;
  for (double t : times) {
    const DancerPoses a = perf.pose_at(t - h), b = perf.pose_at(t), c = perf.pose_at(t + h);
    for (int d = 0; d < 2; ++d)
      for (int j = 0; j < kJointCount; ++j) {
        const Vec3 pa = a.world[d][j].translation, pb = b.world[d][j].translation,
                   pc = c.world[d][j].translation;
        const Vec3 left = (1.0 / h) * (pb - pa), right = (1.0 / h) * (pc - pb);
        worst_jump = std::max(worst_jump, length(right - left));
        worst_gap = std::max(worst_gap, std::max(length(pb - pa), length(pc - pb)));
      }
  }
  // A velocity kink of v m/s would show as a jump of about v; C1 motion gives O(h).
  EXPECT_LT(worst_jump, 2e-2);
  EXPECT_LT(worst_gap, 1e-3);
}

// Planted feet: locked exactly on their lock (the toe edge), the sole over the plate centre,
// every sole corner on the plate.
TEST(Performance, PlantedFeetStayOnTheirPlates) {
  const Performance& perf = competition();
  const double end = perf.duration();
  int checked = 0;
  for (const Plant& plant : perf.plants()) {
    const planner::Pile& pile = perf.piles()[plant.pile];
    EXPECT_DOUBLE_EQ(plant.sole.z, pile.height);
    EXPECT_DOUBLE_EQ(plant.place.z, pile.height);
    if (plant.shared) {
      // Beside its partner, across the dancer's heading, by half a foot width and a little.
      const double w = perf.skeleton(dancer_of_leg(plant.leg)).foot_width();
      const double off = std::hypot(plant.place.x - pile.x, plant.place.y - pile.y);
      EXPECT_GT(off, 0.5 * w);
      EXPECT_LT(off, 0.5 * w + 0.02);
      const double side = -std::sin(plant.shared_yaw) * (plant.place.x - pile.x) +
                          std::cos(plant.shared_yaw) * (plant.place.y - pile.y);
      EXPECT_NEAR(side, plant.leg % 2 == 0 ? off : -off, 1e-9) << "the left foot on the left";
    } else {
      EXPECT_DOUBLE_EQ(plant.place.x, pile.x);
      EXPECT_DOUBLE_EQ(plant.place.y, pile.y);
    }
    const double t0 = std::max(plant.t_land, 0.0) + 1e-9, t1 = std::min(plant.t_lift, end) - 1e-9;
    for (double t = t0; t <= t1; t += (t1 - t0) / 8.0 + 1e-9) {
      const DancerPoses p = perf.pose_at(t);
      const FootState& f = p.feet[plant.leg];
      ASSERT_TRUE(f.planted);
      const int d = dancer_of_leg(plant.leg);
      const Skeleton& s = perf.skeleton(d);
      const Transform ankle = p.world[d][plant.leg % 2 == 0 ? kLAnkle : kRAnkle];
      // The lock stays where the plant put it; the sole is where the foot's heading (pivoting
      // on the lock) puts it.
      EXPECT_LT(distance(ankle.apply(toe_offset(s)), plant.toe), 1e-9);
      EXPECT_LT(
          distance(f.sole + (0.5 * s.foot_length()) * Vec3{det_cos(f.yaw), det_sin(f.yaw), 0.0},
                   plant.toe),
          1e-9);
      if (p.heel_raise[plant.leg] == 0.0) {
        EXPECT_LT(distance(ankle.apply(s.sole_centre_offset()), f.sole), 1e-9);
      }
      for (const Vec3& q : sole_points(s, ankle, 2, 2))
        EXPECT_LE(std::hypot(q.x - pile.x, q.y - pile.y), pile.radius);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// A tall pile between two plates: the swing goes over it with the documented clearance.
TEST(Performance, SwingClearsEveryPile) {
  Piles piles = stance_piles(0.5);
  piles.push_back({2.1, 0.25, 1.0});  // 4: where the head-left foot goes
  piles.push_back({1.6, 0.25, 1.3});  // 5: a taller pile on the way
  const std::vector<Configuration> plan{{{0, 1, 2, 3}}, {{4, 1, 2, 3}}};
  const Performance perf(piles, plan);
  ASSERT_EQ(perf.swings().size(), 1u);
  const Swing& w = perf.swings()[0];
  ASSERT_EQ(w.corridor.size(), 1u);
  EXPECT_EQ(w.corridor[0], 5u);
  EXPECT_GE(w.apex, 1.3 + Performance::kClearance);
  const QualityReport r = measure_quality(perf);
  EXPECT_GE(r.min_swing_clearance_m, Performance::kClearance - 1e-9);
  EXPECT_LT(r.min_swing_clearance_m, 1.0) << "the swing did pass over the tall pile";
  EXPECT_LE(r.penetration_mm, 1e-6);
  // And the foot lands on its plate.
  const DancerPoses end = perf.pose_at(perf.duration());
  EXPECT_TRUE(end.feet[0].planted);
  EXPECT_EQ(perf.plants()[end.feet[0].plant].pile, 4u);
}

// The free foot is kept 0.4 leg lengths under its hip on a level step and 0.5 on a step down,
// where the foot stays high while the pelvis sinks (docs/anim.md, "Pelvis constraint"), and
// the pelvis constraint holds that bound through the swing.
// The tail dancer's pelvis leaning 0.2 m across its right foot (turned out 20 degrees more,
// on the lower plate) would roll that ankle 37.2 degrees, past its 35-degree inversion: the
// roll guard swivels the knee until the roll is back in range, the twists inside theirs.
TEST(Performance, AKneeSwivelsToKeepAPlantedAnkleInItsRollRange) {
  const Piles piles{{1.1, 0.25, 1.0}, {1.1, -0.25, 1.0}, {0.0, 0.3, 1.2}, {0.0, -0.3, 1.0}};
  const std::vector<Configuration> one{{{0, 1, 2, 3}}};
  const Performance rule(piles, one);
  PerformanceSearch leaning = rule.search();
  leaning.keys[0][kTailDancer].pelvis += Vec3{0.0, 0.2, -0.1};
  leaning.plant_yaws[3] += 20.0 * kDegree;
  const Performance leant(piles, one, Rhythm{}, leaning);
  const DancerPoses p = leant.pose_at(0.0);
  const double roll = euler_yxz(p.pose[kTailDancer].rotation[kRAnkle]).y;
  EXPECT_GT(roll, 30.0 * kDegree);  // the lean still rolls it, within the range
  EXPECT_LE(roll, joint_limits(kRAnkle).range[1].max);
  EXPECT_TRUE(check_limits(p.pose[kTailDancer]).empty());
  EXPECT_EQ(p.unreached_by[kTailDancer], 0);
}

TEST(Performance, ASwingingFootStaysFurtherUnderTheHipOnAStepDown) {
  auto step_to = [](double height) {
    Piles piles = stance_piles(0.5);
    piles.push_back({1.8, 0.25, height});  // 4: where the head-left foot goes
    // The tail dancer near enough that the head dancer need not sit back for the grip.
    piles[2].x = piles[3].x = 0.3;
    return Performance(piles, {{{0, 1, 2, 3}}, {{4, 1, 2, 3}}});
  };
  const Performance level = step_to(1.0), down = step_to(0.7);
  ASSERT_EQ(level.swings().size(), 1u);
  ASSERT_EQ(down.swings().size(), 1u);
  EXPECT_DOUBLE_EQ(level.swings()[0].drop, 0.4);
  EXPECT_DOUBLE_EQ(down.swings()[0].drop, 0.5);
  for (const Performance* perf : {&level, &down}) {
    const Swing& w = perf->swings()[0];
    const double leg = perf->skeleton(kHeadDancer).leg();
    int swinging = 0;
    for (double t = w.t_lift; t <= w.t_land; t += 1.0 / 96.0) {
      const DancerPoses p = perf->pose_at(t);
      if (p.feet[0].planted) continue;
      ++swinging;
      const double under =
          p.world[kHeadDancer][kLHip].translation.z - p.world[kHeadDancer][kLAnkle].translation.z;
      EXPECT_GE(under, w.drop * p.feet[0].relax * leg - 1e-3) << "t " << t;
    }
    EXPECT_GT(swinging, 10);
  }
}

// With no pile between, the sole is at the apex only while it is over the higher plate: on a
// step down it is on its way down as soon as it has left its own plate, and on a step up it is
// still rising until it comes over the plate it goes to (docs/anim.md, "Swing").
TEST(Performance, ASteppingFootIsAtTheApexOnlyOverTheHigherPlate) {
  for (const double height : {0.7, 1.3}) {
    Piles piles = stance_piles(0.5);
    piles.push_back({1.8, 0.25, height});  // 4: where the head-left foot goes
    const Performance perf(piles, {{{0, 1, 2, 3}}, {{4, 1, 2, 3}}});
    ASSERT_EQ(perf.swings().size(), 1u);
    const Swing& w = perf.swings()[0];
    ASSERT_TRUE(w.corridor.empty());
    const bool down = height < 1.0;
    const Skeleton& s = perf.skeleton(kHeadDancer);
    const Pile& higher = piles[down ? 0 : 4];
    const double off_plate = higher.radius + 0.5 * std::hypot(s.foot_length(), s.foot_width()) +
                             0.05;  // the sole's disc no longer over the plate's
    int checked = 0;
    double previous = -1.0;
    for (double t = w.t_lift; t <= w.t_land; t += 1.0 / 960.0) {
      const FootState f = perf.foot_at(0, t);
      if (f.planted) continue;
      const bool over = std::hypot(f.sole.x - higher.x, f.sole.y - higher.y) <= off_plate;
      if (!over && previous >= 0.0) {
        ++checked;
        if (down)
          EXPECT_LT(f.sole.z, previous) << "t " << t << ": held up past its own plate";
        else
          EXPECT_GT(f.sole.z, previous) << "t " << t << ": up before the plate it goes to";
      }
      if (down || !over) previous = f.sole.z;
      if (!down && over) break;
    }
    EXPECT_GT(checked, 50) << "height " << height;
    const QualityReport r = measure_quality(perf);
    EXPECT_LE(r.penetration_mm, 1e-6);
    EXPECT_EQ(r.limit_violations, 0);
    EXPECT_EQ(r.ik_failures, 0);
  }
}

// A free foot high over a lower support foot asks for a hip higher than the support leg
// reaches: the pelvis takes a quarter of that conflict sideways, towards the support foot, and
// reach wins the rest, so it keeps near the way between its keys (the whole conflict threw it
// 0.30 m out in the first step and 0.23 m in the second; docs/anim.md, "Pelvis constraint").
TEST(Performance, APelvisDoesNotLurchWhereTheLegsBoundsConflict) {
  struct Case {
    const char* name;
    Piles piles;
    Configuration to;
  };
  const Case cases[] = {
      {"head dancer, sideways down from a high plate to beside a low support foot",
       {{1.1, 0.25, 1.3}, {1.1, -0.45, 0.9}, {0.0, 0.25, 1.0}, {0.0, -0.25, 1.0}, {1.2, -0.2, 1.0}},
       {{4, 1, 2, 3}}},
      {"tail dancer, forwards up from beside a low support foot",
       {{1.1, 0.25, 1.0}, {1.1, -0.25, 1.0}, {0.0, 0.25, 0.9}, {0.0, -0.25, 0.9}, {0.5, -0.3, 1.3}},
       {{0, 1, 2, 4}}},
  };
  for (const Case& c : cases) {
    const Performance perf(c.piles, {{{0, 1, 2, 3}}, c.to});
    ASSERT_EQ(perf.swings().size(), 1u);
    const Swing& w = perf.swings()[0];
    const int d = dancer_of_leg(w.leg);
    const Vec3 a = perf.key(0, d).pelvis, b = perf.key(1, d).pelvis;
    const double ab_x = b.x - a.x, ab_y = b.y - a.y, ab2 = ab_x * ab_x + ab_y * ab_y;
    ASSERT_GT(ab2, 0.0) << c.name;
    double out = 0.0;  // horizontal distance from the segment between the keys' pelvises
    for (double t = w.t_lift; t <= w.t_land; t += 1.0 / 480.0) {
      const Vec3 p = perf.pose_at(t).pose[d].root;
      const double u = std::clamp(((p.x - a.x) * ab_x + (p.y - a.y) * ab_y) / ab2, 0.0, 1.0);
      out = std::max(out, std::hypot(p.x - a.x - u * ab_x, p.y - a.y - u * ab_y));
    }
    EXPECT_LT(out, 0.10) << c.name;
    const QualityReport r = measure_quality(perf);
    EXPECT_EQ(r.limit_violations, 0) << c.name << " worst " << r.worst_limit_dof;
    EXPECT_EQ(r.ik_failures, 0) << c.name;
    EXPECT_LE(r.penetration_mm, 1e-6) << c.name;
    EXPECT_LE(r.max_joint_jerk, QualityReport::kPopJerk) << c.name;
  }
}

TEST(Performance, PelvisIsLowerForWiderFeetAndStancesAreNamed) {
  const std::vector<Configuration> still{{{0, 1, 2, 3}}};
  const Performance narrow(stance_piles(0.5), still), wide(stance_piles(0.9), still);
  const double h_narrow = narrow.key(0, kHeadDancer).pelvis.z - 1.0;
  const double h_wide = wide.key(0, kHeadDancer).pelvis.z - 1.0;
  EXPECT_LT(h_wide, h_narrow - 0.02);
  EXPECT_EQ(wide.key(0, kHeadDancer).stance, Stance::kHorse);

  Piles bow = stance_piles(0.5);
  bow[0].x += 0.5;  // head dancer's left foot forward
  EXPECT_EQ(Performance(bow, still).key(0, kHeadDancer).stance, Stance::kBowLeft);
  Piles high = stance_piles(0.5);
  high[1].height += 0.4;
  EXPECT_EQ(Performance(high, still).key(0, kHeadDancer).stance, Stance::kEmpty);
  EXPECT_EQ(std::string(stance_name(Stance::kBowRight)), "bow-right");
}

TEST(Performance, AnchorsFollowTheDancers) {
  const Performance& perf = competition();
  for (double t : {0.0, 3.3, 7.7}) {
    const DancerPoses p = perf.pose_at(t);
    const Anchors& a = p.anchors;
    const Transform& chest = p.world[0][kChest];
    // The lion head sits in front of and above the head dancer's chest.
    const Vec3 local = inverse(chest).apply(a.lion_head.translation);
    EXPECT_GT(local.x, 0.2);
    EXPECT_GT(local.z, 0.3);
    EXPECT_EQ(a.head_left_shoulder, p.world[0][kLShoulder].translation);
    EXPECT_EQ(a.tail_pelvis, p.world[1][kPelvis]);
    // Grips on the head dancer's waist; the tail dancer's closed hands on them when within
    // reach, the wrists a hand's length short.
    const double hand_length = planner::Proportions::kGripHand * perf.skeleton(1).height;
    for (int side = 0; side < 2; ++side) {
      const Vec3 g = inverse(p.world[0][kPelvis]).apply(a.grip[side]);
      EXPECT_LT(g.x, 0.0) << "behind the waist";
      const Vec3 wrist = p.world[1][side == 0 ? kLHand : kRHand].translation;
      EXPECT_NEAR(distance(wrist, a.grip[side]), hand_length, p.grip_gap + 1e-6);
    }
    // The tail point is behind the tail dancer.
    EXPECT_LT(inverse(a.tail_pelvis).apply(a.tail_point).x, 0.0);
  }
}

TEST(Performance, ShotLengthFollowsThePlanAndRhythm) {
  Rhythm r;
  r.bpm = 120.0;
  r.beats_per_step = 2.0;
  const auto c = testing::plan_case(planner::LayoutKind::kGrid, 1);
  const Performance perf(c.layout.piles, c.plan.configurations, r);
  // A step takes 2 beats (1 s); a jump whole beats, at least 2.
  double beats = 0.0;
  std::size_t jumping = 0;  // actions: one per stepping or jumping dancer
  ASSERT_EQ(perf.transitions().size(), perf.steps());
  for (const Transition& tr : perf.transitions()) {
    const double length = tr.t_end - tr.t_begin;
    if (tr.kind == planner::MoveKind::kStep) {
      EXPECT_DOUBLE_EQ(length, 1.0);
    } else {
      EXPECT_GE(length, 1.0 - 1e-9);
      EXPECT_NEAR(length / 0.5, std::round(length / 0.5), 1e-9);
    }
    beats += length / 0.5;
    jumping += tr.kind == planner::MoveKind::kLionJump ? 2 : 1;
  }
  EXPECT_NEAR(perf.duration(), (2.0 + beats + 2.0) * 0.5, 1e-9);
  EXPECT_EQ(perf.frame_count(24.0), int(std::floor(perf.duration() * 24.0 + 1e-9)) + 1);
  EXPECT_EQ(perf.actions().size(), jumping);
  for (const Action& a : perf.actions()) {
    EXPECT_LT(a.t_begin, a.t_lift);
    EXPECT_LT(a.t_lift, a.t_land);
    EXPECT_LT(a.t_land, a.t_end);
    EXPECT_EQ(a.dancer, dancer_of_leg(a.leg));
  }
  EXPECT_EQ(frame_count(2.0, 24.0), 49);
}

// validate keeps the shot reader's ranges (one table): each field at its bounds passes (a tempo
// or step of 0 excepted), just past them fails, naming the field.
TEST(Rhythm, ValidateKeepsEveryFieldInItsRange) {
  EXPECT_NO_THROW(validate(Rhythm{}));
  for (const RhythmField& f : rhythm_fields()) {
    SCOPED_TRACE(f.name);
    auto with = [&](double v) {
      Rhythm r;
      r.*f.member = v;
      return r;
    };
    EXPECT_NO_THROW(validate(with(f.max)));
    for (double bad : {f.max * 1.001, f.above_min ? f.min : f.min - 0.001,
                       std::numeric_limits<double>::quiet_NaN()}) {
      try {
        validate(with(bad));
        ADD_FAILURE() << "accepted " << bad;
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("rhythm: ") + f.name + " must be in"),
                  std::string::npos)
            << e.what();
      }
    }
    if (!f.above_min) {
      EXPECT_NO_THROW(validate(with(f.min)));
    }
  }
  Rhythm fast;
  fast.bpm = 500.0;
  try {
    validate(fast);
    ADD_FAILURE() << "accepted 500 bpm";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "rhythm: bpm must be in (0, 400], got 500");
  }
}

// A long lead-in or hold is a stance held with the nod on the beat, and a slow tempo the same
// steps done slower: the searches' checks sample them for their moves (check_span, check_rate),
// so their work does not grow with the shot's length. A hold of 10^6 beats never finished.
TEST(Performance, TheSearchesWorkFollowsTheMovesNotTheShotsLength) {
  Piles piles = stance_piles(0.5);
  piles.push_back({1.6, 0.25, 1.1});
  const std::vector<Configuration> plan{{{0, 1, 2, 3}}, {{4, 1, 2, 3}}};
  Rhythm held;
  held.lead_in_beats = held.hold_beats = Performance::kHeldBeatsChecked;
  const Performance brief(piles, plan, held);
  ASSERT_GT(brief.search_poses(), 0u);
  for (double beats : {1e4, 1e6}) {
    SCOPED_TRACE(beats);
    Rhythm longer = held;
    longer.hold_beats = longer.lead_in_beats = beats;
    const Performance perf(piles, plan, longer);
    // Up to a sample more per plant where rounding at t = 6e5 s moves an interval's last one.
    EXPECT_NEAR(double(perf.search_poses()), double(brief.search_poses()), 8.0);
    const CheckSpan span = perf.check_span();
    EXPECT_DOUBLE_EQ(span.begin, (beats - held.lead_in_beats) * held.seconds_per_beat());
    EXPECT_NEAR(span.seconds, brief.duration(), 1e-6);
  }
  // Below 60 bpm a beat takes as many check samples as at 60; above, a second does.
  held.bpm = Performance::kCheckedBpm;
  const Performance sixty(piles, plan, held);
  for (double bpm : {1.0, 0.1, 0.001}) {
    SCOPED_TRACE(bpm);
    Rhythm slow = held;
    slow.bpm = bpm;
    const Performance perf(piles, plan, slow);
    EXPECT_DOUBLE_EQ(perf.check_rate(96.0), 96.0 * bpm / 60.0);
    EXPECT_EQ(perf.search_poses(), sixty.search_poses());
  }
  EXPECT_EQ(sixty.check_rate(96.0), 96.0);
  EXPECT_EQ(brief.check_rate(96.0), 96.0);
  EXPECT_EQ(brief.check_span().begin, 0.0);
  EXPECT_EQ(brief.check_span().seconds, brief.duration());
}

// Frame numbers are ints: a shot too long for them is refused with what to shorten, and a
// tempo too slow for a double to time is refused by validate.
TEST(Rhythm, AShotTooLongToCountOrTimeIsRefused) {
  EXPECT_EQ(frame_count(1e6, 1000.0), 1000000001);
  try {
    frame_count(6e7, 1000.0);
    ADD_FAILURE() << "counted 6e10 frames";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("more frames than the 2147483647 a frame number"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("hold_beats"), std::string::npos) << e.what();
  }
  EXPECT_THROW(frame_count(std::numeric_limits<double>::infinity(), 24.0), std::invalid_argument);
  Rhythm glacial;
  glacial.bpm = 1e-310;
  EXPECT_THROW(validate(glacial), std::invalid_argument);
  glacial.bpm = 1e-303;
  glacial.hold_beats = 1e6;
  EXPECT_THROW(validate(glacial), std::invalid_argument);
}

TEST(Performance, RejectsBadInput) {
  const Piles piles = stance_piles(0.5);
  EXPECT_THROW(Performance(piles, {}), std::invalid_argument);
  EXPECT_THROW(Performance(piles, {{{0, 1, 2, 9}}}), std::invalid_argument);
  // No move: one leg of each dancer, three legs, no leg; and feet of both dancers on one pile.
  Piles more = piles;
  more.push_back({2.0, 0.25, 1.0});
  more.push_back({2.0, -0.25, 1.0});
  more.push_back({2.6, 0.0, 1.0});
  EXPECT_THROW(Performance(more, {{{0, 1, 2, 3}}, {{4, 1, 5, 3}}}), std::invalid_argument);
  EXPECT_THROW(Performance(more, {{{0, 1, 2, 3}}, {{4, 5, 6, 3}}}), std::invalid_argument);
  EXPECT_THROW(Performance(more, {{{0, 1, 2, 3}}, {{0, 1, 2, 3}}}), std::invalid_argument);
  EXPECT_THROW(Performance(more, {{{0, 1, 0, 3}}}), std::invalid_argument);
  // A dancer's jump and the lion's jump are moves.
  EXPECT_NO_THROW(Performance(more, {{{0, 1, 2, 3}}, {{4, 5, 2, 3}}}));
  EXPECT_NO_THROW(Performance(more, {{{0, 1, 2, 3}}, {{4, 5, 0, 1}}}));
}

}  // namespace
}  // namespace liondance::anim

namespace liondance::anim {
namespace {

// A performance rebuilt from another's search() poses every moment bit for bit the same.
TEST(Performance, RebuiltFromItsSearchIsBitwiseTheSame) {
  const auto& c = testing::all_cases()[6];
  const Performance searched(c.layout.piles, c.plan.configurations);
  const Performance rebuilt(c.layout.piles, c.plan.configurations, Rhythm{}, searched.search());
  ASSERT_EQ(rebuilt.duration(), searched.duration());
  for (double t = 0.0; t <= searched.duration(); t += 0.137) {
    const DancerPoses a = searched.pose_at(t), b = rebuilt.pose_at(t);
    for (int d = 0; d < 2; ++d)
      ASSERT_EQ(0, std::memcmp(a.world[d].data(), b.world[d].data(), sizeof(a.world[d])))
          << "t " << t;
  }
  PerformanceSearch wrong = searched.search();
  wrong.keys.pop_back();
  EXPECT_THROW(Performance(c.layout.piles, c.plan.configurations, Rhythm{}, wrong),
               std::invalid_argument);
}

}  // namespace
}  // namespace liondance::anim
