// Rehearsal: plans the animator cannot perform cleanly are replanned round their faulty steps;
// clean plans are left alone, but for the grip rounds (the tail dancer's hands on the waist).

#include "anim/rehearsal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "anim/performance.h"
#include "anim/quality.h"
#include "planner/layout.h"
#include "shot/shot.h"
#include "tests/anim/anim_cases.h"

namespace liondance::anim {
namespace {

struct Rehearsed {
  planner::Layout layout;
  planner::Plan own;  // the planner's plan
  Rehearsal rehearsal;
};

Rehearsed rehearsed(planner::LayoutKind kind, std::uint64_t seed, const planner::Limits& limits,
                    const planner::CostWeights& costs, const RehearsalOptions& options) {
  Rehearsed r;
  r.layout = planner::generate_layout({kind, 0, seed, 0});
  planner::Planner planner(r.layout.piles, limits, costs);
  r.own = planner.plan(r.layout.start, r.layout.goal);
  r.rehearsal = rehearse(planner, r.layout.start, r.layout.goal, {}, {}, options);
  return r;
}

RehearsalOptions without_grip_rounds() {
  RehearsalOptions options;
  options.grip_rounds = 0;
  return options;
}

// With the paper's cost (no connection term); without grip rounds, which would replace most of
// its plans (they use the whole L5 range).
Rehearsed rehearsed(planner::LayoutKind kind, std::uint64_t seed) {
  return rehearsed(kind, seed, planner::Limits{}, testing::paper_costs(), without_grip_rounds());
}

// A shot file's limits and costs, with the grip rounds (what users get).
Rehearsed rehearsed_for_shot(planner::LayoutKind kind, std::uint64_t seed,
                             const RehearsalOptions& options = {}) {
  return rehearsed(kind, seed, shot::shot_limits(), shot::shot_costs(), options);
}

int samples_off_the_waist(const QualityReport& q) {
  return int(std::lround(q.grip_off_fraction * q.samples));
}

// The rehearsal hands over the searches of the plan it keeps (animate and render build the
// performance from them): the rebuilt performance is bitwise the searched one.
void expect_search_rebuilds(const Rehearsed& r) {
  const auto& plan = r.rehearsal.plan.configurations;
  const Performance searched(r.layout.piles, plan);
  const Performance rebuilt(r.layout.piles, plan, {}, r.rehearsal.search);
  for (double t = 0.0; t <= searched.duration(); t += 0.37) {
    const DancerPoses a = searched.pose_at(t), b = rebuilt.pose_at(t);
    EXPECT_EQ(a.pose, b.pose) << "t " << t;
  }
}

TEST(Rehearsal, ACleanPlanIsKept) {
  const Rehearsed r = rehearsed(planner::LayoutKind::kQuincunx, 2);
  ASSERT_EQ(r.own.status, planner::PlanStatus::kFound);
  EXPECT_EQ(r.rehearsal.rounds, 0);
  EXPECT_EQ(r.rehearsal.first_faulty_samples, 0);
  EXPECT_TRUE(r.rehearsal.avoided.empty());
  EXPECT_EQ(r.rehearsal.plan.configurations, r.own.configurations);
  expect_search_rebuilds(r);
}

// Grid seed 10 with a shot file's limits and costs (the dancers may stand 0.6 m apart), without
// grip rounds: the planner's own plan has faulty samples, the rehearsed one meets every bar
// (competition seed 6's own plan, used before, performs cleanly since the pelvis takes only a
// quarter of the legs' bounds' conflict sideways; of seeds 1-6 only random seed 2's still has
// faults, and grid seed 10's rehearsal is 4x faster; competition seed 5's since the swinging
// leg's lower bounds, seed 2's since the knee's twist guard takes Newton steps). (Every
// paper's-cost plan of seeds 1-12 of every kind performs cleanly since the tail dancer may stand
// taller; competition seed 8 was the last with faults, an ankle past its twist range at a
// lift-off.)
TEST(Rehearsal, FaultyStepsAreReplannedRound) {
  for (auto [kind, seed] : {std::pair{planner::LayoutKind::kGrid, std::uint64_t(10)}}) {
    const Rehearsed r = rehearsed_for_shot(kind, seed, without_grip_rounds());
    const std::string name = std::string(planner::layout_name(kind)) + " " + std::to_string(seed);
    ASSERT_EQ(r.own.status, planner::PlanStatus::kFound) << name;
    const std::vector<StepFaults> own_faults =
        rehearsal_faults(r.layout.piles, r.own.configurations, {}, 96.0);
    ASSERT_FALSE(own_faults.empty()) << name << ": the planner's own plan performs cleanly now";
    EXPECT_GT(r.rehearsal.first_faulty_samples, 0) << name;
    EXPECT_GE(r.rehearsal.rounds, 1) << name;
    EXPECT_FALSE(r.rehearsal.avoided.empty()) << name;
    EXPECT_EQ(r.rehearsal.faulty_samples, 0) << name;
    const std::vector<planner::Configuration>& plan = r.rehearsal.plan.configurations;
    EXPECT_NE(plan, r.own.configurations) << name;
    EXPECT_EQ(plan.front(), r.layout.start) << name;
    EXPECT_EQ(plan.back(), r.layout.goal) << name;
    for (std::size_t i = 0; i + 1 < plan.size(); ++i)
      for (const planner::Step& s : r.rehearsal.avoided)
        EXPECT_FALSE(plan[i] == s.first && plan[i + 1] == s.second) << name << " step " << i;

    const QualityReport q = measure_quality(Performance(r.layout.piles, plan));
    EXPECT_LE(q.planted_slide_mm, 1.0) << name;
    EXPECT_LE(q.penetration_mm, 1.0) << name;
    EXPECT_EQ(q.ik_failures, 0) << name;
    EXPECT_EQ(q.limit_violations, 0) << name << " " << q.worst_limit_dof;
    EXPECT_GE(q.min_body_distance_m, 0.0) << name;
  }
}

// Grid seed 11, a shot file's costs: the planner's own plan performs cleanly, with the hands off
// the waist in 35 of its samples (1.3 %; 75, 2.7 %, before the swinging leg's lower bounds);
// the grip rounds go round those steps to a clean plan with the hands on the waist throughout
// (measured: 2 rounds, 0 samples off; grid seed 1, used before, is 0.1 % off since generated
// fields are crossable connected). Deterministic, and the kept plan's searches rebuild it.
TEST(Rehearsal, GripRoundsTakeTheHandsBackToTheWaist) {
  const Rehearsed r = rehearsed_for_shot(planner::LayoutKind::kGrid, 11);
  ASSERT_EQ(r.own.status, planner::PlanStatus::kFound);
  EXPECT_EQ(r.rehearsal.rounds, 0);
  EXPECT_EQ(r.rehearsal.first_faulty_samples, 0);
  EXPECT_EQ(r.rehearsal.faulty_samples, 0);
  EXPECT_GE(r.rehearsal.grip_rounds, 1);
  const QualityReport own = measure_quality(Performance(r.layout.piles, r.own.configurations));
  // The rehearsal's samples are the quality report's (96 Hz), up to rounding at a sample time.
  EXPECT_NEAR(r.rehearsal.first_off_waist_samples, samples_off_the_waist(own), 1);
  EXPECT_GT(own.grip_off_fraction, 0.01);

  const std::vector<planner::Configuration>& plan = r.rehearsal.plan.configurations;
  EXPECT_NE(plan, r.own.configurations);
  EXPECT_EQ(plan.front(), r.layout.start);
  EXPECT_EQ(plan.back(), r.layout.goal);
  const QualityReport kept = measure_quality(Performance(r.layout.piles, plan));
  EXPECT_NEAR(r.rehearsal.off_waist_samples, samples_off_the_waist(kept), 1);
  EXPECT_LT(kept.grip_off_fraction, 0.005);
  EXPECT_TRUE(rehearsal_faults(r.layout.piles, plan, {}, 96.0).empty());
  EXPECT_EQ(kept.limit_violations, 0) << kept.worst_limit_dof;
  EXPECT_EQ(kept.ik_failures, 0);
  EXPECT_GE(kept.min_body_distance_m, 0.0);

  EXPECT_EQ(rehearsed_for_shot(planner::LayoutKind::kGrid, 11).rehearsal.plan.configurations, plan);
  expect_search_rebuilds(r);
}

// No grip rounds asked for: the clean plan is kept, hands off the waist or not.
TEST(Rehearsal, NoGripRoundsKeepTheCleanPlan) {
  const Rehearsed r = rehearsed_for_shot(planner::LayoutKind::kGrid, 11, without_grip_rounds());
  EXPECT_EQ(r.rehearsal.grip_rounds, 0);
  EXPECT_GT(r.rehearsal.off_waist_samples, 0);
  EXPECT_EQ(r.rehearsal.off_waist_samples, r.rehearsal.first_off_waist_samples);
  EXPECT_EQ(r.rehearsal.plan.configurations, r.own.configurations);
}

// The standing after the last step repeats every beat, and a slow tempo is the same steps done
// slower: a hold of 10^6 beats at 0.1 bpm is rehearsed in as many samples as a hold of
// Performance::kHeldBeatsChecked beats at 60 bpm, to the same plan. Before, its performance was
// sampled 5.8e10 times.
TEST(Rehearsal, ALongHoldOrASlowTempoIsRehearsedForItsMoves) {
  const planner::Layout layout = planner::generate_layout({planner::LayoutKind::kGrid, 0, 1, 0});
  auto rehearsed_at = [&](const Rhythm& rhythm) {
    planner::Planner planner(layout.piles, shot::shot_limits(), shot::shot_costs());
    return rehearse(planner, layout.start, layout.goal, {}, rhythm);
  };
  Rhythm held;
  held.bpm = Performance::kCheckedBpm;
  held.hold_beats = Performance::kHeldBeatsChecked;
  const Rehearsal brief = rehearsed_at(held);
  ASSERT_EQ(brief.plan.status, planner::PlanStatus::kFound);
  const Performance performed(layout.piles, brief.plan.configurations, held, brief.search);
  EXPECT_EQ(brief.samples, int(performed.duration() * 96.0) + 1);
  Rhythm longer = held;
  longer.hold_beats = 1e6;
  longer.bpm = 0.1;
  const Rehearsal r = rehearsed_at(longer);
  EXPECT_EQ(r.plan.configurations, brief.plan.configurations);
  EXPECT_NEAR(r.samples, brief.samples, 1);
  EXPECT_EQ(r.faulty_samples, brief.faulty_samples);
  EXPECT_EQ(r.off_waist_samples, brief.off_waist_samples);
}

}  // namespace
}  // namespace liondance::anim
