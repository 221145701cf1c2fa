#include "pipeline/stage.h"

#include <algorithm>
#include <cmath>

#include "cast/cast.h"
#include "render/colour.h"

namespace liondance::pipeline {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPoleSegments = 32;
constexpr double kPlateThickness = 0.03;  // the plate's rim over the pole
constexpr double kPlateOverhang = 0.015;  // plate radius beyond the pole's

render::Vec3 y_up(double x, double y, double z) {
  return {float(x), float(z), float(-y)};
}

// A closed cylinder (side, top cap) round the z axis at (x, y) from z0 to z1, smooth-shaded
// sides, appended to `m` (y up).
void cylinder(render::Mesh& m, double x, double y, double r, double z0, double z1, bool cap) {
  auto& p = m.positions[0];
  auto& n = m.normals[0];
  const auto base = std::uint32_t(p.size());
  for (int j = 0; j < kPoleSegments; ++j) {
    const double a = 2 * kPi * j / kPoleSegments, c = std::cos(a), s = std::sin(a);
    p.push_back(y_up(x + r * c, y + r * s, z0));
    p.push_back(y_up(x + r * c, y + r * s, z1));
    n.push_back(y_up(c, s, 0));
    n.push_back(y_up(c, s, 0));
    m.uvs.push_back({float(j) / kPoleSegments, 0.0f});
    m.uvs.push_back({float(j) / kPoleSegments, float(z1 - z0)});
  }
  for (int j = 0; j < kPoleSegments; ++j) {
    const std::uint32_t b0 = base + 2 * j, t0 = b0 + 1;
    const std::uint32_t b1 = base + 2 * ((j + 1) % kPoleSegments), t1 = b1 + 1;
    m.indices.insert(m.indices.end(), {b0, b1, t1, b0, t1, t0});
  }
  if (!cap) return;
  const auto top = std::uint32_t(p.size());
  p.push_back(y_up(x, y, z1));
  n.push_back(y_up(0, 0, 1));
  m.uvs.push_back({0.5f, 0.5f});
  for (int j = 0; j < kPoleSegments; ++j) {
    const double a = 2 * kPi * j / kPoleSegments;
    p.push_back(y_up(x + r * std::cos(a), y + r * std::sin(a), z1));
    n.push_back(y_up(0, 0, 1));
    m.uvs.push_back({float(0.5 + 0.5 * std::cos(a)), float(0.5 + 0.5 * std::sin(a))});
  }
  for (int j = 0; j < kPoleSegments; ++j)
    m.indices.insert(m.indices.end(), {top, top + 1 + std::uint32_t(j),
                                       top + 1 + std::uint32_t((j + 1) % kPoleSegments)});
}

render::Mesh empty_mesh(const char* name, const char* material) {
  render::Mesh m;
  m.name = name;
  m.material = material;
  m.positions.resize(1);
  m.normals.resize(1);
  return m;
}

}  // namespace

Stage make_stage(const shot::Shot& shot, const cast::Cast& cast,
                 const render::ColourConfig& colour) {
  Stage stage;
  const std::string lin = colour.linear_rec709(), work = colour.working_space();
  auto working = [&](std::array<float, 3> c) {
    const auto w = lin.empty() ? c : colour.convert(c, lin, work);
    return render::RGB{w[0], w[1], w[2]};
  };
  auto working_d = [&](const std::array<double, 3>& c) {
    return working({float(c[0]), float(c[1]), float(c[2])});
  };

  // Poles: red lacquer, the plates a dark worn metal; the floor under them.
  auto proto = std::make_shared<render::Prototype>();
  proto->name = "stage";
  render::Mesh poles = empty_mesh("stage/poles", kPoleMaterial);
  render::Mesh plates = empty_mesh("stage/plates", kPlateMaterial);
  double lo_x = 1e30, hi_x = -1e30, lo_y = 1e30, hi_y = -1e30;
  for (const planner::Pile& pile : shot.planner.piles) {
    const double top = std::max(pile.height, 0.0);
    cylinder(poles, pile.x, pile.y, pile.radius * 0.45, 0.0, std::max(top - kPlateThickness, 0.0),
             false);
    cylinder(plates, pile.x, pile.y, pile.radius + kPlateOverhang,
             std::max(top - kPlateThickness, 0.0), top, true);
    lo_x = std::min(lo_x, pile.x), hi_x = std::max(hi_x, pile.x);
    lo_y = std::min(lo_y, pile.y), hi_y = std::max(hi_y, pile.y);
  }
  // The floor: a square 400 m across round the poles (its edge beyond the horizon).
  render::Mesh floor = empty_mesh("stage/floor", kFloorMaterial);
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y), h = 200.0;
  for (auto [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}}) {
    floor.positions[0].push_back(y_up(cx + x, cy + y, 0.0));
    floor.normals[0].push_back(y_up(0, 0, 1));
    floor.uvs.push_back({float((x + h) / (2 * h)), float((y + h) / (2 * h))});
  }
  floor.indices = {0, 1, 2, 0, 2, 3};
  proto->meshes = {std::move(poles), std::move(plates), std::move(floor)};
  // Lamps: UV spheres with an emissive material each.
  for (std::size_t i = 0; i < shot.lighting.lamps.size(); ++i) {
    const shot::LampInput& lamp = shot.lighting.lamps[i];
    const std::string name = "stage/lamp" + std::to_string(i);
    render::Mesh m = empty_mesh(name.c_str(), name.c_str());
    constexpr int kRings = 8, kSegments = 16;
    for (int a = 0; a <= kRings; ++a)
      for (int b = 0; b <= kSegments; ++b) {
        const double th = kPi * a / kRings, ph = 2 * kPi * b / kSegments;
        const double nx = std::sin(th) * std::cos(ph), ny = std::sin(th) * std::sin(ph),
                     nz = std::cos(th);
        m.positions[0].push_back(y_up(lamp.position[0] + lamp.radius * nx,
                                      lamp.position[1] + lamp.radius * ny,
                                      lamp.position[2] + lamp.radius * nz));
        m.normals[0].push_back(y_up(nx, ny, nz));
        m.uvs.push_back({float(b) / kSegments, float(a) / kRings});
      }
    for (int a = 0; a < kRings; ++a)
      for (int b = 0; b < kSegments; ++b) {
        const auto i0 = std::uint32_t(a * (kSegments + 1) + b), i1 = i0 + 1,
                   i2 = i0 + kSegments + 1, i3 = i2 + 1;
        m.indices.insert(m.indices.end(), {i0, i2, i1, i1, i2, i3});
      }
    proto->meshes.push_back(std::move(m));
  }
  stage.prototype = std::move(proto);

  render::Material pole;
  pole.name = kPoleMaterial;
  pole.base_colour = working({0.42f, 0.045f, 0.03f});
  pole.roughness = 0.35f;
  render::Material plate;
  plate.name = kPlateMaterial;
  plate.base_colour = working({0.30f, 0.26f, 0.20f});
  plate.metallic = 0.6f;
  plate.roughness = 0.45f;
  render::Material ground;
  ground.name = kFloorMaterial;
  ground.base_colour = working_d(shot.lighting.ground_colour);
  ground.roughness = 0.9f;
  ground.specular = 0.3f;
  stage.materials = {pole, plate, ground};
  for (std::size_t i = 0; i < shot.lighting.lamps.size(); ++i) {
    const shot::LampInput& lamp = shot.lighting.lamps[i];
    render::Material m;
    m.name = "stage/lamp" + std::to_string(i);
    m.base_colour = render::RGB{0.0f, 0.0f, 0.0f};
    m.specular = 0.0f;
    m.emission = working_d(lamp.colour);
    m.emissive_strength = float(lamp.intensity);
    stage.materials.push_back(m);
  }

  // The cast's materials (names are unique per asset; the first one of a name wins).
  for (const cast::CastMember& member : cast.members())
    for (const cast::Material& am : member.character->asset().materials) {
      if (std::any_of(stage.materials.begin(), stage.materials.end(),
                      [&](const render::Material& m) { return m.name == am.name; }))
        continue;
      render::Material m;
      m.name = am.name;
      m.base_colour = working({am.base_color[0], am.base_color[1], am.base_color[2]});
      m.metallic = am.metallic;
      m.roughness = am.roughness;
      // Cloth (the costume, trousers) reads as fabric with a little sheen.
      if (am.roughness >= 0.7f) {
        m.sheen_colour = 0.5f * m.base_colour + render::RGB{0.1f, 0.1f, 0.1f};
        m.sheen_roughness = 0.5f;
      }
      stage.materials.push_back(m);
    }

  // Sun and sky
  const shot::SunInput& sun = shot.lighting.sun;
  const double el = sun.elevation_degrees * kPi / 180, az = sun.azimuth_degrees * kPi / 180;
  const render::Vec3 to_sun =
      y_up(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  stage.sun.enabled = sun.enabled && sun.irradiance > 0;
  stage.sun.direction = to_sun;
  stage.sun.irradiance = working_d(sun.colour) * float(sun.irradiance);
  stage.sun.angular_diameter_degrees = float(sun.angular_diameter_degrees);
  const shot::SkyInput& sky = shot.lighting.sky;
  render::Environment& env = stage.environment;
  switch (sky.type) {
    case shot::SkyInput::Type::kGradient:
      env.type = render::Environment::Type::kSky;
      env.sky_zenith = working_d(sky.zenith);
      env.sky_horizon = working_d(sky.horizon);
      env.sky_ground = working_d(sky.ground);
      env.intensity = float(sky.intensity);
      if (stage.sun.enabled) {
        env.sky_glow = working_d(sun.colour) * 0.8f;
        env.sky_glow_width = 0.04f;
      }
      break;
    case shot::SkyInput::Type::kUniform:
      env.type = render::Environment::Type::kUniform;
      env.colour = working_d(sky.colour);
      env.intensity = float(sky.intensity);
      break;
    case shot::SkyInput::Type::kImage:  // loaded by Production
    case shot::SkyInput::Type::kNone:
      env.type = render::Environment::Type::kNone;
      break;
  }
  return stage;
}

}  // namespace liondance::pipeline
