#include "pipeline/stage.h"

#include <algorithm>
#include <cmath>

#include "cast/cast.h"
#include "render/colour.h"
#include "render/texture.h"

namespace liondance::pipeline {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPoleSegments = 32;
constexpr double kPlateThickness = 0.03;  // the steel plate and its rubber top, over the pole
constexpr double kPlateOverhang = 0.015;  // plate radius beyond the pile's
constexpr double kRubberThickness = 0.012;
constexpr double kLipHeight = 0.012;  // the rubber's raised rim, above the plate's top
constexpr double kLipWidth = 0.02;
constexpr double kClearSunKilolux = 100.0;  // what the shot's sun irradiance stands for
constexpr int kFloorTexels = 2048;          // along the boards; a quarter of it across the tile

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

// A flat ring (a disc when r_in is 0) at height z round (x, y), facing up, appended to `m`.
void annulus(render::Mesh& m, double x, double y, double r_in, double r_out, double z) {
  auto& p = m.positions[0];
  auto& n = m.normals[0];
  const auto base = std::uint32_t(p.size());
  for (int j = 0; j < kPoleSegments; ++j) {
    const double a = 2 * kPi * j / kPoleSegments, c = std::cos(a), s = std::sin(a);
    for (double r : {r_in, r_out}) {
      p.push_back(y_up(x + r * c, y + r * s, z));
      n.push_back(y_up(0, 0, 1));
      m.uvs.push_back({float(0.5 + 0.5 * r / r_out * c), float(0.5 + 0.5 * r / r_out * s)});
    }
  }
  for (int j = 0; j < kPoleSegments; ++j) {
    const std::uint32_t i0 = base + 2 * j, o0 = i0 + 1;
    const std::uint32_t i1 = base + 2 * ((j + 1) % kPoleSegments), o1 = i1 + 1;
    m.indices.insert(m.indices.end(), {i0, o0, o1, i0, o1, i1});
  }
}

// A uniform number in [0, 1) from a board's indices (splitmix-like, the same on every machine).
double board_hash(std::uint64_t a, std::uint64_t b, std::uint64_t salt) {
  std::uint64_t z = a * 0x9E3779B97F4A7C15ull + b * 0xBF58476D1CE4E5B9ull + salt;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-53;
}

// The backdrop: a wall `height` high across the far side, its foot `s0` from the centre (cx, cy)
// along the unit direction (dx, dy); a cyclorama's foot sweeps into the floor in a quarter-circle
// cove, so no corner shows.
render::Mesh backdrop_mesh(const shot::BackdropInput& b, double cx, double cy, double dx, double dy,
                           double s0) {
  render::Mesh m;
  m.name = "stage/backdrop";
  m.material = kBackdropMaterial;
  m.positions.resize(1);
  m.normals.resize(1);
  constexpr double kHalfWidth = 80.0;  // beyond the frame of any lens the shots use
  constexpr double kLift = 0.002;      // clear of the floor where the cove meets it
  constexpr int kCoveSegments = 12;
  // The profile: (distance along d, height, normal along d, normal up).
  std::vector<std::array<double, 4>> profile;
  if (b.type == shot::BackdropInput::Type::kCyclorama) {
    const double rc = std::min(2.0, 0.5 * b.height);
    for (int i = 0; i <= kCoveSegments; ++i) {
      const double a = 0.5 * kPi * i / kCoveSegments;
      profile.push_back(
          {s0 - rc + rc * std::sin(a), kLift + rc * (1 - std::cos(a)), -std::sin(a), std::cos(a)});
    }
  } else {
    profile.push_back({s0, 0.0, -1.0, 0.0});
  }
  profile.push_back({s0, b.height, -1.0, 0.0});
  const double ex = -dy, ey = dx;  // along the wall
  for (const auto& q : profile)
    for (double w : {-kHalfWidth, kHalfWidth}) {
      m.positions[0].push_back(y_up(cx + q[0] * dx + w * ex, cy + q[0] * dy + w * ey, q[1]));
      m.normals[0].push_back(y_up(q[2] * dx, q[2] * dy, q[3]));
      m.uvs.push_back({float((w + kHalfWidth) / (2 * kHalfWidth)), float(q[1] / b.height)});
    }
  for (std::uint32_t i = 0; i + 1 < profile.size(); ++i) {
    const std::uint32_t a = 2 * i, c = a + 2;
    m.indices.insert(m.indices.end(), {a, a + 1, c + 1, a, c + 1, c});
  }
  return m;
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

std::vector<float> floor_boards(const shot::FloorInput& floor, const std::array<double, 3>& colour,
                                int width, int height) {
  // Texel (i, j): i along the boards (shot x, two lengths), j across (shot y, the boards).
  const bool wood = floor.type == shot::FloorInput::Type::kWood;
  const double length = floor.board_length, board = floor.board_width;
  const double seam = 0.0015;  // metres of dark gap at each board's edges and ends
  std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3);
  for (int j = 0; j < height; ++j) {
    const double y = (j + 0.5) / height * kFloorTileBoards * board;
    const int b = std::min(int(y / board), kFloorTileBoards - 1);
    const double across = y - b * board;
    const double offset = board_hash(std::uint64_t(b), 0, 1) * length;  // where its ends fall
    for (int i = 0; i < width; ++i) {
      const double x = (i + 0.5) / width * 2 * length;
      const double along = std::fmod(x + offset, 2 * length);
      const int piece = int(along / length);  // 0 or 1: the tile holds two lengths
      const double into = along - piece * length;
      const double h = board_hash(std::uint64_t(b), std::uint64_t(piece), 2);
      double tone, grain = 1.0;
      if (wood) {
        // Growth rings cut lengthwise: bands across the board, wandering along it.
        tone = 0.72 + 0.5 * h;
        const double wander = 0.35 * std::sin(2 * kPi * (into / (0.7 + 0.6 * h) + h)) +
                              0.12 * std::sin(2 * kPi * (into / 0.23 + 3 * h));
        const double rings = (across / board) * (3 + 4 * h) + wander;
        const double band = 0.5 + 0.5 * std::cos(2 * kPi * rings);
        const double streak = 0.5 + 0.5 * std::sin(2 * kPi * (across / 0.0031 + 7 * h));
        grain = 0.8 + 0.25 * band * band * band + 0.06 * streak;
      } else {
        tone = 0.94 + 0.1 * h;  // painted boards: the same paint, a little worn unevenly
        grain = 0.98 + 0.03 * std::sin(2 * kPi * (across / 0.011 + into / 0.9 + h));
      }
      const bool gap =
          across < seam || across > board - seam || into < seam || into > length - seam;
      const double k = gap ? 0.3 : tone * grain;
      float* px = &rgb[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * 3];
      for (int c = 0; c < 3; ++c)
        px[c] = float(std::clamp(colour[c] * k, 0.0, 1.0));
    }
  }
  return rgb;
}

Stage make_stage(const shot::Shot& shot, const cast::Cast& cast, const render::ColourConfig& colour,
                 const std::array<double, 3>& camera_eye) {
  Stage stage;
  const std::string lin = colour.linear_rec709(), work = colour.working_space();
  auto working = [&](std::array<float, 3> c) {
    const auto w = lin.empty() ? c : colour.convert(c, lin, work);
    return render::RGB{w[0], w[1], w[2]};
  };
  auto working_d = [&](const std::array<double, 3>& c) {
    return working({float(c[0]), float(c[1]), float(c[2])});
  };

  // Poles: steel, each under a steel plate topped by a rubber disc with a raised lip (the
  // plate's top, where the feet stand, stays at the pile's height).
  auto proto = std::make_shared<render::Prototype>();
  proto->name = "stage";
  render::Mesh poles = empty_mesh("stage/poles", kPoleMaterial);
  render::Mesh plates = empty_mesh("stage/plates", kPlateMaterial);
  double lo_x = 1e30, hi_x = -1e30, lo_y = 1e30, hi_y = -1e30;
  for (const planner::Pile& pile : shot.planner.piles) {
    const double top = std::max(pile.height, 0.0), r = pile.radius + kPlateOverhang;
    const double plate = std::max(top - kPlateThickness, 0.0);
    const double rubber = std::max(top - kRubberThickness, 0.0);
    cylinder(poles, pile.x, pile.y, pile.radius * 0.45, 0.0, plate, false);
    cylinder(poles, pile.x, pile.y, r, plate, rubber, false);
    annulus(poles, pile.x, pile.y, pile.radius * 0.45, r, plate);  // the plate's underside
    cylinder(plates, pile.x, pile.y, r, rubber, top + kLipHeight, false);
    annulus(plates, pile.x, pile.y, r - kLipWidth, r, top + kLipHeight);
    cylinder(plates, pile.x, pile.y, r - kLipWidth, top, top + kLipHeight, false);
    annulus(plates, pile.x, pile.y, 0.0, r - kLipWidth, top);
    lo_x = std::min(lo_x, pile.x), hi_x = std::max(hi_x, pile.x);
    lo_y = std::min(lo_y, pile.y), hi_y = std::max(hi_y, pile.y);
  }
  // The floor: a square 400 m across round the poles (its edge beyond the horizon), its uvs in
  // floor-texture tiles (repeating).
  const shot::FloorInput& floor_in = shot.set.floor;
  const double tile_x = 2 * floor_in.board_length, tile_y = kFloorTileBoards * floor_in.board_width;
  render::Mesh floor = empty_mesh("stage/floor", kFloorMaterial);
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y), h = 200.0;
  for (auto [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}}) {
    floor.positions[0].push_back(y_up(cx + x, cy + y, 0.0));
    floor.normals[0].push_back(y_up(0, 0, 1));
    if (floor_in.type == shot::FloorInput::Type::kPlain)
      floor.uvs.push_back({float((x + h) / (2 * h)), float((y + h) / (2 * h))});
    else
      floor.uvs.push_back({float((x + h) / tile_x), float((y + h) / tile_y)});
  }
  floor.indices = {0, 1, 2, 0, 2, 3};
  proto->meshes = {std::move(poles), std::move(plates), std::move(floor)};
  // The backdrop, on the far side of the poles from the camera unless the shot says where.
  const shot::BackdropInput& backdrop = shot.set.backdrop;
  if (backdrop.type != shot::BackdropInput::Type::kNone) {
    double az = std::atan2(cy - camera_eye[1], cx - camera_eye[0]);
    if (backdrop.azimuth_degrees) az = *backdrop.azimuth_degrees * kPi / 180;
    const double dx = std::cos(az), dy = std::sin(az);
    double far = 0;
    for (const planner::Pile& pile : shot.planner.piles)
      far = std::max(far, (pile.x - cx) * dx + (pile.y - cy) * dy + pile.radius);
    proto->meshes.push_back(backdrop_mesh(backdrop, cx, cy, dx, dy, far + backdrop.distance));
  }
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

  // Brushed steel (no anisotropy in the BSDF: a rougher isotropic lobe stands for the brushing),
  // dark rubber, the floor and the backdrop's matte paint.
  render::Material pole;
  pole.name = kPoleMaterial;
  pole.base_colour = working({0.56f, 0.57f, 0.58f});
  pole.metallic = 1.0f;
  pole.roughness = 0.55f;
  render::Material plate;
  plate.name = kPlateMaterial;
  plate.base_colour = working({0.025f, 0.024f, 0.023f});
  plate.roughness = 0.75f;
  plate.specular = 0.5f;
  render::Material ground;
  ground.name = kFloorMaterial;
  const std::array<double, 3> floor_colour = floor_in.colour.value_or(
      floor_in.type == shot::FloorInput::Type::kWood ? std::array<double, 3>{0.34, 0.19, 0.09}
                                                     : shot.lighting.ground_colour);
  ground.base_colour = working_d(floor_colour);
  ground.roughness = 0.9f;
  ground.specular = 0.3f;
  if (floor_in.type != shot::FloorInput::Type::kPlain) {
    const int w = kFloorTexels, hgt = kFloorTexels / 4;
    std::vector<float> rgb = floor_boards(floor_in, floor_colour, w, hgt);
    if (!lin.empty()) colour.convert(rgb.data(), rgb.size() / 3, 3, lin, work);
    ground.base_colour = render::RGB{1.0f, 1.0f, 1.0f};
    ground.base_colour_texture = std::make_shared<render::ImageTexture>(w, hgt, std::move(rgb));
    const bool wood = floor_in.type == shot::FloorInput::Type::kWood;
    ground.roughness = wood ? 0.45f : 0.6f;  // varnished wood, satin paint
    ground.specular = wood ? 0.8f : 0.6f;
  }
  render::Material back;
  back.name = kBackdropMaterial;
  back.base_colour = working_d(backdrop.colour);
  back.roughness = 0.95f;
  back.specular = 0.2f;
  stage.materials = {pole, plate, ground, back};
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
    case shot::SkyInput::Type::kPreetham: {
      env.type = render::Environment::Type::kPhysicalSky;
      env.sky_turbidity = float(sky.turbidity);
      env.sky_ground = working_d(sky.ground);
      // Y is in kcd/m^2; the shot's sun irradiance stands for a clear sun's ~100 klux, so a
      // kcd/m^2 of sky is irradiance / 100 of the renderer's radiance (sky and sun agree).
      const double irradiance = sun.irradiance > 0 ? sun.irradiance : shot::SunInput{}.irradiance;
      env.intensity = float(sky.intensity * irradiance / kClearSunKilolux);
      // XYZ -> linear Rec.709 (the renderer's default) -> the working space.
      std::array<render::RGB, 3> to_work;
      for (int i = 0; i < 3; ++i) {
        std::array<float, 3> e{0, 0, 0};
        e[i] = 1.0f;
        const auto w = lin.empty() ? e : colour.convert(e, lin, work);
        to_work[i] = render::RGB{w[0], w[1], w[2]};
      }
      float xyz_to_709[3][3];
      std::copy(&env.sky_xyz_to_rgb[0][0], &env.sky_xyz_to_rgb[0][0] + 9, &xyz_to_709[0][0]);
      for (int c = 0; c < 3; ++c) {
        const render::RGB col = xyz_to_709[0][c] * to_work[0] + xyz_to_709[1][c] * to_work[1] +
                                xyz_to_709[2][c] * to_work[2];
        env.sky_xyz_to_rgb[0][c] = col.r, env.sky_xyz_to_rgb[1][c] = col.g,
        env.sky_xyz_to_rgb[2][c] = col.b;
      }
      break;
    }
    case shot::SkyInput::Type::kImage:  // loaded by Production
    case shot::SkyInput::Type::kNone:
      env.type = render::Environment::Type::kNone;
      break;
  }
  return stage;
}

}  // namespace liondance::pipeline
