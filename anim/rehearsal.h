#pragma once
// Rehearsal: the animator performs a plan before it is used and asks the planner to go round
// the steps it cannot perform cleanly (a joint past its limit, a limb out of reach, a sole more
// than 1 mm into a pile, the dancers' bodies touching), then performs the new plan, for a few
// rounds; then, for a few more, the steps where the tail dancer's hands come off the waist. The
// planner's legality conditions cannot see these: they depend on the whole posture, not on the
// piles alone. docs/anim.md, "Rehearsal".

#include <cstddef>
#include <utility>
#include <vector>

#include "anim/performance.h"
#include "anim/rhythm.h"
#include "planner/search.h"

namespace liondance::anim {

struct RehearsalOptions {
  int max_rounds = 12;  // replans at most
  // Replans at most, once a plan performs cleanly, for the tail dancer's hands on the waist.
  int grip_rounds = 4;
  // Samples per second (the quality report's 24 fps x 4), over the performance's check_span and
  // slowed with the tempo by its check_rate.
  double rate = 96.0;
};

struct Rehearsal {
  // The plan to animate: the planner's own when it performs cleanly, else the replanned one
  // with the fewest faulty samples (the planner's own on ties); then, among the clean ones of
  // the grip rounds, the one with the fewest samples with the hands off the waist. Its status
  // is the planner's first answer's when that found no plan.
  planner::Plan plan;
  int rounds = 0;       // replans made for faults
  int grip_rounds = 0;  // replans made for the hands on the waist
  // The steps the planner was asked to go round, and those it could not (no plan without).
  std::vector<planner::Step> avoided;
  std::vector<planner::Step> unavoidable;
  // The moments `plan`'s performance was sampled at (at `rate`, Performance::check_rate, over
  // its check_span), among which the counts below are.
  int samples = 0;
  int faulty_samples = 0;        // of `plan`, at `rate`
  int first_faulty_samples = 0;  // of the planner's own plan
  // Samples with the tail dancer's hands off the head dancer's waist (QualityReport::kGripOffMm).
  int off_waist_samples = 0;        // of `plan`
  int first_off_waist_samples = 0;  // of the planner's own plan
  // The searches of `plan`'s performance (when found): Performance(piles, plan, rhythm, search)
  // rebuilds it bitwise without searching again.
  PerformanceSearch search;
};

// A step's faults, as rehearse counts them: one entry per step with at least one faulty sample.
struct StepFaults {
  std::size_t step = 0;  // configurations[step] -> configurations[step + 1]
  int samples = 0;
};
std::vector<StepFaults> rehearsal_faults(const planner::Piles& piles,
                                         const std::vector<planner::Configuration>& plan,
                                         const Rhythm& rhythm, double rate);

// Each round, the faulty steps of the latest plan (not known unavoidable) join the avoided
// steps and the planner plans again; when that finds no path, only the first of them joins,
// and when even that fails, that step is unavoidable. Stops when a plan performs cleanly, when
// no avoidable faulty step is left, or after max_rounds. Then, from a clean plan, up to
// grip_rounds more: the steps with the hands off the waist (of a faulty replan, its faulty
// steps) join; when that finds no path, only the one with the most samples joins; until even
// that finds none or no new step is left. Deterministic.
Rehearsal rehearse(planner::Planner& planner, const planner::Configuration& start,
                   const planner::Configuration& goal, const planner::SearchOptions& search,
                   const Rhythm& rhythm, const RehearsalOptions& options = {});

}  // namespace liondance::anim
