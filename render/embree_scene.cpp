#include "render/embree_scene.h"

#include <embree3/rtcore.h>

#include <map>
#include <mutex>
#include <stdexcept>

#include "render/embree_curves.h"

namespace liondance::render {

MeshData prepare_mesh(const Mesh& mesh) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("mesh '" + mesh.name + "': " + what);
  };
  if (mesh.positions.empty() || mesh.positions[0].empty()) fail("no vertices");
  const size_t n = mesh.positions[0].size();
  for (const auto& step : mesh.positions)
    if (step.size() != n) fail("time steps have different vertex counts");
  if (!mesh.normals.empty()) {
    if (mesh.normals.size() != mesh.positions.size() && mesh.normals.size() != 1)
      fail("normals need one step or as many steps as positions");
    for (const auto& step : mesh.normals)
      if (step.size() != n) fail("normal count differs from vertex count");
  }
  if (!mesh.uvs.empty() && mesh.uvs.size() != n) fail("uv count differs from vertex count");
  if (mesh.indices.size() % 3 != 0) fail("index count is not a multiple of 3");
  for (uint32_t i : mesh.indices)
    if (i >= n) fail("index " + std::to_string(i) + " out of range");
  if (mesh.positions.size() > 129) fail("more than 129 time steps");

  MeshData data;
  data.name = mesh.name;
  data.material = mesh.material;
  data.indices = mesh.indices;
  data.uvs = mesh.uvs;
  data.positions.resize(mesh.positions.size());
  for (size_t s = 0; s < mesh.positions.size(); ++s) {
    data.positions[s].reserve(n);
    for (const Vec3& p : mesh.positions[s])
      data.positions[s].push_back(mesh.transform.point(p));
  }
  if (!mesh.normals.empty()) {
    const Mat4 normal_matrix = mesh.transform.inverse().transpose();
    // Expand a single normal step to every position step so lookups stay uniform.
    data.normals.resize(mesh.positions.size());
    for (size_t s = 0; s < mesh.positions.size(); ++s) {
      const auto& src = mesh.normals[mesh.normals.size() == 1 ? 0 : s];
      data.normals[s].reserve(n);
      for (const Vec3& v : src) {
        const Vec3 t = normal_matrix.vector(v);
        const float len = length(t);
        data.normals[s].push_back(len > 0 ? t / len : Vec3{0, 0, 0});
      }
    }
  }
  return data;
}

Vec3 interpolate_step(const std::vector<std::vector<Vec3>>& steps, uint32_t vertex, float time) {
  if (steps.size() == 1) return steps[0][vertex];
  const float f = std::clamp(time, 0.0f, 1.0f) * float(steps.size() - 1);
  const size_t s0 = std::min(size_t(f), steps.size() - 2);
  const float w = f - float(s0);
  return steps[s0][vertex] * (1 - w) + steps[s0 + 1][vertex] * w;
}

namespace {

struct ErrorLog {
  std::mutex mutex;
  std::string first;
};

void on_error(void* user, RTCError code, const char* message) {
  auto* log = static_cast<ErrorLog*>(user);
  std::lock_guard lock(log->mutex);
  if (log->first.empty())
    log->first = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

// Copies a mesh into a new Embree triangle geometry (one vertex buffer per time step).
RTCGeometry make_geometry(RTCDevice device, const MeshData& mesh, RTCBuildQuality quality) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  const unsigned steps = unsigned(mesh.positions.size());
  rtcSetGeometryTimeStepCount(geom, steps);
  for (unsigned s = 0; s < steps; ++s) {
    const auto& src = mesh.positions[s];
    auto* dst = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, s, RTC_FORMAT_FLOAT3, 3 * sizeof(float), src.size()));
    for (size_t i = 0; i < src.size(); ++i) {
      dst[3 * i] = src[i].x;
      dst[3 * i + 1] = src[i].y;
      dst[3 * i + 2] = src[i].z;
    }
  }
  auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                                                             mesh.triangle_count()));
  std::copy(mesh.indices.begin(), mesh.indices.end(), idx);
  rtcSetGeometryBuildQuality(geom, quality);
  rtcCommitGeometry(geom);
  return geom;
}

struct CachedPrototype {
  std::weak_ptr<const Prototype> source;
  uint64_t build_id = 0;  // unique per build: cache entries (and addresses) can be reused
  RTCScene scene = nullptr;
  std::vector<MeshData> meshes;
};

}  // namespace

struct EmbreeAccel::Impl {
  ErrorLog errors;
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::map<const Prototype*, CachedPrototype> prototypes;
  int prototype_builds = 0;

  // The last build's view of the scene.
  std::vector<MeshData> frame_meshes;
  struct Placed {
    const CachedPrototype* prototype;
    uint64_t build_id;
    Mat4 transform;
    int index;
  };
  std::vector<Placed> instances;
  // Top-level geometry id -> per-frame mesh index (>= 0) or -(instance index) - 1, or for
  // curves kCurvesId - curves index.
  static constexpr int kCurvesId = -(1 << 30);
  std::vector<int> top_ids;
  std::vector<CurvesData> frame_curves;
  std::vector<unsigned> curves_geometry;  // curves index -> top-level id (invalid: no segments)

  int refits = 0;

  bool can_refit(const Scene& scene, const std::vector<const CachedPrototype*>& built,
                 const std::vector<CurvesData>& curves) const {
    if (scene.meshes.size() != frame_meshes.size() || scene.instances.size() != instances.size())
      return false;
    if (curves.size() != frame_curves.size()) return false;
    for (size_t i = 0; i < curves.size(); ++i) {
      const CurvesData& c = curves[i];
      const CurvesData& old = frame_curves[i];
      if (c.basis != old.basis || c.points.size() != old.points.size() ||
          c.points[0].size() != old.points[0].size() || c.segments != old.segments)
        return false;
    }
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
      const Mesh& m = scene.meshes[i];
      const MeshData& old = frame_meshes[i];
      if (m.positions.size() != old.positions.size() || m.positions.empty() ||
          m.positions[0].size() != old.positions[0].size() || m.indices != old.indices)
        return false;
    }
    for (size_t k = 0; k < scene.instances.size(); ++k) {
      const int p = scene.instances[k].prototype;
      if (p < 0 || size_t(p) >= built.size() ||
          built[size_t(p)]->build_id != instances[k].build_id || p != instances[k].index)
        return false;
    }
    return true;
  }

  void check(const char* during) {
    std::lock_guard lock(errors.mutex);
    if (!errors.first.empty()) {
      std::string message = std::string(during) + ": " + errors.first;
      errors.first.clear();
      throw std::runtime_error(message);
    }
  }

  const CachedPrototype& prototype(const std::shared_ptr<const Prototype>& p) {
    auto it = prototypes.find(p.get());
    if (it != prototypes.end() && it->second.source.lock() == p) return it->second;
    if (it != prototypes.end()) {
      rtcReleaseScene(it->second.scene);
      prototypes.erase(it);
    }
    CachedPrototype cached;
    cached.source = p;
    cached.build_id = ++prototype_builds;
    cached.scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(cached.scene, RTC_BUILD_QUALITY_HIGH);
    for (const Mesh& m : p->meshes) {
      cached.meshes.push_back(prepare_mesh(m));
      RTCGeometry geom = make_geometry(device, cached.meshes.back(), RTC_BUILD_QUALITY_HIGH);
      rtcAttachGeometryByID(cached.scene, geom, unsigned(cached.meshes.size() - 1));
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(cached.scene);
    check("building prototype");
    return prototypes.emplace(p.get(), std::move(cached)).first->second;
  }
};

std::string default_embree_config() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return "isa=avx2";
  if (__builtin_cpu_supports("sse4.2")) return "isa=sse4.2";
  return "isa=sse2";
}

EmbreeAccel::EmbreeAccel(const std::string& device_config) : impl_(std::make_unique<Impl>()) {
  const std::string config =
      "verbose=0," + (device_config.empty() ? default_embree_config() : device_config);
  impl_->device = rtcNewDevice(config.c_str());
  if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
  rtcSetDeviceErrorFunction(impl_->device, on_error, &impl_->errors);
}

EmbreeAccel::~EmbreeAccel() {
  if (impl_->top) rtcReleaseScene(impl_->top);
  for (auto& [key, cached] : impl_->prototypes)
    rtcReleaseScene(cached.scene);
  rtcReleaseDevice(impl_->device);
}

void EmbreeAccel::build(const Scene& scene) {
  Impl& d = *impl_;
  // Prototypes: drop the cache entries whose Prototype is gone, build the new ones.
  for (auto it = d.prototypes.begin(); it != d.prototypes.end();) {
    if (it->second.source.expired()) {
      rtcReleaseScene(it->second.scene);
      it = d.prototypes.erase(it);
    } else {
      ++it;
    }
  }
  std::vector<const CachedPrototype*> built;
  for (const auto& p : scene.prototypes) {
    if (!p) throw std::invalid_argument("scene: null prototype");
    built.push_back(&d.prototype(p));
  }

  // Same topology as the last frame (meshes with the same triangles and step counts, instances
  // of the same prototypes): update the vertices and transforms and refit.
  std::vector<CurvesData> curves;
  curves.reserve(scene.curves.size());
  for (const Curves& c : scene.curves)
    curves.push_back(prepare_curves(c));

  if (d.top && d.can_refit(scene, built, curves)) {
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
      MeshData data = prepare_mesh(scene.meshes[i]);
      RTCGeometry geom = rtcGetGeometry(d.top, unsigned(i));
      for (unsigned step = 0; step < data.positions.size(); ++step) {
        auto* dst =
            static_cast<float*>(rtcGetGeometryBufferData(geom, RTC_BUFFER_TYPE_VERTEX, step));
        for (size_t v = 0; v < data.positions[step].size(); ++v) {
          dst[3 * v] = data.positions[step][v].x;
          dst[3 * v + 1] = data.positions[step][v].y;
          dst[3 * v + 2] = data.positions[step][v].z;
        }
        rtcUpdateGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, step);
      }
      rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_REFIT);
      rtcCommitGeometry(geom);
      d.frame_meshes[i] = std::move(data);
    }
    for (size_t k = 0; k < scene.instances.size(); ++k) {
      RTCGeometry geom = rtcGetGeometry(d.top, unsigned(scene.meshes.size() + k));
      rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_ROW_MAJOR,
                              &scene.instances[k].transform.m[0][0]);
      rtcCommitGeometry(geom);
      d.instances[k].transform = scene.instances[k].transform;
    }
    for (size_t i = 0; i < curves.size(); ++i) {
      if (d.curves_geometry[i] != RTC_INVALID_GEOMETRY_ID) {
        RTCGeometry geom = rtcGetGeometry(d.top, d.curves_geometry[i]);
        // The new points are shared; moving them into frame_curves keeps their storage
        for (unsigned step = 0; step < curves[i].points.size(); ++step)
          share_curve_points(geom, step, curves[i].points[step]);
        rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_REFIT);
        rtcCommitGeometry(geom);
      }
      d.frame_curves[i] = std::move(curves[i]);
    }
    rtcCommitScene(d.top);
    d.check("refitting the frame's BVH");
    ++d.refits;
    return;
  }

  // The top level: per-frame meshes and instances, rebuilt.
  if (d.top) rtcReleaseScene(d.top);
  d.top = rtcNewScene(d.device);
  rtcSetSceneFlags(d.top, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(d.top, RTC_BUILD_QUALITY_LOW);
  d.frame_meshes.clear();
  d.frame_curves.clear();
  d.instances.clear();
  d.top_ids.clear();
  for (const Mesh& m : scene.meshes) {
    d.frame_meshes.push_back(prepare_mesh(m));
    RTCGeometry geom = make_geometry(d.device, d.frame_meshes.back(), RTC_BUILD_QUALITY_LOW);
    rtcAttachGeometryByID(d.top, geom, unsigned(d.top_ids.size()));
    rtcReleaseGeometry(geom);
    d.top_ids.push_back(int(d.frame_meshes.size() - 1));
  }
  for (const Instance& inst : scene.instances) {
    if (inst.prototype < 0 || size_t(inst.prototype) >= built.size())
      throw std::invalid_argument("instance refers to prototype " + std::to_string(inst.prototype) +
                                  ", which does not exist");
    const int index = int(d.instances.size());
    const CachedPrototype* prototype = built[size_t(inst.prototype)];
    d.instances.push_back({prototype, prototype->build_id, inst.transform, inst.prototype});
    RTCGeometry geom = rtcNewGeometry(d.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geom, d.instances.back().prototype->scene);
    // Mat4's first three rows are exactly Embree's 3x4 row-major layout.
    rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, &inst.transform.m[0][0]);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(d.top, geom, unsigned(d.top_ids.size()));
    rtcReleaseGeometry(geom);
    d.top_ids.push_back(-index - 1);
  }
  d.frame_curves = std::move(curves);
  d.curves_geometry.clear();
  for (size_t i = 0; i < d.frame_curves.size(); ++i) {
    if (d.frame_curves[i].segments.empty()) {
      d.curves_geometry.push_back(RTC_INVALID_GEOMETRY_ID);
      continue;
    }
    RTCGeometry geom = make_curve_geometry(d.device, d.frame_curves[i], RTC_BUILD_QUALITY_LOW);
    const unsigned id = unsigned(d.top_ids.size());
    rtcAttachGeometryByID(d.top, geom, id);
    rtcReleaseGeometry(geom);
    d.curves_geometry.push_back(id);
    d.top_ids.push_back(Impl::kCurvesId - int(i));
  }
  rtcCommitScene(d.top);
  d.check("building the frame's BVH");
}

namespace {

void init_context(const RayQuery& ray, const std::vector<unsigned>& curves_geometry,
                  SkipContext* skip) {
  rtcInitIntersectContext(&skip->context);
  skip->context.flags =
      ray.coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  if (ray.skip_curves >= 0 && size_t(ray.skip_curves) < curves_geometry.size()) {
    skip->geometry = curves_geometry[size_t(ray.skip_curves)];
    skip->segment = ray.skip_segment;
    skip->distance = ray.skip_distance;
  }
}

}  // namespace

bool EmbreeAccel::intersect(const RayQuery& ray, RayHit* hit) const {
  if (!traceable(ray)) return false;
  SkipContext context;
  init_context(ray, impl_->curves_geometry, &context);
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x;
  rh.ray.dir_y = ray.direction.y;
  rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = ray.tnear;
  rh.ray.tfar = ray.tfar;
  rh.ray.time = ray.time;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->top, &context.context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit->t = rh.ray.tfar;
  hit->u = rh.hit.u;
  hit->v = rh.hit.v;
  hit->primitive = rh.hit.primID;
  hit->curves = -1;
  if (rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) {
    hit->instance = -impl_->top_ids[rh.hit.instID[0]] - 1;
    hit->mesh = int(rh.hit.geomID);
  } else if (const int id = impl_->top_ids[rh.hit.geomID]; id <= Impl::kCurvesId) {
    hit->instance = -1;
    hit->mesh = -1;
    hit->curves = Impl::kCurvesId - id;
    hit->ng = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
  } else {
    hit->instance = -1;
    hit->mesh = id;
  }
  return true;
}

bool EmbreeAccel::occluded(const RayQuery& ray) const {
  if (!traceable(ray)) return true;
  SkipContext context;
  init_context(ray, impl_->curves_geometry, &context);
  RTCRay r;
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.tnear = ray.tnear;
  r.tfar = ray.tfar;
  r.time = ray.time;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(impl_->top, &context.context, &r);
  return r.tfar < 0;  // Embree sets tfar to -inf on a hit
}

const MeshData& EmbreeAccel::mesh(int instance, int mesh) const {
  if (instance < 0) return impl_->frame_meshes[size_t(mesh)];
  return impl_->instances[size_t(instance)].prototype->meshes[size_t(mesh)];
}

const CurvesData& EmbreeAccel::curves(int index) const {
  return impl_->frame_curves[size_t(index)];
}
size_t EmbreeAccel::curves_count() const {
  return impl_->frame_curves.size();
}
uint64_t EmbreeAccel::triangle_count() const {
  uint64_t n = 0;
  for (const MeshData& m : impl_->frame_meshes)
    n += m.triangle_count();
  for (const auto& placed : impl_->instances)
    for (const MeshData& m : placed.prototype->meshes)
      n += m.triangle_count();
  return n;
}
uint64_t EmbreeAccel::strand_count() const {
  uint64_t n = 0;
  for (const CurvesData& c : impl_->frame_curves)
    n += c.strand_count;
  return n;
}
uint64_t EmbreeAccel::curve_segment_count() const {
  uint64_t n = 0;
  for (const CurvesData& c : impl_->frame_curves)
    n += c.segments.size();
  return n;
}
size_t EmbreeAccel::frame_mesh_count() const {
  return impl_->frame_meshes.size();
}
size_t EmbreeAccel::instance_count() const {
  return impl_->instances.size();
}
size_t EmbreeAccel::prototype_mesh_count(int instance) const {
  return impl_->instances[size_t(instance)].prototype->meshes.size();
}
const Mat4& EmbreeAccel::instance_transform(int instance) const {
  return impl_->instances[size_t(instance)].transform;
}
int EmbreeAccel::instance_prototype(int instance) const {
  return impl_->instances[size_t(instance)].index;
}
int EmbreeAccel::prototype_builds() const {
  return impl_->prototype_builds;
}
int EmbreeAccel::refits() const {
  return impl_->refits;
}

}  // namespace liondance::render
