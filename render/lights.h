#pragma once
// The lights: emissive triangles (every triangle of a mesh whose material emits), the sun (a
// cone of directions) and the environment, chosen for next-event estimation in proportion to
// their power, and the densities MIS needs when a BSDF-sampled ray finds one of them.

#include <cstdint>
#include <functional>
#include <vector>

#include "render/distribution.h"
#include "render/embree_scene.h"
#include "render/environment.h"
#include "render/math.h"
#include "render/scene.h"

namespace liondance::render {

// Emitted radiance of a material at texture coordinate uv (emission * strength * texture).
RGB material_emission(const Material& material, Vec2 uv);

struct LightSample {
  Vec3 wi;             // unit, from the shading point towards the light
  float distance = 0;  // to the light point; INFINITY for the sun and environment
  RGB radiance;        // arriving along -wi
  float pdf = 0;       // solid angle, light selection included
};

// The sun as a light: uniform radiance over a cone.
struct SunLight {
  bool enabled = false;
  Vec3 direction;  // unit, towards the sun
  float cos_max = 1;
  RGB radiance;
  static SunLight from(const Sun& sun);
  RGB radiance_towards(Vec3 dir) const;  // radiance seen looking along dir
  float solid_angle() const { return 2 * kPi * (1 - cos_max); }
};

class LightSet {
 public:
  // material_of(instance, mesh) gives the index into `materials` of a mesh of the last build.
  LightSet(const EmbreeAccel& accel, const std::vector<Material>& materials,
           const std::function<int(int, int)>& material_of, const SunLight& sun,
           const EnvironmentLight& environment);

  bool empty() const { return lights_.empty(); }
  size_t triangle_count() const { return triangle_count_; }

  // Picks a light with u_select and a point or direction on it with u, seen from p at `time`.
  bool sample(Vec3 p, float time, float u_select, Vec2 u, LightSample* out) const;

  // Index of the light of triangle `primitive` of (instance, mesh), or -1 when it does not emit.
  int triangle_light(int instance, int mesh, uint32_t primitive) const;
  // Solid-angle density (selection included) of sampling the point `q` with geometric normal
  // `n` of triangle light `light` (area `area`) from p at `time`. Triangles that subtend more
  // than 1e-4 sr are sampled uniformly in solid angle (Arvo's spherical triangles), smaller ones
  // uniformly in area.
  float triangle_pdf(int light, Vec3 p, Vec3 q, Vec3 n, float area, float time) const;
  float sun_pdf() const;  // inside the cone; selection included
  float environment_pdf(Vec3 dir) const;

 private:
  enum class Kind : uint8_t { kTriangle, kSun, kEnvironment };
  struct Light {
    Kind kind;
    int instance = -1, mesh = -1;
    uint32_t primitive = 0;
    int material = -1;
  };
  void triangle_at(const Light& light, float time, Vec3 p[3], Vec2 uv[3]) const;

  const EmbreeAccel& accel_;
  const std::vector<Material>& materials_;
  SunLight sun_;
  const EnvironmentLight& environment_;
  std::vector<Light> lights_;
  Distribution1D select_;
  size_t triangle_count_ = 0;
  int sun_index_ = -1, environment_index_ = -1;
  // offsets_[key] = first light index of a mesh's triangles, -1 if it does not emit; key is the
  // per-frame mesh index, then instance meshes in order (instance_base_[instance] + mesh).
  std::vector<int> offsets_;
  std::vector<size_t> instance_base_;
};

}  // namespace liondance::render
