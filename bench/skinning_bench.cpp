// One frame of the characters: pose both dancers (Performance::pose_at), then skin the head
// dancer, the tail dancer and the costume (default assets). Budget: 5 ms a frame.
// Linked into anim_bench (its main is in anim_bench.cpp).

#include <benchmark/benchmark.h>

#include "cast/cast.h"
#include "cast/lion_rig.h"
#include "cast/skinning.h"
#include "planner/layout.h"
#include "planner/search.h"

namespace {

using namespace liondance;

struct Shot {
  std::unique_ptr<anim::Performance> performance;
  std::unique_ptr<cast::Cast> cast;
};

const Shot& competition_shot() {
  static const Shot shot = [] {
    const planner::Layout layout = planner::generate_layout({});
    planner::Planner planner(layout.piles, planner::Limits{});
    const planner::Plan plan = planner.plan(layout.start, layout.goal);
    Shot s;
    s.performance = std::make_unique<anim::Performance>(layout.piles, plan.configurations);
    s.cast = std::make_unique<cast::Cast>(cast::make_cast(*s.performance));
    return s;
  }();
  return shot;
}

void skin_frame_bench(benchmark::State& state, cast::SkinMethod method) {
  const Shot& shot = competition_shot();
  std::vector<std::vector<cast::SkinnedMesh>> out(3);
  double t = 0.0;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const cast::LionRig rig = cast::lion_rig(shot.performance->pose_at(t));
    const std::vector<cast::CastMember> members = shot.cast->members();
    vertices = 0;
    for (std::size_t i = 0; i < members.size(); ++i) {
      cast::skin_into(*members[i].character, rig, method, members[i].prefix, out[i]);
      for (const cast::SkinnedMesh& m : out[i])
        vertices += m.positions.size() / 3;
    }
    benchmark::DoNotOptimize(out.data());
    t += 1.0 / 24.0;
    if (t > shot.performance->duration()) t = 0.0;
  }
  state.counters["vertices"] = double(vertices);
}

void pose_and_skin_lbs(benchmark::State& state) {
  skin_frame_bench(state, cast::SkinMethod::kLinear);
}
void pose_and_skin_dqs(benchmark::State& state) {
  skin_frame_bench(state, cast::SkinMethod::kDualQuaternion);
}

}  // namespace

BENCHMARK(pose_and_skin_lbs)->Unit(benchmark::kMillisecond);
BENCHMARK(pose_and_skin_dqs)->Unit(benchmark::kMillisecond);
