// Rehearsal: perform, find the faulty steps, replan round them.

#include "anim/rehearsal.h"

#include <algorithm>

#include "anim/body.h"
#include "anim/performance.h"
#include "anim/quality.h"
#include "anim/skeleton.h"

namespace liondance::anim {

namespace {

// A sole this deep in a pile or the ground is faulty (the quality bar is 1 mm).
constexpr double kPenetrationFault = 0.001;

std::vector<StepFaults> faults_of(const Performance& performance, double rate) {
  std::vector<StepFaults> out;
  const int samples = int(performance.duration() * rate);
  std::size_t step = 0;
  for (int i = 0; i <= samples; ++i) {
    const double t = i / rate;
    const DancerPoses p = performance.pose_at(t);
    bool faulty = p.unreached > 0 || !check_limits(p.pose[kHeadDancer]).empty() ||
                  !check_limits(p.pose[kTailDancer]).empty() ||
                  foot_penetration(performance, p) > kPenetrationFault;
    if (!faulty) {
      const Body head = body_capsules(performance.skeleton(kHeadDancer), p.world[kHeadDancer]);
      const Body tail = body_capsules(performance.skeleton(kTailDancer), p.world[kTailDancer]);
      faulty = body_distance(head, tail).distance < 0.0;
    }
    if (!faulty) continue;
    while (step + 1 < performance.steps() && performance.step_begin(step + 1) <= t)
      ++step;
    if (out.empty() || out.back().step != step) out.push_back({step, 0});
    ++out.back().samples;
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
  return faults_of(Performance(piles, plan, rhythm), rate);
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
  std::vector<StepFaults> faults = faults_of(performance, options.rate);
  r.faulty_samples = r.first_faulty_samples = total(faults);

  planner::Plan latest = r.plan;
  while (!faults.empty() && r.rounds < options.max_rounds) {
    std::vector<Step> fresh;
    for (const StepFaults& f : faults) {
      const Step s{latest.configurations[f.step], latest.configurations[f.step + 1]};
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
    faults = faults_of(replanned, options.rate);
    if (const int n = total(faults); n < r.faulty_samples) {
      r.faulty_samples = n;
      r.plan = latest;
      r.search = replanned.search();
    }
  }
  return r;
}

}  // namespace liondance::anim
