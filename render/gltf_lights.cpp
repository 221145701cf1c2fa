#include <algorithm>
#include <cmath>

#include "render/gltf_loader.h"
#include "render/lights.h"
#include "render/limits.h"

// KHR_lights_punctual: the first directional light becomes the sun; point and spot lights
// become small emissive spheres once the scene's size is known.
namespace liondance::render::gltf {

namespace {

// A UV sphere of `radius` around `centre` (for a punctual light's stand-in).
Mesh sphere(const std::string& name, Vec3 centre, float radius) {
  constexpr int kRings = 8, kSegments = 16;
  Mesh mesh;
  mesh.name = name;
  std::vector<Vec3> p, n;
  for (int i = 0; i <= kRings; ++i) {
    float theta = kPi * float(i) / kRings;
    for (int j = 0; j <= kSegments; ++j) {
      float phi = 2 * kPi * float(j) / kSegments;
      Vec3 d{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
      p.push_back(centre + d * radius);
      n.push_back(d);
    }
  }
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      uint32_t a = uint32_t(i * (kSegments + 1) + j), b = a + kSegments + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  mesh.positions.push_back(std::move(p));
  mesh.normals.push_back(std::move(n));
  return mesh;
}

}  // namespace

void Loader::add_light(const tinygltf::Light& light, const Mat4& world, const std::string& name) {
  const std::string what =
      "light '" + (light.name.empty() ? name : light.name) + "' (node '" + name + "')";
  // In double: a float would overflow to Inf and the light would silently go dark
  double brightest = light.intensity;
  for (double c : light.color)
    brightest = std::max(brightest, light.intensity * std::abs(c));
  if (!std::isfinite(light.intensity) || !(light.intensity >= 0) ||
      !(std::abs(brightest) <= kMaxRadiance))
    fail(what + ": intensity " + number_text(light.intensity) + " is beyond what the renderer " +
         "represents (finite, >= 0, colour times intensity at most " + number_text(kMaxRadiance) +
         ")");
  RGB colour = factor_colour(light.color, RGB(1.0f)) * float(light.intensity);
  if (!colour.is_finite()) fail(what + ": its colour is not finite");
  have_lights_ = true;
  if (light.type == "directional") {
    if (result_.scene.sun.enabled) {
      warn(name + ": only the first directional light is used (as the sun)");
      return;
    }
    Sun& sun = result_.scene.sun;
    sun.enabled = true;
    sun.direction = normalize(world.vector({0, 0, 1}));  // the light shines down its -Z
    sun.irradiance = colour;                             // lux, 1:1 as irradiance
    if (!isfinite(sun.direction)) fail(what + ": its node's transform gives it no direction");
    try {
      SunLight::from(sun);  // its radiance must be representable
    } catch (const std::invalid_argument& e) {
      fail(what + ": " + e.what());
    }
    return;
  }
  // Point and spot lights: the renderer has no punctual lights, so a small emissive sphere of
  // the same intensity stands in (radiance = I / (pi r^2)); a spot's cone is ignored.
  if (light.type == "spot") warn(name + ": spot light rendered as a point light (cone ignored)");
  const Vec3 position = world.point({0, 0, 0});
  if (!(isfinite(position) && std::max({std::abs(position.x), std::abs(position.y),
                                        std::abs(position.z)}) <= kMaxCoordinate))
    fail(what + ": its position is not finite or beyond " + number_text(kMaxCoordinate));
  pending_lights_.push_back({position, colour, name, what});
}

void Loader::add_pending_lights() {
  // Point and spot lights as small emissive spheres: 1% of the scene's size, at most 5 cm
  float size = bounds_min_.x <= bounds_max_.x ? length(bounds_max_ - bounds_min_) : 1.0f;
  float radius = std::clamp(0.01f * size, 1e-3f, 0.05f);
  for (const PendingLight& light : pending_lights_) {
    Material m;
    m.name = "gltf:light:" + light.name;
    m.base_colour = RGB(0.0f);
    m.specular = 0.0f;
    const double radiance =
        double(light.intensity.max_abs_component()) / (double(kPi) * radius * radius);
    if (!(radiance <= kMaxRadiance))
      fail(light.what + ": its stand-in sphere (radius " + number_text(radius) +
           " m) would have a radiance of " + number_text(radiance) + ", above the " +
           number_text(kMaxRadiance) + " the renderer represents");
    m.emission = light.intensity / (kPi * radius * radius);
    result_.scene.materials.push_back(m);
    Mesh s = sphere(m.name, light.position, radius);
    s.material = m.name;
    result_.scene.meshes.push_back(std::move(s));
  }
}

}  // namespace liondance::render::gltf
