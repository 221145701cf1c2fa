// Time per pose_at (both dancers, one frame) and per Performance build, on the plan the
// planner makes for the default competition set; and per rehearsal without and with the grip
// rounds, on grid seed 3 with a shot file's limits and costs (docs/anim.md, "Benchmark").
//
//   build/bin/anim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <memory>

#include "anim/performance.h"
#include "anim/rehearsal.h"
#include "planner/layout.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace la = liondance::anim;
namespace lp = liondance::planner;

namespace {

struct Case {
  lp::Layout layout;
  lp::Plan plan;
};

const Case& competition() {
  static const Case c = [] {
    Case k;
    k.layout = lp::generate_layout({lp::LayoutKind::kCompetition, 0, 1, 0});
    lp::Planner planner(k.layout.piles, lp::Limits{});
    k.plan = planner.plan(k.layout.start, k.layout.goal);
    return k;
  }();
  return c;
}

void pose_at(benchmark::State& state) {
  const Case& c = competition();
  const la::Performance perf(c.layout.piles, c.plan.configurations);
  const int frames = perf.frame_count(24.0);
  int f = 0;
  for (auto _ : state) {
    const la::DancerPoses p = perf.pose_at(f / 24.0);
    benchmark::DoNotOptimize(p.world[1][la::kRHand].translation.x);
    f = (f + 1) % frames;
  }
  state.counters["frames"] = frames;
}

void build(benchmark::State& state) {
  const Case& c = competition();
  for (auto _ : state) {
    const la::Performance perf(c.layout.piles, c.plan.configurations);
    benchmark::DoNotOptimize(perf.duration());
  }
  state.counters["steps"] = double(c.plan.configurations.size() - 1);
}

// Arg: grip rounds (0: the fault rounds only). Grid seed 3's own plan performs cleanly with the
// hands off the waist in 6 % of its samples, so the grip rounds replan.
void rehearse(benchmark::State& state) {
  const lp::Layout layout = lp::generate_layout({lp::LayoutKind::kGrid, 0, 3, 0});
  la::RehearsalOptions options;
  options.grip_rounds = int(state.range(0));
  for (auto _ : state) {
    lp::Planner planner(layout.piles, liondance::shot::shot_limits(),
                        liondance::shot::shot_costs());
    const la::Rehearsal r = la::rehearse(planner, layout.start, layout.goal, {}, {}, options);
    benchmark::DoNotOptimize(r.off_waist_samples);
    state.counters["grip_rounds"] = r.grip_rounds;
    state.counters["off_waist_samples"] = r.off_waist_samples;
  }
}

}  // namespace

BENCHMARK(rehearse)->Arg(0)->Arg(4)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(pose_at)->Unit(benchmark::kMicrosecond);
BENCHMARK(build)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
