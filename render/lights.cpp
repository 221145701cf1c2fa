#include "render/lights.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/bsdf.h"
#include "render/limits.h"

namespace liondance::render {

RGB material_emission(const Material& material, Vec2 uv) {
  RGB e = material.emission * material.emissive_strength;
  if (material.emissive_texture && !e.is_black())
    e *= material.emissive_texture->colour(TextureLookup{uv, {}, {}});
  return e;
}

namespace {

// Spherical triangles (Arvo 1995, "Stratified sampling of spherical triangles"), in double:
// the unit directions from the shading point to a triangle light's vertices. Sampling by solid
// angle instead of area removes the 1/r^2 cos variation over lights that are large or near.
struct DVec3 {
  double x, y, z;
};
DVec3 dv(Vec3 v) {
  return {v.x, v.y, v.z};
}
DVec3 operator-(DVec3 a, DVec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
DVec3 operator+(DVec3 a, DVec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
DVec3 operator*(double s, DVec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
double ddot(DVec3 a, DVec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
DVec3 dcross(DVec3 a, DVec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
DVec3 dnormalize(DVec3 a) {
  return (1.0 / std::sqrt(ddot(a, a))) * a;
}

// Below this solid angle (sr) a triangle is sampled by area: the spherical formulas lose
// precision and the 1/r^2 cos factor is nearly constant over it anyway.
constexpr double kMinSphericalSolidAngle = 1e-4;

struct SphericalTriangle {
  DVec3 a, b, c;  // unit directions to the vertices
  double solid_angle = 0;
  bool usable = false;  // sample by solid angle

  SphericalTriangle(Vec3 p, const Vec3 v[3]) {
    const DVec3 pa = dv(v[0]) - dv(p), pb = dv(v[1]) - dv(p), pc = dv(v[2]) - dv(p);
    const double la = std::sqrt(ddot(pa, pa)), lb = std::sqrt(ddot(pb, pb)),
                 lc = std::sqrt(ddot(pc, pc));
    if (!(la > 0 && lb > 0 && lc > 0)) return;
    a = (1 / la) * pa, b = (1 / lb) * pb, c = (1 / lc) * pc;
    // Van Oosterom & Strackee: tan(omega / 2) = |a.(b x c)| / (1 + a.b + b.c + c.a).
    const double triple = std::abs(ddot(a, dcross(b, c)));
    solid_angle = 2 * std::atan2(triple, 1 + ddot(a, b) + ddot(b, c) + ddot(c, a));
    usable = std::isfinite(solid_angle) && solid_angle > kMinSphericalSolidAngle;
  }

  // Arvo's map from [0,1)^2 to a direction inside, uniform in solid angle.
  DVec3 sample(Vec2 u) const {
    auto tangent = [](DVec3 from, DVec3 to) { return dnormalize(to - ddot(to, from) * from); };
    auto angle = [](DVec3 t1, DVec3 t2) { return std::acos(std::clamp(ddot(t1, t2), -1.0, 1.0)); };
    const double alpha = angle(tangent(a, b), tangent(a, c));
    const double beta = angle(tangent(b, c), tangent(b, a));
    const double gamma = angle(tangent(c, a), tangent(c, b));
    const double area = alpha + beta + gamma - 3.14159265358979323846;
    const double area_hat = double(u.x) * area;
    const double s = std::sin(area_hat - alpha), t = std::cos(area_hat - alpha);
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    const double uu = t - ca, vv = s + sa * ddot(a, b);
    double q = ((vv * t - uu * s) * ca - vv) / ((vv * s + uu * t) * sa);
    q = std::clamp(q, -1.0, 1.0);
    const DVec3 c_hat = q * a + std::sqrt(std::max(0.0, 1 - q * q)) * tangent(a, c);
    const double z = 1 - double(u.y) * (1 - ddot(c_hat, b));
    return z * b + std::sqrt(std::max(0.0, 1 - z * z)) * tangent(b, c_hat);
  }
};

}  // namespace

SunLight SunLight::from(const Sun& sun) {
  SunLight light;
  if (!sun.enabled || sun.irradiance.is_black()) return light;
  if (!isfinite(sun.direction) || !sun.irradiance.is_finite() ||
      !std::isfinite(sun.angular_diameter_degrees))
    throw std::invalid_argument("sun: its direction, irradiance and size must be finite");
  const float len = length(sun.direction);
  if (!(len > 0) || !std::isfinite(len)) return light;
  const float half = 0.5f * std::clamp(sun.angular_diameter_degrees, 1e-3f, 90.0f) * kPi / 180;
  light.enabled = true;
  light.direction = sun.direction / len;
  light.cos_max = std::cos(half);
  // E = L * pi * sin^2(half) for a uniform disc seen head-on.
  const float s = std::sin(half);
  const double to_radiance = 1.0 / (double(kPi) * double(s) * double(s));
  const double brightest = double(sun.irradiance.max_abs_component()) * to_radiance;
  if (!(brightest <= kMaxRadiance)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "sun: an irradiance of %g over %g degrees is a radiance of %g, above the %g the "
                  "renderer represents",
                  double(sun.irradiance.max_abs_component()), double(sun.angular_diameter_degrees),
                  brightest, double(kMaxRadiance));
    throw std::invalid_argument(text);
  }
  light.radiance = sun.irradiance / (kPi * s * s);
  return light;
}

RGB SunLight::radiance_towards(Vec3 dir) const {
  if (!enabled || dot(dir, direction) < cos_max) return RGB(0.0f);
  return radiance;
}

LightSet::LightSet(const EmbreeAccel& accel, const std::vector<Material>& materials,
                   const std::function<int(int, int)>& material_of, const SunLight& sun,
                   const EnvironmentLight& environment)
    : accel_(accel), materials_(materials), sun_(sun), environment_(environment) {
  // In double: a bright emitter's power (radiance * area * 2 pi) may overflow a float.
  std::vector<double> power;
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};

  // Emissive triangles: power = mean emission * area * 2 pi (two-sided Lambertian emitter).
  const auto add_mesh = [&](int instance, int mesh) {
    const MeshData& data = accel_.mesh(instance, mesh);
    const int material = material_of(instance, mesh);
    const Material& m = materials_[size_t(material)];
    const double emission = (double(m.emission.r) + double(m.emission.g) + double(m.emission.b)) /
                            3 * double(m.emissive_strength);
    const bool emits = std::isfinite(emission) && emission > 0;
    offsets_.push_back(emits ? int(lights_.size()) : -1);
    // Scene bounds from the corners of each mesh's box at time 0 (cheap for many instances).
    Vec3 mlo{INFINITY, INFINITY, INFINITY}, mhi{-INFINITY, -INFINITY, -INFINITY};
    for (const Vec3& q : data.positions[0])
      if (isfinite(q)) mlo = min(mlo, q), mhi = max(mhi, q);
    if (mlo.x <= mhi.x)
      for (int c = 0; c < 8; ++c) {
        Vec3 q{c & 1 ? mhi.x : mlo.x, c & 2 ? mhi.y : mlo.y, c & 4 ? mhi.z : mlo.z};
        if (instance >= 0) q = accel_.instance_transform(instance).point(q);
        lo = min(lo, q), hi = max(hi, q);
      }
    if (!emits) return;
    for (uint32_t t = 0; t < data.triangle_count(); ++t) {
      Light light{Kind::kTriangle, instance, mesh, t, material};
      Vec3 p[3];
      Vec2 uv[3];
      triangle_at(light, 0, p, uv);
      const float area = 0.5f * length(cross(p[1] - p[0], p[2] - p[0]));
      lights_.push_back(light);
      power.push_back(std::isfinite(area) ? emission * double(area) * 2 * kPi : 0.0);
    }
  };
  for (size_t m = 0; m < accel_.frame_mesh_count(); ++m)
    add_mesh(-1, int(m));
  for (size_t i = 0; i < accel_.instance_count(); ++i) {
    instance_base_.push_back(offsets_.size());
    for (size_t m = 0; m < accel_.prototype_mesh_count(int(i)); ++m)
      add_mesh(int(i), int(m));
  }
  triangle_count_ = lights_.size();

  // Distant lights: power as if they lit a disc of the scene's bounding radius.
  const float radius = lo.x <= hi.x ? std::max(0.5f * length(hi - lo), 1e-3f) : 1.0f;
  const double disc = kPi * double(radius) * double(radius);
  if (sun_.enabled) {
    sun_index_ = int(lights_.size());
    lights_.push_back({Kind::kSun});
    const RGB& l = sun_.radiance;
    power.push_back((double(l.r) + double(l.g) + double(l.b)) / 3 * sun_.solid_angle() * disc);
  }
  if (environment_.active()) {
    environment_index_ = int(lights_.size());
    lights_.push_back({Kind::kEnvironment});
    power.push_back(double(environment_.mean_radiance()) * 4 * kPi * disc);
  }
  if (!lights_.empty()) select_ = Distribution1D(std::move(power));
}

void LightSet::triangle_at(const Light& light, float time, Vec3 p[3], Vec2 uv[3]) const {
  const MeshData& data = accel_.mesh(light.instance, light.mesh);
  for (int k = 0; k < 3; ++k) {
    const uint32_t v = data.indices[3 * size_t(light.primitive) + size_t(k)];
    p[k] = interpolate_step(data.positions, v, time);
    if (light.instance >= 0) p[k] = accel_.instance_transform(light.instance).point(p[k]);
    uv[k] = data.uvs.empty() ? Vec2{} : data.uvs[v];
  }
}

bool LightSet::sample(Vec3 p, float time, float u_select, Vec2 u, LightSample* out) const {
  if (lights_.empty()) return false;
  float select_pdf = 0;
  const size_t index = select_.sample_discrete(u_select, &select_pdf);
  if (!(select_pdf > 0)) return false;
  const Light& light = lights_[index];
  switch (light.kind) {
    case Kind::kSun: {
      const Vec3 local = sample_uniform_cone(u, sun_.cos_max);
      out->wi = normalize(Frame(sun_.direction).to_world(local));
      out->distance = INFINITY;
      out->radiance = sun_.radiance;
      out->pdf = select_pdf / sun_.solid_angle();
      return true;
    }
    case Kind::kEnvironment: {
      float pdf = 0;
      out->wi = environment_.sample(u, &pdf);
      out->distance = INFINITY;
      out->radiance = environment_.radiance(out->wi);
      out->pdf = select_pdf * pdf;
      return pdf > 0;
    }
    case Kind::kTriangle: {
      Vec3 v[3];
      Vec2 uv[3];
      triangle_at(light, time, v, uv);
      const Vec3 c = cross(v[1] - v[0], v[2] - v[0]);
      const float area = 0.5f * length(c);
      if (!(area > 0)) return false;
      const Vec3 n = c / (2 * area);
      const SphericalTriangle sphere(p, v);
      float b0, b1, b2;
      if (sphere.usable) {
        // Uniform in solid angle, then the point where that direction meets the plane.
        const DVec3 w = sphere.sample(u);
        const double denom = ddot(w, dv(n));
        const double tt = ddot(dv(v[0]) - dv(p), dv(n)) / denom;
        if (!(tt > 0) || !std::isfinite(tt)) return false;
        const DVec3 q = dv(p) + tt * w;
        // Barycentrics of q for the emission's uv.
        const DVec3 e1 = dv(v[1]) - dv(v[0]), e2 = dv(v[2]) - dv(v[0]), r = q - dv(v[0]);
        const double d11 = ddot(e1, e1), d12 = ddot(e1, e2), d22 = ddot(e2, e2);
        const double r1 = ddot(r, e1), r2 = ddot(r, e2), det = d11 * d22 - d12 * d12;
        b1 = float(std::clamp((d22 * r1 - d12 * r2) / det, 0.0, 1.0));
        b2 = float(std::clamp((d11 * r2 - d12 * r1) / det, 0.0, 1.0 - double(b1)));
        b0 = 1 - b1 - b2;
        out->wi = normalize(Vec3{float(w.x), float(w.y), float(w.z)});
        out->distance = float(tt);
        out->pdf = select_pdf / float(sphere.solid_angle);
      } else {
        // Uniform on the triangle (at the ray's time), converted to solid angle.
        const float su = std::sqrt(u.x);
        b1 = 1 - su, b2 = u.y * su, b0 = 1 - b1 - b2;
        const Vec3 q = v[0] * b0 + v[1] * b1 + v[2] * b2;
        const Vec3 d = q - p;
        const float dist2 = dot(d, d);
        if (!(dist2 > 0)) return false;
        const float dist = std::sqrt(dist2);
        out->wi = d / dist;
        const float cos_light = std::abs(dot(n, out->wi));
        if (!(cos_light > 0)) return false;
        out->distance = dist;
        out->pdf = select_pdf * dist2 / (cos_light * area);
      }
      if (!(std::abs(dot(n, out->wi)) > 0)) return false;
      const Vec2 tuv{uv[0].x * b0 + uv[1].x * b1 + uv[2].x * b2,
                     uv[0].y * b0 + uv[1].y * b1 + uv[2].y * b2};
      out->radiance = material_emission(materials_[size_t(light.material)], tuv);
      return std::isfinite(out->pdf) && out->pdf > 0;
    }
  }
  return false;
}

int LightSet::triangle_light(int instance, int mesh, uint32_t primitive) const {
  const size_t key = instance < 0 ? size_t(mesh) : instance_base_[size_t(instance)] + size_t(mesh);
  const int offset = offsets_[key];
  return offset < 0 ? -1 : offset + int(primitive);
}

float LightSet::triangle_pdf(int light, Vec3 p, Vec3 q, Vec3 n, float area, float time) const {
  // The same choice as sample(): by solid angle when the triangle is big enough from p.
  Vec3 v[3];
  Vec2 uv[3];
  triangle_at(lights_[size_t(light)], time, v, uv);
  const SphericalTriangle sphere(p, v);
  const float select = select_.discrete_probability(size_t(light));
  if (sphere.usable) return select / float(sphere.solid_angle);
  const Vec3 d = q - p;
  const float dist2 = dot(d, d);
  const float cos_light = std::abs(dot(n, d)) / std::sqrt(dist2);
  if (!(cos_light > 0) || !(area > 0)) return 0;
  return select * dist2 / (cos_light * area);
}

float LightSet::sun_pdf() const {
  if (sun_index_ < 0) return 0;
  return select_.discrete_probability(size_t(sun_index_)) / sun_.solid_angle();
}

float LightSet::environment_pdf(Vec3 dir) const {
  if (environment_index_ < 0) return 0;
  return select_.discrete_probability(size_t(environment_index_)) * environment_.pdf(dir);
}

}  // namespace liondance::render
