// Time per pose_at (both dancers, one frame) and per Performance build, on the plan the
// planner makes for the default competition set (docs/anim.md, "Benchmark").
//
//   build/bin/anim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <memory>

#include "anim/performance.h"
#include "planner/layout.h"
#include "planner/search.h"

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

}  // namespace

BENCHMARK(pose_at)->Unit(benchmark::kMicrosecond);
BENCHMARK(build)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
