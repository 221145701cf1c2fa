#pragma once
// The path tracer's entry point: a Scene and RenderSettings in, a Film and statistics out.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "render/film.h"
#include "render/scene.h"

namespace liondance::render {

// Called as tiles finish, with the samples done so far and the total (width*height*spp).
// Calls are serialised (never two at once) but may come from any render thread.
using ProgressCallback = std::function<void(uint64_t samples_done, uint64_t samples_total)>;

struct RenderStats {
  uint64_t camera_rays = 0;
  uint64_t rays = 0;         // every ray traced: camera, bounce and shadow
  uint64_t nan_samples = 0;  // samples whose radiance was NaN: dropped, not in the film
  // Samples with a radiance component beyond +-kMaxRadiance (render/limits.h), Inf included:
  // clamped to it and kept, so the film and its variance stay finite.
  uint64_t clamped_samples = 0;
  uint64_t triangles = 0;       // in the frame, each instance's copies counted
  uint64_t curves = 0;          // strands (Curves::points_per_strand entries) in the frame
  uint64_t curve_segments = 0;  // their cubic or linear segments (Embree primitives)
  double build_seconds = 0;     // BVH builds for this frame
  bool refitted = false;        // the frame's BVH was refitted from the previous frame's
  double render_seconds = 0;    // tracing, after the builds
};

struct RenderResult {
  Film film;
  RenderStats stats;
};

// Renders frame after frame and keeps what can be kept between them: the Embree device and the
// BVH of each Prototype (built once, RTC_BUILD_QUALITY_HIGH, keyed by the shared_ptr's object).
// Per-frame meshes are rebuilt every frame at RTC_BUILD_QUALITY_LOW, or refitted when their
// topology is the same as the previous frame's (RenderStats::refitted). Not thread-safe: one
// render at a time per Renderer. Throws std::invalid_argument for malformed scenes (a camera,
// light or material it cannot represent included: render/limits.h) and OutOfMemoryError
// (render/memory.h) for a film larger than the memory this process may use.
class Renderer {
 public:
  // `embree_device_config` goes to rtcNewDevice; empty: default_embree_config() (render/
  // embree_scene.h), which pins Embree's kernels so that the same settings give bit-identical
  // films on machines with different instruction sets.
  explicit Renderer(const std::string& embree_device_config = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  RenderResult render(const Scene& scene, const RenderSettings& settings,
                      const ProgressCallback& progress = {});

  // How many prototype BVHs have been built by this Renderer so far (they are cached).
  int prototype_builds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One frame with a fresh Renderer.
RenderResult render(const Scene& scene, const RenderSettings& settings,
                    const ProgressCallback& progress = {});

}  // namespace liondance::render
