// Time per plan, nodes expanded and moves, for each algorithm: on a 21-pole competition set (at
// close spacing, and at real spacing as -21), and
// random fields of 60 (the paper's size), 2,000, 2,449 and 10,000 piles crossed from one end to
// the other, with shot limits (the grip on, jumps on; `plan`); the same fields in the paper's
// model (no grip, no jumps, no shared plates; `paper`); the connection bound (the layout
// generator's test for close sets in the paper's model); and generating such a field
// (`generate_layout`, seed 1).
//
//   build/bin/planner_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "planner/connection_bound.h"
#include "planner/layout.h"
#include "planner/move.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace lp = liondance::planner;

namespace {

// The paper's model: single steps, four distinct plates, no grip.
lp::Limits paper_limits() {
  lp::Limits l;
  l.max_jump = 0.0;
  l.shared_plate_radius = 1e9;
  return l;
}

struct Case {
  lp::Layout layout;  // generated for shot limits
  std::unique_ptr<lp::Planner> shot;
  lp::Layout paper_layout;  // generated for the paper's model, planned with the library's costs
  std::unique_ptr<lp::Planner> paper;
};

// The competition set at real spacing, poles 1.2-1.8 m apart: planned with shot limits.
constexpr int kReal = -21;

// Fields are generated once per size and shared by the algorithms, so they plan the same task;
// 21 is the competition set (close spacing), kReal the same at real spacing, the other sizes
// random fields.
Case& field(int piles) {
  static std::map<int, Case> cases;
  auto it = cases.find(piles);
  if (it == cases.end()) {
    lp::Limits shot = liondance::shot::shot_limits();
    lp::LayoutOptions options{lp::LayoutKind::kRandom, piles, 1};
    if (piles == 21 || piles == kReal) options = {lp::LayoutKind::kCompetition, 21, 1};
    if (piles == kReal) options.spacing = lp::LayoutSpacing::kReal;
    Case c;
    c.layout = lp::generate_layout(options, shot);
    c.shot = std::make_unique<lp::Planner>(c.layout.piles, shot, liondance::shot::shot_costs());
    if (piles != kReal) {  // the paper's model cannot cross a real set
      c.paper_layout = lp::generate_layout(options, paper_limits());
      c.paper = std::make_unique<lp::Planner>(c.paper_layout.piles, paper_limits());
    }
    it = cases.emplace(piles, std::move(c)).first;
  }
  return it->second;
}

void plan(benchmark::State& state, lp::Algorithm algorithm, bool paper = false) {
  Case& c = field(int(state.range(0)));
  lp::Planner& planner = paper ? *c.paper : *c.shot;
  const lp::Layout& layout = paper ? c.paper_layout : c.layout;
  lp::SearchOptions options{algorithm};
  lp::Plan result;
  for (auto _ : state) {
    result = planner.plan(layout.start, layout.goal, options);
    // Not DoNotOptimize(result.cost): benchmark 1.7's "+r" asm constraint can put a double in a
    // general register and hand back garbage under GCC 12.
    benchmark::ClobberMemory();
  }
  if (result.status != lp::PlanStatus::kFound) {
    state.SkipWithError(result.reason.c_str());
    return;
  }
  int jumps = 0;
  for (const lp::Move& m : lp::moves_of(layout.piles, result.configurations))
    jumps += m.kind == lp::MoveKind::kJump || m.kind == lp::MoveKind::kLionJump;
  state.counters["expanded"] = double(result.expanded);
  state.counters["generated"] = double(result.generated);
  state.counters["moves"] = double(result.configurations.size() - 1);
  state.counters["jumps"] = double(jumps);
  state.counters["cost"] = result.cost;
}

void bound(benchmark::State& state) {
  Case& c = field(int(state.range(0)));
  lp::ConnectionBound result;
  for (auto _ : state) {
    result = lp::connection_bound(c.shot->field(), c.layout.start, c.layout.goal);
    benchmark::ClobberMemory();
  }
  if (result.status != lp::PlanStatus::kFound) {
    state.SkipWithError("no connection bound");
    return;
  }
  state.counters["expanded"] = double(result.expanded);
  state.counters["reach"] = result.reach;
}

void generate(benchmark::State& state) {
  const lp::LayoutOptions options{lp::LayoutKind::kRandom, int(state.range(0)), 1};
  const lp::Limits shot = liondance::shot::shot_limits();
  std::size_t piles = 0;
  for (auto _ : state) {
    piles = lp::generate_layout(options, shot).piles.size();
    benchmark::ClobberMemory();
  }
  state.counters["piles"] = double(piles);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {kReal, 21, 60, 2000, 2449, 10000})
    b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

// Steps alone cannot cross a real set: BFP and the paper's model plan the others.
void close_sizes(benchmark::internal::Benchmark* b) {
  for (int n : {21, 60, 2000, 2449, 10000})
    b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK_CAPTURE(plan, weighted, lp::Algorithm::kWeightedAStar)->Apply(sizes);
BENCHMARK_CAPTURE(plan, bfp, lp::Algorithm::kBestFirst)->Apply(close_sizes);
// A* proves optimality at many times the cost: the small fields, and 2,000 piles once.
BENCHMARK_CAPTURE(plan, astar, lp::Algorithm::kAStar)
    ->Arg(kReal)
    ->Arg(21)
    ->Arg(60)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(plan, astar, lp::Algorithm::kAStar)
    ->Arg(2000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(plan, paper_weighted, lp::Algorithm::kWeightedAStar, true)->Apply(close_sizes);
BENCHMARK_CAPTURE(plan, paper_bfp, lp::Algorithm::kBestFirst, true)->Apply(close_sizes);

BENCHMARK(bound)->Name("connection_bound")->Arg(21)->Arg(60)->Unit(benchmark::kMicrosecond);

BENCHMARK(generate)->Name("generate_layout")->Arg(60)->Arg(2000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
