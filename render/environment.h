#pragma once
// What escaping rays see (uniform colour, gradient sky, HDR lat-long image, Preetham's physical
// sky) and how to sample
// it: every non-uniform environment is tabulated on a lat-long grid weighted by sin(theta) into
// a 2D piecewise-constant distribution. Radiance is always evaluated exactly; only the sampling
// density comes from the table, so the estimate stays unbiased.

#include <optional>
#include <vector>

#include "render/distribution.h"
#include "render/math.h"
#include "render/scene.h"
#include "render/sky.h"

namespace liondance::render {

// Direction <-> lat-long (u, v) in [0,1)^2, in the environment's own frame (see Environment).
Vec2 direction_to_latlong(Vec3 d);
Vec3 latlong_to_direction(Vec2 uv);

class EnvironmentLight {
 public:
  // Keeps a reference to `environment` (an HDR image is not copied): it must outlive this.
  EnvironmentLight(const Environment& environment, const Sun& sun);

  bool active() const { return active_; }
  RGB radiance(Vec3 world_direction) const;
  // A direction with solid-angle density *pdf (> 0 unless the environment is black).
  Vec3 sample(Vec2 u, float* pdf) const;
  float pdf(Vec3 world_direction) const;
  // Mean radiance over the sphere (channel mean), for light selection by power.
  float mean_radiance() const { return mean_; }

 private:
  RGB local_radiance(Vec3 d) const;
  const Environment& env_;
  Vec3 sun_direction_;  // in the environment's frame
  bool sun_glow_ = false;
  std::optional<PreethamSky> physical_sky_;
  Mat4 to_local_;
  bool active_ = false;
  bool uniform_ = false;
  int table_width_ = 0, table_height_ = 0;
  Distribution2D distribution_;
  float mean_ = 0;
};

}  // namespace liondance::render
