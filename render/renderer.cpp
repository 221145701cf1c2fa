#include "render/renderer.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "render/embree_scene.h"
#include "render/filter.h"
#include "render/flush_denormals.h"
#include "render/integrator.h"
#include "render/limits.h"

namespace liondance::render {

namespace {

void validate(const RenderSettings& s) {
  if (s.width <= 0 || s.height <= 0) throw std::invalid_argument("render: width and height > 0");
  if (s.spp <= 0) throw std::invalid_argument("render: spp must be > 0");
  if (s.tile_size <= 0) throw std::invalid_argument("render: tile_size must be > 0");
  if (s.threads < 0) throw std::invalid_argument("render: threads must be >= 0");
  if (s.max_bounces < 0) throw std::invalid_argument("render: max_bounces must be >= 0");
  if (s.max_hair_bounces < 0) throw std::invalid_argument("render: max_hair_bounces must be >= 0");
}

// Per-pixel accumulators, summed over the pixel's samples in sample order.
struct PixelSums {
  double radiance[3] = {0, 0, 0};
  double squares[3] = {0, 0, 0};
  double alpha = 0;
  double albedo[3] = {0, 0, 0};
  double normal[3] = {0, 0, 0};
  double position[3] = {0, 0, 0};
  double depth = 0;
  uint32_t accepted = 0;
  uint32_t hits = 0;
};

void write_pixel(Film& film, int x, int y, const PixelSums& p) {
  const double n = p.accepted;
  const double inv = n > 0 ? 1.0 / n : 0.0;
  const double inv_hits = p.hits > 0 ? 1.0 / p.hits : 0.0;
  float* beauty = film.layer("beauty").at(film.width, x, y);
  float* variance = film.layer("variance").at(film.width, x, y);
  for (int c = 0; c < 3; ++c) {
    const double mean = p.radiance[c] * inv;
    beauty[c] = float(mean);
    // Samples are within +-kMaxRadiance, so this fits a float; the bound guards the rounding.
    const double v = n > 1 ? std::max(0.0, (p.squares[c] - n * mean * mean) / (n - 1)) : 0.0;
    variance[c] = float(std::min(v, double(std::numeric_limits<float>::max())));
  }
  beauty[3] = float(p.alpha * inv);
  float* albedo = film.layer("albedo").at(film.width, x, y);
  float* normal = film.layer("N").at(film.width, x, y);
  float* position = film.layer("P").at(film.width, x, y);
  for (int c = 0; c < 3; ++c) {
    albedo[c] = float(p.albedo[c] * inv);
    normal[c] = float(p.normal[c] * inv_hits);
    position[c] = float(p.position[c] * inv_hits);
  }
  film.layer("Z").at(film.width, x, y)[0] = p.hits > 0 ? float(p.depth * inv_hits) : INFINITY;
  film.layer("samples").at(film.width, x, y)[0] = float(p.accepted);
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const std::string& config) : accel(config) {}
  EmbreeAccel accel;
};

Renderer::Renderer(const std::string& embree_device_config)
    : impl_(std::make_unique<Impl>(embree_device_config)) {}
Renderer::~Renderer() = default;

int Renderer::prototype_builds() const {
  return impl_->accel.prototype_builds();
}

RenderResult Renderer::render(const Scene& scene, const RenderSettings& settings,
                              const ProgressCallback& progress) {
  validate(settings);
  using Clock = std::chrono::steady_clock;
  RenderResult result;
  result.film = Film::make(settings.width, settings.height);
  Film& film = result.film;

  const int threads =
      settings.threads > 0 ? settings.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    ScopedFlushDenormals ftz;
    // Build the BVHs (prototypes once, the frame's meshes every time)
    const auto build_start = Clock::now();
    const int refits_before = impl_->accel.refits();
    impl_->accel.build(scene);
    result.stats.refitted = impl_->accel.refits() != refits_before;
    result.stats.triangles = impl_->accel.triangle_count();
    result.stats.curves = impl_->accel.strand_count();
    result.stats.curve_segments = impl_->accel.curve_segment_count();
    const FrameContext frame(scene, settings, impl_->accel);
    const FilterSampler filter(settings.filter);
    const auto render_start = Clock::now();
    result.stats.build_seconds = std::chrono::duration<double>(render_start - build_start).count();

    // Tiles in raster order; each pixel belongs to exactly one tile and is computed from its
    // own samples in a fixed order, so the film does not depend on scheduling.
    const int ts = settings.tile_size;
    const int tiles_x = (settings.width + ts - 1) / ts;
    const int tiles_y = (settings.height + ts - 1) / ts;
    const uint64_t total =
        uint64_t(settings.width) * uint64_t(settings.height) * uint64_t(settings.spp);
    uint64_t done = 0;
    std::atomic<uint64_t> rays{0}, nans{0}, clamped_samples{0};
    std::mutex progress_mutex;

    tbb::parallel_for(
        tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& r) {
          ScopedFlushDenormals tile_ftz;
          for (int tile = r.begin(); tile != r.end(); ++tile) {
            const int x0 = (tile % tiles_x) * ts, y0 = (tile / tiles_x) * ts;
            const int x1 = std::min(x0 + ts, settings.width);
            const int y1 = std::min(y0 + ts, settings.height);
            uint64_t tile_rays = 0, tile_nans = 0, tile_clamped = 0;
            for (int y = y0; y < y1; ++y)
              for (int x = x0; x < x1; ++x) {
                PixelSums sums;
                for (int i = 0; i < settings.spp; ++i) {
                  // Camera sample: filter offset, lens position, time
                  Sampler sampler(x, y, uint32_t(i), settings.frame, settings.seed);
                  const Sample4 c = sampler.get4d();
                  const Vec2 offset = filter.sample({c.v[0], c.v[1]});
                  const float u_time = sampler.get1d();
                  const CameraRay ray =
                      frame.camera.generate(float(x) + 0.5f + offset.x, float(y) + 0.5f + offset.y,
                                            {c.v[2], c.v[3]}, u_time);
                  const PathSample path = trace_path(frame, sampler, ray);
                  tile_rays += path.rays;
                  float rgb[3] = {path.radiance.r, path.radiance.g, path.radiance.b};
                  if (std::isnan(rgb[0]) || std::isnan(rgb[1]) || std::isnan(rgb[2])) {
                    ++tile_nans;  // dropped: never reaches the film
                    continue;
                  }
                  // An overflowing sample (Inf included) is clamped, counted and kept
                  bool clamped = false;
                  for (float& v : rgb)
                    if (std::abs(v) > kMaxRadiance) {
                      v = std::copysign(kMaxRadiance, v);
                      clamped = true;
                    }
                  tile_clamped += clamped;
                  // Accumulate the sample into its pixel
                  for (int k = 0; k < 3; ++k) {
                    sums.radiance[k] += rgb[k];
                    sums.squares[k] += double(rgb[k]) * double(rgb[k]);
                  }
                  ++sums.accepted;
                  sums.alpha += settings.transparent_background ? (path.hit ? 1.0 : 0.0) : 1.0;
                  if (path.hit) {
                    ++sums.hits;
                    const float a[3] = {path.albedo.r, path.albedo.g, path.albedo.b};
                    for (int k = 0; k < 3; ++k) {
                      sums.albedo[k] += a[k];
                      sums.normal[k] += path.normal[k];
                      sums.position[k] += path.position[k];
                    }
                    sums.depth += path.depth;
                  }
                }
                write_pixel(film, x, y, sums);
              }
            rays += tile_rays;
            nans += tile_nans;
            clamped_samples += tile_clamped;
            const uint64_t tile_samples =
                uint64_t(x1 - x0) * uint64_t(y1 - y0) * uint64_t(settings.spp);
            // Counted under the lock so the callback sees a non-decreasing count.
            std::lock_guard lock(progress_mutex);
            done += tile_samples;
            if (progress) progress(done, total);
          }
        });
    result.stats.camera_rays = total;
    result.stats.rays = rays;
    result.stats.nan_samples = nans;
    result.stats.clamped_samples = clamped_samples;
    result.stats.render_seconds =
        std::chrono::duration<double>(Clock::now() - render_start).count();
  });
  return result;
}

RenderResult render(const Scene& scene, const RenderSettings& settings,
                    const ProgressCallback& progress) {
  Renderer renderer;
  return renderer.render(scene, settings, progress);
}

}  // namespace liondance::render
