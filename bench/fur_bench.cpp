// The cost of fur: one frame of a lit ground and sphere rendered with and without a patch of
// 100 000 B-spline strands (6 points, 3 segments each) on the ground, as round tubes and as flat
// ribbons, interleaved (without, round, flat, without, ...), and the time ratios.
// docs/render.md has the table.
//
//   build/bin/fur_bench [--runs N] [--strands N] [--spp N] [--threads N] [--ppm fur.ppm]
//
// --ppm writes the fur frame's beauty (clamped, gamma 2.2) for a look.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace lr = liondance::render;

namespace {

lr::Mesh ground(float half) {
  lr::Mesh m;
  m.name = "ground";
  m.material = "floor";
  m.positions = {{{-half, 0, half}, {half, 0, half}, {half, 0, -half}, {-half, 0, -half}}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

lr::Mesh sphere(lr::Vec3 c, float r, int rings, int segments) {
  lr::Mesh m;
  m.name = "sphere";
  m.material = "ball";
  std::vector<lr::Vec3> p;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const float t = lr::kPi * float(i) / float(rings),
                  f = 2 * lr::kPi * float(j) / float(segments);
      p.push_back(c +
                  lr::Vec3{std::sin(t) * std::cos(f), std::cos(t), std::sin(t) * std::sin(f)} * r);
    }
  m.positions = {p};
  const auto at = [&](int i, int j) { return uint32_t(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j)
      m.indices.insert(m.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j), at(i, j + 1),
                                         at(i + 1, j + 1), at(i + 1, j)});
  return m;
}

// Strands rooted uniformly on a 1 x 1 m square, 4-6 cm long, leaning and curling at random,
// tapering from 0.3 mm to 0.05 mm, each with its own colour.
lr::Curves fur_patch(int strands, lr::Curves::Basis basis) {
  lr::Curves c;
  c.name = "fur";
  c.material = "fur";
  c.basis = basis;
  c.control_points.resize(1);
  c.control_points[0].reserve(size_t(strands) * 6);
  c.points_per_strand.assign(size_t(strands), 6);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0, 1);
  for (int i = 0; i < strands; ++i) {
    const lr::Vec3 root{u(rng) - 0.5f, 0, u(rng) - 0.5f};
    const float length = 0.04f + 0.02f * u(rng);
    const float lean = 0.6f * u(rng), heading = 2 * lr::kPi * u(rng);
    const lr::Vec3 side{std::cos(heading), 0, std::sin(heading)};
    // Root and tip given twice: the B-spline starts and ends within a sixth of a span of them.
    const float ts[6] = {0, 0, 0.35f, 0.7f, 1, 1};
    for (float t : ts) {
      const float bend = lean * t * t;
      const lr::Vec3 p =
          root + lr::Vec3{0, length * t * (1 - 0.3f * bend), 0} + side * (length * bend);
      c.control_points[0].push_back({p, 0.0003f * (1 - t) + 0.00005f * t});
    }
    c.colours.push_back({0.85f, 0.55f + 0.2f * u(rng), 0.3f});
  }
  return c;
}

lr::Scene scene(int strands, lr::Curves::Basis basis = lr::Curves::Basis::kRoundBSpline) {
  lr::Scene s;
  lr::Material floor;
  floor.name = "floor";
  floor.base_colour = lr::RGB(0.4f);
  floor.roughness = 0.9f;
  lr::Material ball;
  ball.name = "ball";
  ball.base_colour = {0.7f, 0.2f, 0.1f};
  ball.roughness = 0.3f;
  lr::Material fur;
  fur.name = "fur";
  fur.hair.melanin = 0.3f;
  fur.hair.longitudinal_roughness = 0.25f;
  fur.hair.azimuthal_roughness = 0.4f;
  s.materials = {floor, ball, fur};
  s.meshes = {ground(5), sphere({0.35f, 0.15f, -0.2f}, 0.15f, 24, 48)};
  if (strands > 0) s.curves = {fur_patch(strands, basis)};
  s.sun.enabled = true;
  s.sun.direction = {0.6f, 1, 0.4f};
  s.sun.irradiance = lr::RGB(3.0f);
  s.environment.type = lr::Environment::Type::kSky;
  s.camera.camera_to_world = lr::Mat4::look_at({0, 0.45f, 0.9f}, {0, 0.02f, 0}, {0, 1, 0});
  s.camera.vertical_fov_degrees = 40;
  return s;
}

void write_ppm(const std::string& path, const lr::Film& film) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P6\n%d %d\n255\n", film.width, film.height);
  const lr::FilmLayer& beauty = film.layer("beauty");
  for (int y = 0; y < film.height; ++y)
    for (int x = 0; x < film.width; ++x) {
      const float* p = beauty.at(film.width, x, y);
      for (int c = 0; c < 3; ++c) {
        const float v = std::pow(std::clamp(p[c], 0.0f, 1.0f), 1 / 2.2f);
        std::fputc(int(v * 255 + 0.5f), f);
      }
    }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3, strands = 100000, spp = 16, threads = 0;
  std::string ppm;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--runs")
      runs = std::atoi(argv[i + 1]);
    else if (a == "--strands")
      strands = std::atoi(argv[i + 1]);
    else if (a == "--spp")
      spp = std::atoi(argv[i + 1]);
    else if (a == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (a == "--ppm")
      ppm = argv[i + 1];
  }
  lr::RenderSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.spp = spp;
  settings.threads = threads;
  const lr::Scene bare = scene(0), round = scene(strands),
                  flat = scene(strands, lr::Curves::Basis::kFlatBSpline);
  const char* names[3] = {"no fur", "round", "flat"};
  std::printf("%d strands, %dx%d, %d spp, %d runs each, interleaved\n", strands, settings.width,
              settings.height, spp, runs);
  double total[3] = {0, 0, 0};
  for (int r = 0; r < runs; ++r) {
    for (int k = 0; k < 3; ++k) {
      const lr::Scene* s = k == 0 ? &bare : k == 1 ? &round : &flat;
      const auto t0 = std::chrono::steady_clock::now();
      const lr::RenderResult result = lr::render(*s, settings);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      total[k] += seconds;
      std::printf("%-8s %.3f s (build %.3f s), %.2f M rays, %llu triangles, %llu curves\n",
                  names[k], seconds, result.stats.build_seconds, double(result.stats.rays) * 1e-6,
                  static_cast<unsigned long long>(result.stats.triangles),
                  static_cast<unsigned long long>(result.stats.curves));
      if (k == 1 && r == 0 && !ppm.empty()) write_ppm(ppm, result.film);
    }
  }
  std::printf("round fur / no fur: %.2f, flat fur / no fur: %.2f\n", total[1] / total[0],
              total[2] / total[0]);
  return 0;
}
