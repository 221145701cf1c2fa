// Raw Embree incoherent ray throughput on a glTF scene, and the path tracer's rays/s on the same
// scene as a fraction of it: how much of the time the integrator spends outside Embree.
//
//   bench/cycles/make_scene.py /tmp/scene.glb
//   build/bin/embree_rays_bench /tmp/scene.glb --benchmark_repetitions=5
//
// The rays: camera rays through every pixel of a 320x180 view find first hits; from each hit a
// cosine-distributed direction about the geometric normal makes one incoherent ray (the kind a
// path tracer traces after its first bounce). Raw Embree traces that batch with rtcIntersect1
// on one thread and on every thread (TBB); the path tracer renders the scene at 320x180, 16 spp,
// 8 bounces and reports its rays (camera, bounce and shadow) per second of tracing.

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "render/colour.h"
#include "render/embree_scene.h"
#include "render/gltf_scene.h"
#include "render/oiio_texture.h"
#include "render/renderer.h"

namespace lr = liondance::render;

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;

struct Setup {
  lr::Scene scene;
  RTCDevice device = nullptr;
  RTCScene rtc = nullptr;
  std::vector<RTCRayHit> batch;                  // the incoherent rays
  std::map<int, double> embree_rays_per_second;  // by thread count, from the last run
  std::map<int, double> tracer_rays_per_second;
};

Setup& setup() {
  static Setup s;
  return s;
}

void flush_denormals() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

// Every mesh and instance flattened into one world-space Embree scene of triangles.
void build_embree(Setup& s) {
  s.device = rtcNewDevice(nullptr);
  s.rtc = rtcNewScene(s.device);
  rtcSetSceneBuildQuality(s.rtc, RTC_BUILD_QUALITY_HIGH);
  auto add = [&](const lr::Mesh& mesh, const lr::Mat4& to_world) {
    lr::MeshData data = lr::prepare_mesh(mesh);
    RTCGeometry g = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const auto& p = data.positions.front();
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), p.size()));
    for (std::size_t i = 0; i < p.size(); ++i) {
      lr::Vec3 w = to_world.point(p[i]);
      v[3 * i] = w.x, v[3 * i + 1] = w.y, v[3 * i + 2] = w.z;
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                data.triangle_count()));
    for (std::size_t i = 0; i < data.indices.size(); ++i)
      idx[i] = data.indices[i];
    rtcCommitGeometry(g);
    rtcAttachGeometry(s.rtc, g);
    rtcReleaseGeometry(g);
  };
  for (const lr::Mesh& m : s.scene.meshes)
    add(m, lr::Mat4::identity());
  for (const lr::Instance& inst : s.scene.instances)
    for (const lr::Mesh& m : s.scene.prototypes[inst.prototype]->meshes)
      add(m, inst.transform);
  rtcCommitScene(s.rtc);
}

// A fixed, machine-independent hash for the ray directions.
float hash01(std::uint32_t x) {
  x ^= x >> 16, x *= 0x7feb352dU, x ^= x >> 15, x *= 0x846ca68bU, x ^= x >> 16;
  return float(x >> 8) * (1.0f / 16777216.0f);
}

void make_batch(Setup& s) {
  const lr::Camera& cam = s.scene.camera;
  const float tan_half = std::tan(0.5f * cam.vertical_fov_degrees * 3.14159265f / 180.0f);
  const float aspect = float(kWidth) / float(kHeight);
  const lr::Vec3 eye = cam.camera_to_world.point({0, 0, 0});
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float sx = (2.0f * (float(x) + 0.5f) / kWidth - 1.0f) * tan_half * aspect;
      const float sy = (1.0f - 2.0f * (float(y) + 0.5f) / kHeight) * tan_half;
      const lr::Vec3 d = lr::normalize(cam.camera_to_world.vector({sx, sy, -1.0f}));
      RTCRayHit rh{};
      rh.ray = {eye.x, eye.y, eye.z, 0.0f, d.x, d.y, d.z, 0.0f, INFINITY, ~0u, ~0u, 0};
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(s.rtc, &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      // Cosine-weighted direction about the geometric normal, on the side the ray came from.
      lr::Vec3 n = lr::normalize({rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
      if (lr::dot(n, d) > 0) n = {-n.x, -n.y, -n.z};
      const lr::Vec3 a = std::abs(n.x) > 0.5f ? lr::Vec3{0, 1, 0} : lr::Vec3{1, 0, 0};
      const lr::Vec3 t = lr::normalize(lr::cross(a, n)), b = lr::cross(n, t);
      const std::uint32_t seed = std::uint32_t(y * kWidth + x) * 2u;
      const float u1 = hash01(seed), u2 = hash01(seed + 1);
      const float r = std::sqrt(u1), phi = 2.0f * 3.14159265f * u2;
      const float cx = r * std::cos(phi), cy = r * std::sin(phi), cz = std::sqrt(1.0f - u1);
      const lr::Vec3 o = {eye.x + rh.ray.tfar * d.x, eye.y + rh.ray.tfar * d.y,
                          eye.z + rh.ray.tfar * d.z};
      const lr::Vec3 w = {cx * t.x + cy * b.x + cz * n.x, cx * t.y + cy * b.y + cz * n.y,
                          cx * t.z + cy * b.z + cz * n.z};
      RTCRayHit ray{};
      ray.ray = {o.x, o.y, o.z, 1e-4f, w.x, w.y, w.z, 0.0f, INFINITY, ~0u, ~0u, 0};
      ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      s.batch.push_back(ray);
    }
}

void trace_batch(const Setup& s, std::size_t begin, std::size_t end, std::vector<RTCRayHit>& rays) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  for (std::size_t i = begin; i < end; ++i) {
    rays[i] = s.batch[i];
    rtcIntersect1(s.rtc, &context, &rays[i]);
  }
}

void embree_incoherent(benchmark::State& state) {
  Setup& s = setup();
  const int threads = int(state.range(0));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::vector<RTCRayHit> rays(s.batch.size());
  flush_denormals();
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        flush_denormals();
                        trace_batch(s, r.begin(), r.end(), rays);
                      });
    benchmark::ClobberMemory();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double per_second = double(rays.size()) * double(state.iterations()) / seconds;
  state.counters["rays_per_second"] = per_second;
  s.embree_rays_per_second[threads] = per_second;
}

void path_tracer(benchmark::State& state) {
  Setup& s = setup();
  lr::RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.spp = 16;
  settings.max_bounces = 8;
  settings.threads = int(state.range(0));
  lr::Renderer renderer;
  std::uint64_t rays = 0;
  double seconds = 0;
  for (auto _ : state) {
    lr::RenderResult r = renderer.render(s.scene, settings);
    rays += r.stats.rays;
    seconds += r.stats.render_seconds;
    state.SetIterationTime(r.stats.render_seconds);
  }
  state.counters["rays_per_second"] = double(rays) / seconds;
  s.tracer_rays_per_second[settings.threads] = double(rays) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') {
    std::cerr << "usage: embree_rays_bench SCENE.glb [benchmark flags]\n"
                 "  (bench/cycles/make_scene.py writes the comparison scene)\n";
    return 2;
  }
  Setup& s = setup();
  try {
    lr::ColourConfig colour = lr::ColourConfig::load();
    lr::OiioTextures textures(colour);
    s.scene = lr::load_gltf(argv[1], colour, textures, float(kWidth) / float(kHeight)).scene;
  } catch (const std::exception& e) {
    std::cerr << "embree_rays_bench: " << e.what() << "\n";
    return 2;
  }
  build_embree(s);
  make_batch(s);
  std::cerr << "embree_rays_bench: " << s.batch.size() << " incoherent rays per batch\n";

  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  benchmark::RegisterBenchmark("embree_incoherent", embree_incoherent)
      ->Arg(1)
      ->Arg(cores)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("path_tracer", path_tracer)
      ->Arg(1)
      ->Arg(cores)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  std::vector<char*> args{argv[0]};
  for (int i = 2; i < argc; ++i)
    args.push_back(argv[i]);
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const auto& [threads, tracer] : s.tracer_rays_per_second)
    if (auto it = s.embree_rays_per_second.find(threads); it != s.embree_rays_per_second.end())
      std::printf("%d thread(s): path tracer %.3g rays/s = %.1f%% of raw Embree's %.3g\n", threads,
                  tracer, 100.0 * tracer / it->second, it->second);
  rtcReleaseScene(s.rtc);
  rtcReleaseDevice(s.device);
  return 0;
}
