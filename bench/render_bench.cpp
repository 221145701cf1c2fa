// Path tracer throughput (rays/s: camera, bounce and shadow rays) on the reference small scene:
// a ground plane, 20 instanced pillars and a square area light, 160x90 at 8 spp, 8 bounces, for
// 1, 2, 4 and 8 threads, so thread scaling can be read off. docs/render.md has the table.
//
//   build/bin/render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "render/renderer.h"

namespace lr = liondance::render;

namespace {

lr::Mesh box(lr::Vec3 lo, lr::Vec3 hi, const std::string& material) {
  lr::Mesh m;
  m.name = "box";
  m.material = material;
  std::vector<lr::Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  m.positions = {p};
  m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return m;
}

// A pillar: a 24-sided cylinder 2 m tall, 0.15 m radius, with caps.
lr::Mesh pillar() {
  lr::Mesh m;
  m.name = "pillar";
  m.material = "wood";
  const int n = 24;
  std::vector<lr::Vec3> p;
  for (int i = 0; i < n; ++i) {
    const float a = 2 * lr::kPi * float(i) / float(n);
    p.push_back({0.15f * std::cos(a), 0, 0.15f * std::sin(a)});
    p.push_back({0.15f * std::cos(a), 2, 0.15f * std::sin(a)});
  }
  p.push_back({0, 2, 0});
  m.positions = {p};
  for (uint32_t i = 0; i < uint32_t(n); ++i) {
    const uint32_t j = (i + 1) % uint32_t(n);
    m.indices.insert(m.indices.end(), {2 * i, 2 * i + 1, 2 * j, 2 * j, 2 * i + 1, 2 * j + 1});
    m.indices.insert(m.indices.end(), {2 * i + 1, uint32_t(2 * n), 2 * j + 1});
  }
  return m;
}

lr::Scene reference_scene() {
  lr::Scene scene;
  lr::Material floor;
  floor.name = "floor";
  floor.base_colour = lr::RGB(0.5f);
  floor.roughness = 0.8f;
  lr::Material wood;
  wood.name = "wood";
  wood.base_colour = {0.6f, 0.35f, 0.2f};
  wood.roughness = 0.4f;
  lr::Material light;
  light.name = "light";
  light.base_colour = lr::RGB(0.0f);
  light.emission = lr::RGB(1.0f);
  light.emissive_strength = 20;
  scene.materials = {floor, wood, light};
  auto ground = std::make_shared<lr::Prototype>();
  ground->meshes.push_back(box({-10, -0.1f, -10}, {10, 0, 10}, "floor"));
  auto post = std::make_shared<lr::Prototype>();
  post->meshes.push_back(pillar());
  scene.prototypes = {ground, post};
  scene.instances.push_back({0, lr::Mat4::identity()});
  for (int i = 0; i < 20; ++i)
    scene.instances.push_back(
        {1, lr::Mat4::translate({-3.0f + 1.5f * float(i % 5), 0, -2.0f - 1.5f * float(i / 5)})});
  scene.meshes.push_back(box({-1, 4, -4}, {1, 4.05f, -2}, "light"));
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 2.5f, 5}, {0, 0.8f, -4}, {0, 1, 0});
  scene.camera.vertical_fov_degrees = 45;
  return scene;
}

void BM_RenderSmallScene(benchmark::State& state) {
  const lr::Scene scene = reference_scene();
  lr::RenderSettings settings;
  settings.width = 160;
  settings.height = 90;
  settings.spp = 8;
  settings.max_bounces = settings.max_diffuse_bounces = settings.max_glossy_bounces = 8;
  settings.threads = int(state.range(0));
  lr::Renderer renderer;
  uint64_t rays = 0;
  double seconds = 0;
  for (auto _ : state) {
    const lr::RenderResult r = renderer.render(scene, settings);
    rays += r.stats.rays;
    seconds += r.stats.render_seconds;
    benchmark::DoNotOptimize(r.film.layers.data());
  }
  state.counters["rays/s"] = double(rays) / seconds;
  state.counters["rays/frame"] = double(rays) / double(state.iterations());
}

BENCHMARK(BM_RenderSmallScene)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
