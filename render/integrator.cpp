#include "render/integrator.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "render/hair_bsdf.h"
#include "render/limits.h"

namespace liondance::render {

namespace {

// Throws unless the material's numbers are finite and its emission within kMaxRadiance.
void check_material(const Material& m) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("material '" + m.name + "': " + what);
  };
  for (float v : {m.metallic, m.roughness, m.specular, m.emissive_strength, m.sheen_roughness,
                  m.normal_scale})
    if (!std::isfinite(v)) fail("a factor is not finite");
  for (const RGB& c : {m.base_colour, m.emission, m.sheen_colour})
    if (!c.is_finite()) fail("a colour is not finite");
  const Material::Hair& h = m.hair;
  for (float v : {h.melanin, h.pheomelanin, h.longitudinal_roughness, h.azimuthal_roughness,
                  h.cuticle_tilt_degrees, h.ior})
    if (!std::isfinite(v)) fail("a hair parameter is not finite");
  if (h.melanin < 0 || h.pheomelanin < 0) fail("hair melanin concentrations must be >= 0");
  if (h.longitudinal_roughness < 0 || h.longitudinal_roughness > 1 || h.azimuthal_roughness < 0 ||
      h.azimuthal_roughness > 1)
    fail("hair roughnesses must be in [0, 1]");
  if (h.ior < 1) fail("hair ior must be >= 1");
  if (!h.dye.is_finite() || h.dye.r < 0 || h.dye.g < 0 || h.dye.b < 0 ||
      h.dye.max_component() > 1.001f)
    fail("hair dye must be in [0, 1]");
  const double emitted = double(m.emission.max_abs_component()) * std::abs(m.emissive_strength);
  if (!(emitted <= kMaxRadiance)) {
    char text[160];
    std::snprintf(text, sizeof text, "an emission of %g is above the %g the renderer represents",
                  emitted, double(kMaxRadiance));
    fail(text);
  }
}

}  // namespace

FrameContext::FrameContext(const Scene& scene, const RenderSettings& s, const EmbreeAccel& a)
    : accel(a),
      settings(s),
      materials(scene.materials),
      camera(scene.camera, s.width, s.height),
      sun(SunLight::from(scene.sun)),
      environment(scene.environment, scene.sun) {
  for (const Material& m : materials)
    check_material(m);
  // Material names -> indices; meshes without one get the default grey at the end.
  std::map<std::string, int> by_name;
  for (size_t i = 0; i < materials.size(); ++i)
    by_name.emplace(materials[i].name, int(i));
  Material grey;
  grey.name = "(default)";
  materials.push_back(grey);
  const int fallback = int(materials.size() - 1);
  const auto resolve_name = [&](const std::string& what, const std::string& name,
                                const std::string& material) {
    if (material.empty()) return fallback;
    const auto it = by_name.find(material);
    if (it == by_name.end())
      throw std::invalid_argument(what + " '" + name + "' uses material '" + material +
                                  "', which the scene does not define");
    return it->second;
  };
  const auto resolve = [&](const Mesh& mesh) {
    return resolve_name("mesh", mesh.name, mesh.material);
  };
  for (const Mesh& mesh : scene.meshes)
    frame_mesh_material.push_back(resolve(mesh));
  for (const Curves& c : scene.curves)
    curves_material.push_back(resolve_name("curves", c.name, c.material));
  for (const auto& prototype : scene.prototypes) {
    prototype_mesh_material.emplace_back();
    for (const Mesh& mesh : prototype->meshes)
      prototype_mesh_material.back().push_back(resolve(mesh));
  }
  for (size_t i = 0; i < accel.instance_count(); ++i)
    instance_normal_matrix.push_back(accel.instance_transform(int(i)).inverse().transpose());
  lights = std::make_unique<LightSet>(
      accel, materials, [this](int instance, int mesh) { return material_of(instance, mesh); }, sun,
      environment);
}

int FrameContext::material_of(int instance, int mesh) const {
  if (instance < 0) return frame_mesh_material[size_t(mesh)];
  return prototype_mesh_material[size_t(accel.instance_prototype(instance))][size_t(mesh)];
}

namespace {

// The geometry at a ray hit, in world space.
struct Surface {
  Vec3 p;
  Vec3 ng;  // unit geometric normal, facing the incoming ray
  Vec3 ns;  // unit shading normal, on the same side as ng
  Vec3 dpdu;
  Vec2 uv;
  float area = 0;  // of the triangle at this time (for light pdfs)
  int material = 0;
  int light = -1;
};

Surface make_surface(const FrameContext& frame, const RayQuery& ray, const RayHit& hit) {
  const MeshData& mesh = frame.accel.mesh(hit.instance, hit.mesh);
  Surface s;
  uint32_t idx[3];
  Vec3 p[3];
  for (int k = 0; k < 3; ++k) {
    idx[k] = mesh.indices[3 * size_t(hit.primitive) + size_t(k)];
    p[k] = interpolate_step(mesh.positions, idx[k], ray.time);
    if (hit.instance >= 0) p[k] = frame.accel.instance_transform(hit.instance).point(p[k]);
  }
  const float b1 = hit.u, b2 = hit.v, b0 = 1 - b1 - b2;
  s.p = p[0] * b0 + p[1] * b1 + p[2] * b2;
  const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const Vec3 c = cross(e1, e2);
  s.area = 0.5f * length(c);
  s.ng = c / (2 * s.area);
  if (!isfinite(s.ng)) s.ng = -ray.direction;
  const bool back = dot(s.ng, ray.direction) > 0;
  if (back) s.ng = -s.ng;

  s.ns = s.ng;
  if (!mesh.normals.empty()) {
    Vec3 n = interpolate_step(mesh.normals, idx[0], ray.time) * b0 +
             interpolate_step(mesh.normals, idx[1], ray.time) * b1 +
             interpolate_step(mesh.normals, idx[2], ray.time) * b2;
    if (hit.instance >= 0) n = frame.instance_normal_matrix[size_t(hit.instance)].vector(n);
    const float len = length(n);
    if (len > 0 && std::isfinite(len)) {
      n = n / len;
      s.ns = dot(n, s.ng) < 0 ? -n : n;
    }
  }
  if (!mesh.uvs.empty()) {
    const Vec2 t0 = mesh.uvs[idx[0]], t1 = mesh.uvs[idx[1]], t2 = mesh.uvs[idx[2]];
    s.uv = {t0.x * b0 + t1.x * b1 + t2.x * b2, t0.y * b0 + t1.y * b1 + t2.y * b2};
    const float du1 = t1.x - t0.x, dv1 = t1.y - t0.y, du2 = t2.x - t0.x, dv2 = t2.y - t0.y;
    const float det = du1 * dv2 - dv1 * du2;
    if (std::abs(det) > 1e-12f) s.dpdu = (e1 * dv2 - e2 * dv1) / det;
  } else {
    s.uv = {b1, b2};
  }
  s.material = frame.material_of(hit.instance, hit.mesh);
  s.light = frame.lights->triangle_light(hit.instance, hit.mesh, hit.primitive);
  return s;
}

// Material parameters at a surface point after textures.
BsdfParams shade(const Material& m, const TextureLookup& lookup, Surface* s) {
  BsdfParams p;
  p.base_colour = m.base_colour;
  if (m.base_colour_texture) p.base_colour *= m.base_colour_texture->colour(lookup);
  p.metallic = m.metallic;
  p.roughness = m.roughness;
  if (m.metallic_roughness_texture) {
    const RGB mr = m.metallic_roughness_texture->colour(lookup);
    p.roughness *= mr.g;
    p.metallic *= mr.b;
  }
  p.specular = m.specular;
  p.sheen_colour = m.sheen_colour;
  p.sheen_roughness = m.sheen_roughness;
  if (m.normal_texture && length(s->dpdu) > 0) {
    // Tangent-space normal map (glTF: +Y of the map along the bitangent).
    const RGB t = m.normal_texture->colour(lookup);
    const Vec3 local{(2 * t.r - 1) * m.normal_scale, (2 * t.g - 1) * m.normal_scale, 2 * t.b - 1};
    const Frame f(s->ns, s->dpdu);
    const Vec3 n = f.to_world(local);
    const float len = length(n);
    if (len > 0 && std::isfinite(len) && dot(n, s->ng) > 0) s->ns = n / len;
  }
  return p;
}

Vec3 offset_origin(Vec3 p, Vec3 n) {
  const float scale = std::max({1.0f, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return p + n * (1e-4f * scale);
}

// A fibre at a ray hit, in world space, and its hair BSDF's parameters.
struct Fibre {
  Vec3 p;
  Frame frame;  // s: along the fibre, n: towards wo across it, t = n x s (h is measured on t)
  Vec3 normal;  // the tube's normal facing wo (round), the ribbon's facing wo (flat): an AOV
  float radius = 0;
  HairParams params;
  RGB colour;  // the fibre's colour, for the albedo AOV
};

Fibre make_fibre(const FrameContext& frame, const RayQuery& ray, const RayHit& hit) {
  const CurvesData& curves = frame.accel.curves(hit.curves);
  const CurvePointAt at = evaluate_curve(curves, hit.primitive, hit.u, ray.time);
  Fibre f;
  f.p = ray.origin + ray.direction * hit.t;
  f.radius = at.radius;
  const Vec3 wo = normalize(-ray.direction);
  Vec3 tangent = normalize(at.tangent);
  if (!isfinite(tangent)) tangent = Frame(wo).s;
  // The hair frame: x along the fibre, z the part of wo across it
  Vec3 across = wo - tangent * dot(wo, tangent);
  const float across_length = length(across);
  across = across_length > 1e-6f ? across / across_length : Frame(tangent).s;
  f.frame.s = tangent;
  f.frame.n = across;
  f.frame.t = cross(across, tangent);

  // h: where the ray crossed the fibre, from the round tube's normal, or the ribbon's offset
  float h = 0;
  f.normal = across;
  if (!basis_is_flat(curves.basis)) {
    Vec3 n = normalize(hit.ng);
    if (isfinite(n)) {
      if (dot(n, wo) < 0) n = -n;
      f.normal = n;
      const Vec3 n_across = n - tangent * dot(n, tangent);
      const float len = length(n_across);
      if (len > 0) h = dot(n_across, f.frame.t) / len;
    }
  } else if (at.radius > 0) {
    h = dot(f.p - at.position, f.frame.t) / at.radius;
  }

  const Material::Hair& m = frame.materials[size_t(frame.curves_material[size_t(hit.curves)])].hair;
  const RGB dye =
      curves.colours.empty() ? m.dye : curves.colours[curves.segment_strand[hit.primitive]];
  f.params.h = std::clamp(h, -1.0f, 1.0f);
  f.params.eta = m.ior;
  f.params.beta_m = m.longitudinal_roughness;
  f.params.beta_n = m.azimuthal_roughness;
  f.params.alpha_degrees = m.cuticle_tilt_degrees;
  f.params.sigma_a = hair_sigma_a_from_melanin(m.melanin, m.pheomelanin) +
                     hair_sigma_a_from_colour(dye, m.azimuthal_roughness);
  f.colour = hair_colour_from_sigma_a(f.params.sigma_a, m.azimuthal_roughness);
  return f;
}

}  // namespace

PathSample trace_path(const FrameContext& frame, Sampler& sampler, const CameraRay& camera_ray) {
  const RenderSettings& settings = frame.settings;
  const LightSet& lights = *frame.lights;
  const bool nee = settings.next_event_estimation && !lights.empty();
  PathSample out;
  RGB beta(1.0f);
  float prev_pdf = 0;  // BSDF density of the direction that led here
  Vec3 prev_p;
  float path_length = 0;
  int diffuse_bounces = 0, glossy_bounces = 0, hair_bounces = 0;
  RayQuery ray{camera_ray.origin, camera_ray.direction, 0, INFINITY, camera_ray.time, true};

  for (int bounce = 0;; ++bounce) {
    // Find the next path vertex; a ray Embree cannot trace spoils the sample (dropped, counted)
    if (!traceable(ray)) {
      out.radiance = RGB(NAN);
      break;
    }
    RayHit hit;
    ++out.rays;
    if (!frame.accel.intersect(ray, &hit)) {
      // Escaped: environment and sun, MIS-weighted against light sampling after a bounce
      if (bounce == 0 && settings.transparent_background) break;
      const RGB env = frame.environment.radiance(ray.direction);
      const RGB sun = frame.sun.radiance_towards(ray.direction);
      if (bounce == 0 || !nee) {
        out.radiance += beta * (env + sun);
      } else {
        if (!env.is_black())
          out.radiance +=
              beta * env * power_heuristic(prev_pdf, lights.environment_pdf(ray.direction));
        if (!sun.is_black())
          out.radiance += beta * sun * power_heuristic(prev_pdf, lights.sun_pdf());
      }
      break;
    }
    if (hit.curves >= 0) {
      // A fibre: the hair BSDF in the fibre's frame; it reflects and transmits, so there is no
      // hemisphere test, and rays leaving it skip its own segment instead of an offset
      path_length += hit.t;
      const Fibre fibre = make_fibre(frame, ray, hit);
      if (bounce == 0) {
        out.hit = true;
        out.albedo = fibre.colour;
        out.normal = fibre.normal;
        out.position = fibre.p;
        out.depth = dot(fibre.p - frame.camera.position(), frame.camera.forward());
      }
      if (bounce >= settings.max_bounces) break;
      const HairBsdf hair(fibre.params);
      const Vec3 wo = fibre.frame.to_local(normalize(-ray.direction));
      RayQuery leaving{fibre.p, {}, 0, INFINITY, ray.time, false};
      leaving.skip_curves = hit.curves;
      leaving.skip_segment = hit.primitive;
      leaving.skip_distance = 4 * fibre.radius;

      // Next-event estimation, as for surfaces
      if (nee) {
        const Sample4 l = sampler.get4d();
        LightSample ls;
        if (lights.sample(fibre.p, ray.time, l.v[2], {l.v[0], l.v[1]}, &ls) &&
            !ls.radiance.is_black()) {
          const Vec3 wi = fibre.frame.to_local(ls.wi);
          float hair_pdf = 0;
          const RGB f = hair.eval(wo, wi, &hair_pdf);
          if (!f.is_black()) {
            RayQuery shadow = leaving;
            shadow.direction = ls.wi;
            shadow.tfar = std::isinf(ls.distance) ? INFINITY : ls.distance * (1 - 1e-4f);
            ++out.rays;
            if (!frame.accel.occluded(shadow)) {
              const float w = power_heuristic(ls.pdf, hair_pdf);
              out.radiance += beta * f * ls.radiance * (w / ls.pdf);
            }
          }
        }
      }

      // Sample the hair BSDF for the next direction
      const Sample4 b = sampler.get4d();
      HairSample hs;
      if (!hair.sample(wo, b.v[2], {b.v[0], b.v[1]}, &hs)) break;
      if (++hair_bounces > settings.max_hair_bounces) break;
      beta *= hs.f / hs.pdf;
      prev_pdf = hs.pdf;
      prev_p = fibre.p;
      if (bounce + 1 >= settings.russian_roulette_depth) {
        const float q = std::min(0.95f, beta.max_component());
        if (!(b.v[3] < q)) break;
        beta = beta / q;
      }
      leaving.direction = normalize(fibre.frame.to_world(hs.wi));
      ray = leaving;
      continue;
    }
    Surface s = make_surface(frame, ray, hit);
    path_length += hit.t;
    const Material& material = frame.materials[size_t(s.material)];

    // Ray-cone footprint for texture filtering: spread angle times distance travelled
    TextureLookup lookup{s.uv, {}, {}};
    if (length(s.dpdu) > 0) {
      const float width = frame.camera.pixel_spread() * path_length;
      const float du = width / length(s.dpdu);
      lookup.duv_dx = {du, 0};
      lookup.duv_dy = {0, du};
    }
    const BsdfParams params = shade(material, lookup, &s);
    if (bounce == 0) {
      out.hit = true;
      out.albedo = params.base_colour;
      out.normal = s.ns;
      out.position = s.p;
      out.depth = dot(s.p - frame.camera.position(), frame.camera.forward());
    }

    // Emission (two-sided), MIS-weighted after a bounce
    const RGB emitted = material_emission(material, s.uv);
    if (!emitted.is_black()) {
      if (bounce == 0 || !nee || s.light < 0) {
        out.radiance += beta * emitted;
      } else {
        const float light_pdf = lights.triangle_pdf(s.light, prev_p, s.p, s.ng, s.area, ray.time);
        out.radiance += beta * emitted * power_heuristic(prev_pdf, light_pdf);
      }
    }
    if (bounce >= settings.max_bounces) break;

    // The BSDF in the shading frame; fall back to the geometric normal if wo is below it
    const Vec3 wo_world = -ray.direction;
    Frame shading(s.ns);
    Vec3 wo = shading.to_local(wo_world);
    if (wo.z <= 1e-6f) {
      shading = Frame(s.ng);
      wo = shading.to_local(wo_world);
    }
    const Bsdf bsdf(params);
    const Vec3 origin = offset_origin(s.p, s.ng);

    // Next-event estimation: one light sample, MIS-weighted against BSDF sampling
    if (nee) {
      // One 4D point: the light's choice stratified jointly with the point on it (dims 0-1
      // of a Sobol point are a (0,2)-sequence, dim 2 picks the light), as Cycles does.
      const Sample4 l = sampler.get4d();
      const float u_select = l.v[2];
      const Vec2 u_light{l.v[0], l.v[1]};
      LightSample ls;
      if (lights.sample(origin, ray.time, u_select, u_light, &ls) && !ls.radiance.is_black() &&
          dot(ls.wi, s.ng) > 0) {
        const Vec3 wi = shading.to_local(ls.wi);
        const RGB f = bsdf.eval(wo, wi);
        if (!f.is_black()) {
          const float tfar = std::isinf(ls.distance) ? INFINITY : ls.distance * (1 - 1e-4f);
          ++out.rays;
          if (!frame.accel.occluded({origin, ls.wi, 0, tfar, ray.time, false})) {
            const float w = power_heuristic(ls.pdf, bsdf.pdf(wo, wi));
            out.radiance += beta * f * ls.radiance * (wi.z * w / ls.pdf);
          }
        }
      }
    }

    // Sample the BSDF for the next direction
    const Sample4 b = sampler.get4d();
    const float u_lobe = b.v[2];
    const Vec2 u_dir{b.v[0], b.v[1]};
    BsdfSample bs;
    if (!bsdf.sample(wo, u_lobe, u_dir, &bs)) break;
    const Vec3 wi_world = shading.to_world(bs.wi);
    if (dot(wi_world, s.ng) <= 0) break;
    if (bs.glossy ? ++glossy_bounces > settings.max_glossy_bounces
                  : ++diffuse_bounces > settings.max_diffuse_bounces)
      break;
    beta *= bs.f * (bs.wi.z / bs.pdf);
    prev_pdf = bs.pdf;
    prev_p = s.p;

    // Russian roulette
    if (bounce + 1 >= settings.russian_roulette_depth) {
      const float q = std::min(0.95f, beta.max_component());
      const float u_rr = b.v[3];
      if (!(u_rr < q)) break;
      beta = beta / q;
    }
    ray = {origin, normalize(wi_world), 0, INFINITY, ray.time, false};
  }
  return out;
}

}  // namespace liondance::render
