// Median time per plan and nodes expanded, for each algorithm, on random fields of 60 (the
// paper's size), 500, 2,000 and 10,000 piles crossed from one end to the other; and the default
// algorithm with the connection term on, as shot files plan (`connected`, up to 2,000 piles);
// and the connection bound on the same fields (`connection_bound`, which `liondance plan` runs
// after every plan); and generating such a field, checked solvable and crossable connected
// (`generate_layout`, seed 1, as `liondance piles` does).
//
//   build/bin/planner_bench --benchmark_repetitions=9 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "planner/connection_bound.h"
#include "planner/layout.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace lp = liondance::planner;

namespace {

struct Case {
  lp::Layout layout;
  std::unique_ptr<lp::Planner> planner;
  std::unique_ptr<lp::Planner> connected;  // with a shot file's costs
};

// Fields are generated once per size and shared by the algorithms, so they plan the same task.
Case& field(int piles) {
  static std::map<int, Case> cases;
  auto it = cases.find(piles);
  if (it == cases.end()) {
    Case c;
    c.layout = lp::generate_layout({lp::LayoutKind::kRandom, piles, 1});
    c.planner = std::make_unique<lp::Planner>(c.layout.piles, lp::Limits{});
    c.connected =
        std::make_unique<lp::Planner>(c.layout.piles, lp::Limits{}, liondance::shot::shot_costs());
    it = cases.emplace(piles, std::move(c)).first;
  }
  return it->second;
}

void plan(benchmark::State& state, lp::Algorithm algorithm, bool connected = false) {
  Case& c = field(int(state.range(0)));
  lp::Planner& planner = connected ? *c.connected : *c.planner;
  lp::SearchOptions options{algorithm};
  lp::Plan result;
  for (auto _ : state) {
    result = planner.plan(c.layout.start, c.layout.goal, options);
    // Not DoNotOptimize(result.cost): benchmark 1.7's "+r" asm constraint can put a double in a
    // general register and hand back garbage under GCC 12.
    benchmark::ClobberMemory();
  }
  if (result.status != lp::PlanStatus::kFound) {
    state.SkipWithError(result.reason.c_str());
    return;
  }
  state.counters["expanded"] = double(result.expanded);
  state.counters["steps"] = double(result.configurations.size() - 1);
  state.counters["cost"] = result.cost;
}

void bound(benchmark::State& state) {
  Case& c = field(int(state.range(0)));
  lp::ConnectionBound result;
  for (auto _ : state) {
    result = lp::connection_bound(c.planner->field(), c.layout.start, c.layout.goal);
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
  std::size_t piles = 0;
  for (auto _ : state) {
    piles = lp::generate_layout(options).piles.size();
    benchmark::ClobberMemory();
  }
  state.counters["piles"] = double(piles);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {60, 500, 2000, 10000})
    b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK_CAPTURE(plan, bfp, lp::Algorithm::kBestFirst)->Apply(sizes);
BENCHMARK_CAPTURE(plan, weighted, lp::Algorithm::kWeightedAStar)->Apply(sizes);
BENCHMARK_CAPTURE(plan, astar, lp::Algorithm::kAStar)->Apply(sizes);
BENCHMARK_CAPTURE(plan, connected, lp::Algorithm::kWeightedAStar, true)
    ->Arg(60)
    ->Arg(500)
    ->Arg(2000)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK(bound)
    ->Name("connection_bound")
    ->Arg(60)
    ->Arg(500)
    ->Arg(2000)
    ->Unit(benchmark::kMicrosecond);

BENCHMARK(generate)->Name("generate_layout")->Apply(sizes);

BENCHMARK_MAIN();
