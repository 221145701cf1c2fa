// One hair strand with our hair BSDF: the scene of bench/cycles/hair_strand_cycles.py, for
// bench/cycles/hair_compare.py. Writes the beauty (linear, row-major from the top, RGB) as JSON:
//
//   hair_strand OUT.json SPP SIGMA_R SIGMA_G SIGMA_B BETA_M BETA_N ALPHA_DEG SUN_ELEVATION_DEG
//
// A straight strand of radius 0.25 m along x, seen from 3 m by a 10 degree camera (64 x 48),
// lit by a sun of irradiance 1 at the given elevation above the view direction; nothing else.
// sigma_a is given through the dye colour that maps to it (Material::hair has no raw sigma_a).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/hair_bsdf.h"
#include "render/renderer.h"

namespace lr = liondance::render;

int main(int argc, char** argv) {
  if (argc != 10) {
    std::fprintf(stderr,
                 "usage: hair_strand OUT.json SPP SIGMA_R SIGMA_G SIGMA_B BETA_M BETA_N "
                 "ALPHA_DEG SUN_ELEVATION_DEG\n");
    return 2;
  }
  const std::string out = argv[1];
  const int spp = std::atoi(argv[2]);
  const lr::RGB sigma(std::strtof(argv[3], nullptr), std::strtof(argv[4], nullptr),
                      std::strtof(argv[5], nullptr));
  const float beta_m = std::strtof(argv[6], nullptr), beta_n = std::strtof(argv[7], nullptr);
  const float alpha = std::strtof(argv[8], nullptr);
  const float elevation = std::strtof(argv[9], nullptr) * lr::kPi / 180;

  lr::Scene scene;
  lr::Material m;
  m.name = "hair";
  m.hair.melanin = 0;
  m.hair.pheomelanin = 0;
  m.hair.dye = lr::hair_colour_from_sigma_a(sigma, beta_n);  // inverts to sigma exactly
  m.hair.longitudinal_roughness = beta_m;
  m.hair.azimuthal_roughness = beta_n;
  m.hair.cuticle_tilt_degrees = alpha;
  m.hair.ior = 1.55f;
  scene.materials = {m};
  lr::Curves c;
  c.name = "strand";
  c.material = "hair";
  c.basis = lr::Curves::Basis::kRoundLinear;
  c.control_points = {{{{-3, 0, 0}, 0.25f}, {{3, 0, 0}, 0.25f}}};
  c.points_per_strand = {2};
  scene.curves = {c};
  scene.sun.enabled = true;
  scene.sun.direction = {0, std::sin(elevation), std::cos(elevation)};
  scene.sun.irradiance = lr::RGB(1.0f);
  scene.sun.angular_diameter_degrees = 0.53f;
  scene.camera.camera_to_world = lr::Mat4::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  scene.camera.vertical_fov_degrees = 10;

  lr::RenderSettings s;
  s.width = 64;
  s.height = 48;
  s.spp = spp;
  s.max_bounces = s.max_diffuse_bounces = s.max_glossy_bounces = s.max_hair_bounces = 8;
  const lr::RenderResult r = lr::render(scene, s);
  const lr::FilmLayer& beauty = r.film.layer("beauty");
  FILE* f = std::fopen(out.c_str(), "w");
  if (!f) return 1;
  std::fprintf(f, "{\"width\": %d, \"height\": %d, \"rgb\": [", s.width, s.height);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const float* p = beauty.at(s.width, x, y);
      std::fprintf(f, "%s%.7g, %.7g, %.7g", x + y > 0 ? ", " : "", p[0], p[1], p[2]);
    }
  std::fprintf(f, "]}\n");
  std::fclose(f);
  return 0;
}
