#pragma once
// The ray-tracing acceleration structures, on Embree 3 (kept out of this header: pimpl).
//
// - One RTCDevice per EmbreeAccel; Embree errors are collected by the device's error callback
//   and thrown as std::runtime_error.
// - Each Prototype becomes its own RTCScene built once at RTC_BUILD_QUALITY_HIGH and cached
//   (keyed by the Prototype object; an expired or replaced one is rebuilt); Instances place it
//   in the top-level scene (one level of instancing, as Debian's Embree allows).
// - Per-frame meshes go straight into the top-level scene (RTC_SCENE_FLAG_DYNAMIC), with one
//   vertex buffer per time step (rtcSetGeometryTimeStepCount) for deformation motion blur.
//   build() rebuilds it at RTC_BUILD_QUALITY_LOW, or, when the frame has the same topology as
//   the last one (same triangles, step counts and instanced prototypes: a deforming character),
//   updates the vertex buffers and instance transforms and refits (RTC_BUILD_QUALITY_REFIT).
//   Rays carry a time in [0, 1].
// - Per-frame Curves (render/curves.h) are Embree round or flat curve geometries in the same
//   top-level scene, one FLOAT4 (x, y, z, r) vertex buffer per time step; they refit like meshes
//   when their segments and step counts are unchanged. A filter function lets a ray that leaves
//   a fibre skip that fibre's segment (RayQuery::skip_*): a fibre can be far thinner than any
//   origin offset.

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/curves.h"
#include "render/math.h"
#include "render/scene.h"

namespace liondance::render {

// A mesh as the renderer keeps it: vertices already in the space of the BVH it lives in (world
// for per-frame meshes, prototype space for prototype meshes).
struct MeshData {
  std::string name;
  std::string material;
  std::vector<std::vector<Vec3>> positions;  // [time step][vertex]
  std::vector<std::vector<Vec3>> normals;    // empty or [time step][vertex], unit
  std::vector<Vec2> uvs;                     // empty or per vertex
  std::vector<uint32_t> indices;
  size_t triangle_count() const { return indices.size() / 3; }
};

// Checks a Mesh (index range, buffer shapes) and bakes its transform into its vertices.
// Throws std::invalid_argument naming the mesh.
MeshData prepare_mesh(const Mesh& mesh);

struct RayQuery {
  Vec3 origin;
  Vec3 direction;
  float tnear = 0;
  float tfar = INFINITY;
  float time = 0;
  bool coherent = false;  // camera rays
  // A ray leaving a fibre: hits on segment skip_segment of curves skip_curves are ignored, and
  // on its neighbours in the index buffer (the next segments of the strand) nearer than
  // skip_distance.
  int skip_curves = -1;
  uint32_t skip_segment = 0;
  float skip_distance = 0;
};

// Whether Embree can trace `ray`: origin and direction components within +-FLT_LARGE
// (1.844e18; NaN fails), tnear and tfar not NaN, time in [0, 1]. Embree asserts this
// (ray.valid()) and aborts otherwise; intersect() and occluded() check it first.
inline bool traceable(const RayQuery& ray) {
  constexpr float kLarge = 1.844e18f;
  const auto within = [](float v) { return std::abs(v) <= kLarge; };
  return within(ray.origin.x) && within(ray.origin.y) && within(ray.origin.z) &&
         within(ray.direction.x) && within(ray.direction.y) && within(ray.direction.z) &&
         ray.tnear == ray.tnear && ray.tfar == ray.tfar && ray.time >= 0 && ray.time <= 1;
}

struct RayHit {
  float t = 0;
  // Triangles: barycentrics of vertices 1 and 2. Curves: u along the segment, v across it in
  // [-1, 1] for flat curves (0 for round ones).
  float u = 0, v = 0;
  uint32_t primitive = 0;  // triangle, or curve segment
  int mesh = -1;      // per-frame mesh index, or the mesh index inside the instance's prototype
  int instance = -1;  // -1 for per-frame meshes
  int curves = -1;    // >= 0: the hit is on a curve segment of these Curves (mesh is -1)
  Vec3 ng;            // curves: Embree's Ng, not normalised (round: the surface normal)
};

// The Embree kernels every render uses unless told otherwise: "isa=avx2" on CPUs with AVX2 and
// FMA (every x86-64 CPU since 2013-2015), else "isa=sse4.2", else "isa=sse2". Embree would
// pick the widest the CPU has, and its AVX-512 and AVX2 kernels order and round intersections
// differently (a frame differs in ~20 % of its pixels' last bits): pinned, an AVX-512 node and
// an AVX2 node render the same bits. Explicit, it also overrides a stray .embree3 file.
std::string default_embree_config();

class EmbreeAccel {
 public:
  // `device_config` is passed to rtcNewDevice (e.g. "isa=avx2"); empty: default_embree_config().
  explicit EmbreeAccel(const std::string& device_config = {});
  ~EmbreeAccel();
  EmbreeAccel(const EmbreeAccel&) = delete;
  EmbreeAccel& operator=(const EmbreeAccel&) = delete;

  // Makes the BVHs for `scene`: prototypes not seen before are built, the top level rebuilt.
  void build(const Scene& scene);

  // A ray that is not traceable() misses (intersect) and is blocked (occluded).
  bool intersect(const RayQuery& ray, RayHit* hit) const;
  bool occluded(const RayQuery& ray) const;

  // The geometry of the last build().
  const MeshData& mesh(int instance, int mesh) const;
  const CurvesData& curves(int index) const;
  size_t curves_count() const;
  size_t frame_mesh_count() const;
  size_t instance_count() const;
  size_t prototype_mesh_count(int instance) const;
  const Mat4& instance_transform(int instance) const;
  int instance_prototype(int instance) const;

  // What the last build() holds: triangles (each instance's copies counted), strands and curve
  // segments.
  uint64_t triangle_count() const;
  uint64_t strand_count() const;
  uint64_t curve_segment_count() const;

  int prototype_builds() const;
  int refits() const;  // builds that refitted the last frame's top level instead of rebuilding

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Vertex position of a mesh at `time` in [0,1]: linear between the two nearest time steps,
// the same interpolation Embree uses.
Vec3 interpolate_step(const std::vector<std::vector<Vec3>>& steps, uint32_t vertex, float time);

}  // namespace liondance::render
