// Time per pose_at (both dancers, one frame) and per Performance build, on the plan the
// planner makes for the default competition set; and the default shot planned alone and planned
// and animated, on the road `liondance animate` takes (docs/anim.md, "Benchmark").
//
//   build/bin/anim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <memory>

#include "anim/performance.h"
#include "pipeline/planning.h"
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

const liondance::shot::Shot& default_shot() {
  static const liondance::shot::Shot shot =
      liondance::shot::load_shot(LIONDANCE_SOURCE_DIR "/scenes/default.json");
  return shot;
}

void default_shot_plan(benchmark::State& state) {
  const liondance::shot::Shot& shot = default_shot();
  for (auto _ : state) {
    const liondance::pipeline::ShotPlan p = liondance::pipeline::plan_shot(shot.planner);
    benchmark::DoNotOptimize(p.plan.cost);
    state.counters["moves"] = double(p.moves.size());
  }
}

// What `liondance animate` does before it exports: plan, then build the performance (its key
// and foot-yaw searches).
void default_shot_plan_and_animate(benchmark::State& state) {
  const liondance::shot::Shot& shot = default_shot();
  for (auto _ : state) {
    const liondance::pipeline::ShotPlan p = liondance::pipeline::plan_shot(shot.planner);
    const la::Performance perf(shot.planner.piles, p.plan.configurations, shot.animation.rhythm);
    benchmark::DoNotOptimize(perf.duration());
    state.counters["moves"] = double(p.moves.size());
  }
}

}  // namespace

BENCHMARK(default_shot_plan)->Unit(benchmark::kMillisecond);
BENCHMARK(default_shot_plan_and_animate)->Unit(benchmark::kMillisecond);
BENCHMARK(pose_at)->Unit(benchmark::kMicrosecond);
BENCHMARK(build)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
