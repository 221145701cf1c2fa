// Rehearsal: perform, find the faulty steps, replan round them.

#include "anim/rehearsal.h"

#include <algorithm>
#include <cstddef>
#include <iterator>

#include "anim/body.h"
#include "anim/performance.h"
#include "anim/quality.h"
#include "anim/skeleton.h"

namespace liondance::anim {

namespace {

// A sole this deep in a pile or the ground is faulty (the quality bar is 1 mm).
constexpr double kPenetrationFault = 0.001;

// One pass of samples: the faulty steps, and the steps where the tail dancer's hands are off the
// head dancer's waist (QualityReport::kGripOffMm).
struct Performed {
  std::vector<StepFaults> faults;
  std::vector<StepFaults> off_waist;
  int samples = 0;
};

void count(std::vector<StepFaults>& per_step, std::size_t step) {
  if (per_step.empty() || per_step.back().step != step) per_step.push_back({step, 0});
  ++per_step.back().samples;
}

// Samples every 1 / rate over the performance's check_span, at its check_rate.
Performed perform(const Performance& performance, double asked_rate) {
  Performed out;
  const CheckSpan span = performance.check_span();
  const double rate = performance.check_rate(asked_rate);
  const int samples = int(span.seconds * rate);
  out.samples = samples + 1;
  std::size_t step = 0;
  JerkTracker jerk;
  for (int i = 0; i <= samples; ++i) {
    const double t = span.begin + i / rate;
    const DancerPoses p = performance.pose_at(t);
    const bool pop = jerk.add(p, 1.0 / rate) > QualityReport::kPopJerk;
    while (step + 1 < performance.steps() && performance.step_begin(step + 1) <= t)
      ++step;
    if (QualityReport::hands_off_waist(p)) count(out.off_waist, step);
    bool faulty = pop || p.unreached > 0 || !check_limits(p.pose[kHeadDancer]).empty() ||
                  !check_limits(p.pose[kTailDancer]).empty() ||
                  foot_penetration(performance, p) > kPenetrationFault;
    if (!faulty) {
      const Body head = body_capsules(performance.skeleton(kHeadDancer), p.world[kHeadDancer]);
      const Body tail = body_capsules(performance.skeleton(kTailDancer), p.world[kTailDancer]);
      faulty = body_distance(head, tail).distance < 0.0;
    }
    if (faulty) count(out.faults, step);
  }
  return out;
}

int total(const std::vector<StepFaults>& faults) {
  int n = 0;
  for (const StepFaults& f : faults)
    n += f.samples;
  return n;
}

}  // namespace

std::vector<StepFaults> rehearsal_faults(const planner::Piles& piles,
                                         const std::vector<planner::Configuration>& plan,
                                         const Rhythm& rhythm, double rate) {
  if (plan.size() < 2) return {};
  return perform(Performance(piles, plan, rhythm), rate).faults;
}

Rehearsal rehearse(planner::Planner& planner, const planner::Configuration& start,
                   const planner::Configuration& goal, const planner::SearchOptions& search,
                   const Rhythm& rhythm, const RehearsalOptions& options) {
  using planner::Step;
  const planner::Piles& piles = planner.field().piles();
  Rehearsal r;
  r.plan = planner.plan(start, goal, search);
  if (r.plan.status != planner::PlanStatus::kFound) return r;
  const Performance performance(piles, r.plan.configurations, rhythm);
  r.search = performance.search();
  if (r.plan.configurations.size() < 2) return r;  // no step to go round
  Performed now = perform(performance, options.rate);
  r.faulty_samples = r.first_faulty_samples = total(now.faults);
  r.off_waist_samples = r.first_off_waist_samples = total(now.off_waist);
  r.samples = now.samples;
  Performed kept = now;

  planner::Plan latest = r.plan;
  // The latest plan, performed as `now` by `replanned`, becomes the one to animate.
  auto keep_latest = [&](const Performance& replanned) {
    r.faulty_samples = total(now.faults);
    r.off_waist_samples = total(now.off_waist);
    r.samples = now.samples;
    kept = now;
    r.plan = latest;
    r.search = replanned.search();
  };
  auto step_of = [&](const StepFaults& f) {
    return Step{latest.configurations[f.step], latest.configurations[f.step + 1]};
  };
  while (!now.faults.empty() && r.rounds < options.max_rounds) {
    std::vector<Step> fresh;
    for (const StepFaults& f : now.faults) {
      const Step s = step_of(f);
      if (std::find(r.unavoidable.begin(), r.unavoidable.end(), s) == r.unavoidable.end())
        fresh.push_back(s);
    }
    if (fresh.empty()) break;
    ++r.rounds;
    std::vector<Step> avoid = r.avoided;
    avoid.insert(avoid.end(), fresh.begin(), fresh.end());
    planner::Plan plan = planner.plan(start, goal, search, avoid);
    if (plan.status != planner::PlanStatus::kFound) {
      fresh.resize(1);
      avoid = r.avoided;
      avoid.push_back(fresh.front());
      plan = planner.plan(start, goal, search, avoid);
      if (plan.status != planner::PlanStatus::kFound) {
        r.unavoidable.push_back(fresh.front());
        continue;
      }
    }
    r.avoided = std::move(avoid);
    latest = std::move(plan);
    const Performance replanned(piles, latest.configurations, rhythm);
    now = perform(replanned, options.rate);
    if (total(now.faults) < r.faulty_samples) keep_latest(replanned);
  }

  // Grip rounds, from the clean plan: the steps where the hands come off the waist (or, when a
  // replan is faulty, its faulty steps) are gone round as well; a clean plan with fewer samples
  // off the waist is kept.
  if (r.faulty_samples > 0) return r;
  std::vector<Step> avoid = r.avoided;
  latest = r.plan;
  now = kept;
  while (r.off_waist_samples > 0 && r.grip_rounds < options.grip_rounds) {
    const std::ptrdiff_t before = std::ssize(avoid);
    const StepFaults* worst = nullptr;  // of the steps not avoided yet, the most samples
    for (const StepFaults& f : now.faults.empty() ? now.off_waist : now.faults) {
      const Step s = step_of(f);
      if (std::find(avoid.begin(), avoid.begin() + before, s) != avoid.begin() + before) continue;
      if (!worst || f.samples > worst->samples) worst = &f;
      if (std::find(avoid.begin() + before, avoid.end(), s) == avoid.end()) avoid.push_back(s);
    }
    if (!worst) break;
    ++r.grip_rounds;
    planner::Plan plan = planner.plan(start, goal, search, avoid);
    if (plan.status != planner::PlanStatus::kFound) {
      // No way across round all of them: round the one with the most samples alone.
      avoid.resize(std::size_t(before));
      avoid.push_back(step_of(*worst));
      plan = planner.plan(start, goal, search, avoid);
    }
    if (plan.status != planner::PlanStatus::kFound) break;
    latest = std::move(plan);
    const Performance replanned(piles, latest.configurations, rhythm);
    now = perform(replanned, options.rate);
    if (now.faults.empty() && total(now.off_waist) < r.off_waist_samples) keep_latest(replanned);
  }
  return r;
}

}  // namespace liondance::anim
