#pragma once
// Unidirectional path tracing with next-event estimation and multiple importance sampling
// (power heuristic), Russian roulette and bounce limits. One call traces one camera sample.

#include <cstdint>
#include <memory>
#include <vector>

#include "render/bsdf.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/environment.h"
#include "render/lights.h"
#include "render/sampler.h"
#include "render/scene.h"

namespace liondance::render {

// Everything a path needs about one frame, resolved once: materials by index, the lights,
// the acceleration structure.
class FrameContext {
 public:
  // `accel` must already be built for `scene` and outlive the context.
  FrameContext(const Scene& scene, const RenderSettings& settings, const EmbreeAccel& accel);

  const EmbreeAccel& accel;
  RenderSettings settings;
  std::vector<Material> materials;  // the scene's, then the default grey
  std::vector<int> frame_mesh_material;
  std::vector<std::vector<int>> prototype_mesh_material;  // [prototype][mesh]
  std::vector<int> curves_material;                       // [curves]
  std::vector<Mat4> instance_normal_matrix;               // inverse transpose per instance
  CameraModel camera;
  SunLight sun;
  EnvironmentLight environment;
  std::unique_ptr<LightSet> lights;

  int material_of(int instance, int mesh) const;
};

struct PathSample {
  RGB radiance;
  bool hit = false;  // the camera ray hit geometry
  RGB albedo;
  Vec3 normal;
  Vec3 position;
  float depth = 0;
  uint32_t rays = 0;
};

PathSample trace_path(const FrameContext& frame, Sampler& sampler, const CameraRay& ray);

// The power heuristic (beta = 2) weight of a strategy with density a against one with density b.
inline float power_heuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 > 0 ? a2 / (a2 + b2) : 0.0f;
}

}  // namespace liondance::render
