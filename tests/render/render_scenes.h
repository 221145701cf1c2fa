#pragma once
// Small hand-made scenes for the path tracer's tests and benchmark: tessellated spheres, quads,
// a ground plane, and render settings sized for tests.

#include <cmath>
#include <vector>

#include "render/film.h"
#include "render/scene.h"

namespace liondance::render::testing {

// A UV sphere with flat facets (no vertex normals unless `smooth`).
inline Mesh sphere(Vec3 centre, float radius, int rings, int segments, bool smooth = false) {
  Mesh m;
  m.name = "sphere";
  std::vector<Vec3> p, n;
  for (int i = 0; i <= rings; ++i) {
    const float theta = kPi * float(i) / float(rings);
    for (int j = 0; j <= segments; ++j) {
      const float phi = 2 * kPi * float(j) / float(segments);
      const Vec3 d{std::sin(theta) * std::cos(phi), std::cos(theta),
                   std::sin(theta) * std::sin(phi)};
      p.push_back(centre + d * radius);
      n.push_back(d);
    }
  }
  const auto at = [&](int i, int j) { return uint32_t(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i != 0) m.indices.insert(m.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      if (i != rings - 1)
        m.indices.insert(m.indices.end(), {at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    }
  m.positions = {p};
  if (smooth) m.normals = {n};
  return m;
}

// A quad from corner a along edges u and v (two triangles).
inline Mesh quad(Vec3 a, Vec3 u, Vec3 v, const std::string& material = "") {
  Mesh m;
  m.name = "quad";
  m.material = material;
  m.positions = {{a, a + u, a + u + v, a + v}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A horizontal square of side 2*half at height y.
inline Mesh ground(float half, float y = 0, const std::string& material = "") {
  Mesh m = quad({-half, y, half}, {2 * half, 0, 0}, {0, 0, -2 * half}, material);
  m.name = "ground";
  return m;
}

inline Material lambert(const std::string& name, float albedo) {
  Material m;
  m.name = name;
  m.base_colour = RGB(albedo);
  m.specular = 0;
  m.roughness = 1;
  return m;
}

inline Material emitter(const std::string& name, float radiance) {
  Material m = lambert(name, 0);
  m.emission = RGB(1.0f);
  m.emissive_strength = radiance;
  return m;
}

inline RenderSettings tiny_settings(int width, int height, int spp) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  s.max_bounces = s.max_diffuse_bounces = s.max_glossy_bounces = 64;
  s.tile_size = 8;
  s.threads = 2;
  return s;
}

// Mean over the image of a channel of a layer, and the standard error of the beauty's mean
// (from the per-pixel variance layer and sample counts).
inline double layer_mean(const Film& film, const std::string& layer, int channel) {
  const FilmLayer& l = film.layer(layer);
  double sum = 0;
  const size_t n = size_t(film.width) * size_t(film.height);
  for (size_t i = 0; i < n; ++i)
    sum += l.pixels[i * l.channels.size() + size_t(channel)];
  return sum / double(n);
}

inline double beauty_standard_error(const Film& film, int channel) {
  const FilmLayer& var = film.layer("variance");
  const FilmLayer& count = film.layer("samples");
  const size_t n = size_t(film.width) * size_t(film.height);
  double sum = 0;
  for (size_t i = 0; i < n; ++i)
    sum += count.pixels[i] > 0 ? var.pixels[i * 3 + size_t(channel)] / count.pixels[i] : 0.0;
  return std::sqrt(sum) / double(n);
}

}  // namespace liondance::render::testing
