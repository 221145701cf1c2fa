// The cost of fur, each frame rendered with and without it, interleaved, and the time ratios
// (docs/render.md has the tables):
// - patch: a lit ground and sphere with a 1 m^2 patch of 100 000 B-spline strands (6 points, 3
//   segments each), as round tubes and as flat ribbons;
// - lion: the default shot's fur in count, basis and framing, 300 000 short flat linear strands
//   over a lion-sized body seen from 7.5 m.
//
//   build/bin/fur_bench [--runs N] [--strands N] [--lion-strands N] [--spp N] [--threads N]
//                       [--lion-spp N] [--lion-width N] [--lion-height N] [--only patch|lion]
//                       [--ppm fur.ppm]
//
// --ppm writes each fur frame's beauty (clamped, gamma 2.2) as <case>_fur.ppm for a look.

#include <sys/resource.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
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

// A lion-sized body (an ellipsoid 2.4 m long, 0.9 m tall, its centre 0.9 m up) with `strands`
// flat linear strands of 6 points over its upper two thirds, 7-24 cm long, combed back and
// drooping, 0.6 -> 0.1 mm radius: the default shot's fur (cast/groom_regions.cpp) in count,
// length, basis and framing (7.5 m away, 1 m above the centre, 40 degrees), and, as the shot's
// motion_steps 2 and shutter 0.5, body and fur given two time steps 3 cm apart.
lr::Scene lion(int strands) {
  const lr::Vec3 step{0.03f, 0, 0};
  const lr::Vec3 centre{0, 0.9f, 0}, radii{1.2f, 0.45f, 0.4f};
  lr::Scene s = scene(0);
  lr::Mesh body = sphere({0, 0, 0}, 1, 48, 96);
  body.name = "body";
  body.material = "cloth";
  for (lr::Vec3& p : body.positions[0])
    p = centre + lr::Vec3{p.x * radii.x, p.y * radii.y, p.z * radii.z};
  body.positions.push_back(body.positions[0]);
  for (lr::Vec3& p : body.positions[1])
    p = p + step;
  s.meshes[1] = body;
  lr::Material cloth;
  cloth.name = "cloth";
  cloth.base_colour = {0.8f, 0.5f, 0.15f};
  cloth.roughness = 0.8f;
  s.materials.push_back(cloth);
  s.camera.camera_to_world =
      lr::Mat4::look_at({4.5f, 1.9f, 6.0f}, centre, {0, 1, 0});  // 7.5 m from the centre
  s.camera.shutter_close = 0.5f;
  if (strands == 0) return s;

  lr::Curves c;
  c.name = "fur";
  c.material = "fur";
  c.basis = lr::Curves::Basis::kFlatLinear;
  c.control_points.resize(1);
  c.control_points[0].reserve(size_t(strands) * 6);
  c.points_per_strand.assign(size_t(strands), 6);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  const lr::Vec3 comb{-1, 0, 0}, down{0, -1, 0};
  for (int i = 0; i < strands; ++i) {
    // A uniform direction on the sphere with y > -1/3, stretched onto the ellipsoid
    const float y = -1.0f / 3 + 4.0f / 3 * u(rng), f = 2 * lr::kPi * u(rng);
    const float rxz = std::sqrt(std::max(0.0f, 1 - y * y));
    const lr::Vec3 d{rxz * std::cos(f), y, rxz * std::sin(f)};
    const lr::Vec3 root = centre + lr::Vec3{d.x * radii.x, d.y * radii.y, d.z * radii.z};
    const lr::Vec3 n = lr::normalize(lr::Vec3{d.x / radii.x, d.y / radii.y, d.z / radii.z});
    const float length = 0.07f + 0.17f * u(rng);
    for (int k = 0; k < 6; ++k) {
      const float t = float(k) / 5;
      const lr::Vec3 p = root + (n * t + comb * (0.5f * t * t) + down * (0.3f * t * t)) * length;
      c.control_points[0].push_back({p, 0.0006f * (1 - t) + 0.0001f * t});
    }
    c.colours.push_back({0.9f, 0.6f + 0.3f * u(rng), 0.2f});
  }
  c.control_points.push_back(c.control_points[0]);
  for (lr::CurvePoint& p : c.control_points[1])
    p.position = p.position + step;
  s.curves = {c};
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

// User + system CPU seconds of the process so far: steadier than the wall clock when other jobs
// share the cores.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Case {
  const char* name;
  lr::Scene scene;
  lr::RenderSettings settings;
  int baseline;  // the case its time is divided by
  // Persistent: one Renderer for all runs, so the first run builds and later runs refit (as a
  // shot's frames do); otherwise a fresh Renderer (a build) every run.
  std::unique_ptr<lr::Renderer> renderer;
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 3, strands = 100000, lion_strands = 300000, spp = 8, threads = 0;
  lr::RenderSettings lion_settings;  // 640 x 360, 16 spp (the default shot: 1920 x 1080)
  std::string ppm, only;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--runs")
      runs = std::atoi(argv[i + 1]);
    else if (a == "--strands")
      strands = std::atoi(argv[i + 1]);
    else if (a == "--lion-strands")
      lion_strands = std::atoi(argv[i + 1]);
    else if (a == "--spp")
      spp = std::atoi(argv[i + 1]);
    else if (a == "--lion-spp")
      lion_settings.spp = std::atoi(argv[i + 1]);
    else if (a == "--lion-width")
      lion_settings.width = std::atoi(argv[i + 1]);
    else if (a == "--lion-height")
      lion_settings.height = std::atoi(argv[i + 1]);
    else if (a == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (a == "--ppm")
      ppm = argv[i + 1];
    else if (a == "--only")
      only = argv[i + 1];  // "patch" or "lion"
  }
  lr::RenderSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.spp = spp;
  settings.threads = threads;
  lion_settings.threads = threads;
  std::vector<Case> cases;
  if (only != "lion") {
    cases.push_back({"patch, no fur", scene(0), settings, -1, nullptr});
    cases.push_back({"patch, round B-spline", scene(strands), settings, 0, nullptr});
    cases.push_back({"patch, flat B-spline", scene(strands, lr::Curves::Basis::kFlatBSpline),
                     settings, 0, nullptr});
  }
  if (only != "patch") {
    const int base = int(cases.size());
    cases.push_back({"lion, no fur", lion(0), lion_settings, -1, std::make_unique<lr::Renderer>()});
    cases.push_back({"lion, flat linear", lion(lion_strands), lion_settings, base,
                     std::make_unique<lr::Renderer>()});
  }
  std::printf("patch: %d strands, %dx%d, %d spp; lion: %d strands, %dx%d, %d spp; %d runs\n",
              strands, settings.width, settings.height, spp, lion_strands, lion_settings.width,
              lion_settings.height, lion_settings.spp, runs);
  std::vector<double> first(cases.size(), 0), later(cases.size(), 0), first_cpu(cases.size(), 0),
      later_cpu(cases.size(), 0);
  for (int r = 0; r < runs; ++r) {
    for (size_t k = 0; k < cases.size(); ++k) {
      Case& c = cases[k];
      const auto t0 = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      const lr::RenderResult result =
          c.renderer ? c.renderer->render(c.scene, c.settings) : lr::render(c.scene, c.settings);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = cpu_seconds() - cpu0;
      (r == 0 ? first : later)[k] += seconds;
      (r == 0 ? first_cpu : later_cpu)[k] += cpu;
      std::printf(
          "%-22s %.3f s, cpu %.3f s (%s %.3f s), %.2f M rays, %llu triangles, %llu curves\n",
          c.name, seconds, cpu, result.stats.refitted ? "refit" : "build",
          result.stats.build_seconds, double(result.stats.rays) * 1e-6,
          static_cast<unsigned long long>(result.stats.triangles),
          static_cast<unsigned long long>(result.stats.curves));
      if (r == 0 && !ppm.empty() && c.baseline >= 0)
        write_ppm(std::to_string(k) + "_" + ppm, result.film);
    }
  }
  for (size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    if (c.baseline < 0) continue;
    const size_t b = size_t(c.baseline);
    std::printf("%-22s / %s: first run %.2f (cpu %.2f)", c.name, cases[b].name, first[k] / first[b],
                first_cpu[k] / first_cpu[b]);
    if (runs > 1)
      std::printf(", later runs %.2f (cpu %.2f; %s)", later[k] / later[b],
                  later_cpu[k] / later_cpu[b], c.renderer ? "refits, summed" : "builds, summed");
    std::printf("\n");
  }
  return 0;
}
