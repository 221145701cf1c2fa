#include "pipeline/production.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>

#include "anim/performance.h"
#include "cast/cast.h"
#include "cast/costume_pattern.h"
#include "cast/groom.h"
#include "cast/lion_rig.h"
#include "cast/skinning.h"
#include "pipeline/performance_cache.h"
#include "pipeline/plan_cache.h"
#include "pipeline/stage.h"
#include "render/colour.h"
#include "render/environment_map.h"
#include "render/limits.h"
#include "render/texture.h"

namespace liondance::pipeline {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLionBodyHeight = 0.9;  // the lion's centre above its feet, for framing

render::Vec3 y_up(double x, double y, double z) {
  return {float(x), float(z), float(-y)};
}

// Why a camera at `eye` looking at `target` cannot render, with the shot field that placed the
// faulty point; an empty problem when it can. Both points must be finite and within the ray
// tracer's reach (render::kMaxCoordinate), and apart once in float.
struct CameraProblem {
  std::string pointer, problem;
};
CameraProblem camera_problem(const shot::CameraInput& c, const std::array<double, 3>& eye,
                             const std::array<double, 3>& target) {
  const bool fixed = c.mode == shot::CameraInput::Mode::kFixed;
  if (c.mode == shot::CameraInput::Mode::kKeyed) {
    const auto reach = [](const std::array<double, 3>& p) {
      return std::all_of(p.begin(), p.end(), [](double v) { return std::isfinite(v); });
    };
    if (!reach(eye) || !reach(target) ||
        !(render::length(y_up(eye[0], eye[1], eye[2]) - y_up(target[0], target[1], target[2])) > 0))
      return {"/camera/keys", "the keyed camera's position and the point it looks at meet"};
    return {};
  }
  const auto reachable = [](const std::array<double, 3>& p) {
    return std::all_of(p.begin(), p.end(),
                       [](double v) { return std::abs(v) <= double(render::kMaxCoordinate); });
  };
  const std::string reach = " is not finite or beyond the 1e18 m the ray tracer reaches";
  if (!reachable(eye))
    return {fixed ? "/camera/position" : "/camera/aim_offset", "the camera's position" + reach};
  if (!reachable(target))
    return {fixed ? "/camera/look_at" : "/camera/aim_offset", "the point it looks at" + reach};
  const render::Vec3 e = y_up(eye[0], eye[1], eye[2]), a = y_up(target[0], target[1], target[2]);
  const float apart = render::length(e - a);
  if (!(apart > 0 && std::isfinite(apart)))
    return {fixed ? "/camera/look_at" : "/camera/distance",
            "the camera's position and the point it looks at are too close to tell apart"};
  return {};
}

// The hair material of a fur region: dyed fibres (the strands' colours replace the dye).
render::Material fur_material(const cast::GroomRegion& region, const render::RGB& dye) {
  render::Material m;
  m.name = region.material;
  m.base_colour = dye;
  m.hair.melanin = 0.0f;
  m.hair.dye = dye;
  m.hair.longitudinal_roughness = 0.55f;  // costume fur is coarse: broad, soft highlights
  m.hair.azimuthal_roughness = 0.7f;
  return m;
}

// The keyed camera at time t: each of position and look_at a cubic Hermite spline through the
// keys, its tangents Catmull-Rom's for uneven times ((p[i+1] - p[i-1]) / (t[i+1] - t[i-1])),
// zero at the first and last key (the move eases in and out); held before and after them. C1.
std::pair<std::array<double, 3>, std::array<double, 3>> keyed_camera(
    const std::vector<shot::CameraKey>& keys, double t) {
  if (t <= keys.front().time) return {keys.front().position, keys.front().look_at};
  if (t >= keys.back().time) return {keys.back().position, keys.back().look_at};
  std::size_t i = 0;
  while (i + 2 < keys.size() && t >= keys[i + 1].time)
    ++i;
  const shot::CameraKey &a = keys[i], &b = keys[i + 1];
  const double h = b.time - a.time, u = (t - a.time) / h;
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  auto tangent = [&](std::size_t k, std::array<double, 3> shot::CameraKey::*field, int axis) {
    if (k == 0 || k + 1 == keys.size()) return 0.0;
    return ((keys[k + 1].*field)[axis] - (keys[k - 1].*field)[axis]) /
           (keys[k + 1].time - keys[k - 1].time);
  };
  auto spline = [&](std::array<double, 3> shot::CameraKey::*field) {
    std::array<double, 3> out;
    for (int k = 0; k < 3; ++k)
      out[k] = h00 * (a.*field)[k] + h10 * h * tangent(i, field, k) + h01 * (b.*field)[k] +
               h11 * h * tangent(i + 1, field, k);
    return out;
  };
  return {spline(&shot::CameraKey::position), spline(&shot::CameraKey::look_at)};
}

}  // namespace

struct Production::Impl {
  shot::Shot shot;
  bool from_cache = false;
  bool performance_from_cache = false;
  std::unique_ptr<anim::Performance> performance;
  std::unique_ptr<cast::Cast> cast;
  std::unique_ptr<cast::Groom> groom;  // null: no fur
  std::vector<render::Material> fur_materials;
  std::array<render::RGB, 3> to_working{};  // linear Rec.709 primaries in the working space
  std::unique_ptr<render::ColourConfig> colour;
  Stage stage;
  double path_heading = 0.0;  // radians, the lion's overall direction of travel

  // A linear Rec.709 colour in the working space, kept in (0, 1] (hair dyes).
  render::RGB working(const std::array<float, 3>& c) const {
    render::RGB w = c[0] * to_working[0] + c[1] * to_working[1] + c[2] * to_working[2];
    return render::RGB{std::clamp(w.r, 1e-3f, 1.0f), std::clamp(w.g, 1e-3f, 1.0f),
                       std::clamp(w.b, 1e-3f, 1.0f)};
  }

  // The lion's centre at time t (mean of the four soles, raised to the body).
  std::array<double, 3> centre(double t) const {
    std::array<double, 3> c{0, 0, 0};
    for (int leg = 0; leg < 4; ++leg) {
      const anim::FootState f = performance->foot_at(leg, t);
      c[0] += 0.25 * f.sole.x, c[1] += 0.25 * f.sole.y, c[2] += 0.25 * f.sole.z;
    }
    c[2] += kLionBodyHeight;
    return c;
  }

  // The camera's position and the point it looks at at time t, in the shot's frame.
  std::pair<std::array<double, 3>, std::array<double, 3>> camera_at(double t) const {
    const shot::CameraInput& c = shot.camera;
    if (c.mode == shot::CameraInput::Mode::kFixed) return {c.position, c.look_at};
    if (c.mode == shot::CameraInput::Mode::kKeyed) return keyed_camera(c.keys, t);
    std::array<double, 3> target = smoothed_centre(t);
    for (int k = 0; k < 3; ++k)
      target[k] += c.aim_offset[k];
    const double az = path_heading + c.azimuth_degrees * kPi / 180.0;
    const std::array<double, 3> eye{target[0] + c.distance * std::cos(az),
                                    target[1] + c.distance * std::sin(az), target[2] + c.height};
    return {eye, target};
  }

  // The centre smoothed by a Gaussian of sigma = smoothing / 2 over 33 fixed taps: a pure
  // function of t, so any frame alone frames the same.
  std::array<double, 3> smoothed_centre(double t) const {
    const double sigma = 0.5 * shot.camera.smoothing_seconds;
    if (!(sigma > 0)) return centre(t);
    std::array<double, 3> sum{0, 0, 0};
    double weight = 0;
    constexpr int kTaps = 33;
    for (int i = 0; i < kTaps; ++i) {
      const double u = -2.0 + 4.0 * i / (kTaps - 1);
      const double w = std::exp(-0.5 * u * u);
      const double ti = std::clamp(t + u * sigma, 0.0, performance->duration());
      const auto c = centre(ti);
      for (int k = 0; k < 3; ++k)
        sum[k] += w * c[k];
      weight += w;
    }
    for (double& x : sum)
      x /= weight;
    return sum;
  }
};

Production::Production(const shot::Shot& shot, const std::filesystem::path& cache_dir)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.shot = shot;
  CachedPlan cached;
  try {
    cached = cached_plan(shot.planner, cache_dir);
  } catch (const std::invalid_argument& e) {
    throw ProductionError(shot.file + ": " + e.what(), 2);
  }
  if (cached.plan.status != planner::PlanStatus::kFound)
    throw ProductionError(
        shot.file + ": " + planner::status_name(cached.plan.status) + ": " + cached.plan.reason,
        cached.plan.status == planner::PlanStatus::kNoPath ? 3 : 4);
  d.from_cache = cached.from_cache;
  try {
    CachedPerformance animated = cached_performance(shot, cached.plan, cache_dir);
    d.performance = std::move(animated.performance);
    d.performance_from_cache = animated.from_cache;
  } catch (const std::invalid_argument& e) {
    throw ProductionError(shot.file + ": " + e.what(), 2);
  }
  // As many frames as a frame list may name (pipeline/frame_list.h): 11.5 hours at 24 fps. A
  // longer shot is a typo in the rhythm, and listing its frames alone would take gigabytes.
  constexpr double kMaxShotFrames = 1e6;
  if (const double frames = d.performance->duration() * shot.animation.fps;
      !(frames < kMaxShotFrames)) {
    std::ostringstream what;
    what << shot.file << ": /lion/rhythm: the performance lasts " << d.performance->duration()
         << " s, " << frames << " frames at " << shot.animation.fps << " fps, more than the "
         << kMaxShotFrames << " a shot may have: shorten hold_beats or lead_in_beats, raise bpm, "
         << "or lower fps";
    throw ProductionError(what.str(), 2);
  }
  d.cast = std::make_unique<cast::Cast>(make_shot_cast(shot, *d.performance));
  const std::string config =
      shot.output.colour_config.empty() ? "" : shot.resolve(shot.output.colour_config).string();
  try {
    d.colour = std::make_unique<render::ColourConfig>(render::ColourConfig::load(config));
  } catch (const std::exception& e) {
    throw ProductionError(shot.file + ": /output/colour_config: " + e.what(), 2);
  }
  const auto a = d.centre(0.0), b = d.centre(d.performance->duration());
  d.path_heading = (a[0] == b[0] && a[1] == b[1]) ? 0.0 : std::atan2(b[1] - a[1], b[0] - a[0]);
  d.stage =
      make_stage(shot, *d.cast, *d.colour, d.camera_at(0.5 * d.performance->duration()).first);
  {
    const std::string lin = d.colour->linear_rec709(), work = d.colour->working_space();
    for (int i = 0; i < 3; ++i) {
      std::array<float, 3> c{0, 0, 0};
      c[i] = 1.0f;
      const auto w = lin.empty() ? c : d.colour->convert(c, lin, work);
      d.to_working[i] = render::RGB{w[0], w[1], w[2]};
    }
  }
  // The cast's textures and sheen (the stage took the factors): sRGB bytes to linear, then to
  // the working space.
  for (const cast::CastMember& member : d.cast->members())
    for (const cast::Material& am : member.character->asset().materials) {
      if (!am.base_color_texture && am.sheen_color == std::array<float, 3>{0, 0, 0}) continue;
      for (render::Material& m : d.stage.materials) {
        if (m.name != am.name) continue;
        if (const cast::TextureImage* image = am.base_color_texture.get()) {
          if (!m.base_colour_texture) {
            std::vector<float> rgb(image->rgb.size());
            for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
              std::array<float, 3> lin;
              for (int k = 0; k < 3; ++k) {
                const double c = image->rgb[i + k] / 255.0;
                lin[k] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
              }
              const render::RGB w =
                  lin[0] * d.to_working[0] + lin[1] * d.to_working[1] + lin[2] * d.to_working[2];
              rgb[i] = w.r, rgb[i + 1] = w.g, rgb[i + 2] = w.b;
            }
            m.base_colour_texture =
                std::make_shared<render::ImageTexture>(image->width, image->height, std::move(rgb));
          }
        }
        if (am.sheen_color != std::array<float, 3>{0, 0, 0}) {
          const auto& c = am.sheen_color;
          m.sheen_colour = c[0] * d.to_working[0] + c[1] * d.to_working[1] + c[2] * d.to_working[2];
          m.sheen_roughness = am.sheen_roughness;
        }
      }
    }
  if (shot.render.fur) {
    const cast::CostumeScheme* scheme =
        shot.animation.scheme.empty() ? nullptr : cast::find_costume_scheme(shot.animation.scheme);
    d.groom = std::make_unique<cast::Groom>(
        *d.cast, scheme ? cast::default_groom_regions(*scheme) : cast::default_groom_regions());
    for (const cast::GroomRegion& r : d.groom->regions()) {
      if (std::any_of(d.fur_materials.begin(), d.fur_materials.end(),
                      [&](const render::Material& m) { return m.name == r.material; }))
        continue;
      d.fur_materials.push_back(fur_material(r, d.working(r.colour)));
    }
  }
  if (shot.lighting.sky.type == shot::SkyInput::Type::kImage) {
    render::EnvironmentMapOptions env;
    env.intensity = float(shot.lighting.sky.intensity);
    env.rotation_degrees = float(shot.lighting.sky.rotation_degrees);
    try {
      d.stage.environment =
          render::load_environment_map(shot.resolve(shot.lighting.sky.image), *d.colour, env);
    } catch (const std::exception& e) {
      throw shot::ShotError(shot.file, shot.lighting.sky.pointer, shot.lighting.sky.line, e.what());
    }
  }
  // A camera that cannot render is bad input, said before any frame (the follow camera's
  // offsets are the same at every frame; the lion stays within reach)
  const auto [eye, target] = d.camera_at(0.0);
  if (const CameraProblem bad = camera_problem(shot.camera, eye, target); !bad.problem.empty())
    throw shot::ShotError(shot.file, bad.pointer, 0, bad.problem);
}

Production::~Production() = default;

const shot::Shot& Production::shot() const {
  return impl_->shot;
}
bool Production::plan_from_cache() const {
  return impl_->from_cache;
}
bool Production::performance_from_cache() const {
  return impl_->performance_from_cache;
}
std::size_t Production::steps() const {
  return impl_->performance->steps();
}
double Production::duration() const {
  return impl_->performance->duration();
}
const render::ColourConfig& Production::colour() const {
  return *impl_->colour;
}

std::vector<int> Production::all_frames() const {
  const int n = impl_->performance->frame_count(impl_->shot.animation.fps);
  std::vector<int> frames(std::size_t(std::max(n, 1)));
  for (std::size_t i = 0; i < frames.size(); ++i)
    frames[i] = impl_->shot.output.start_frame + int(i);
  return frames;
}

double Production::time_of(int frame) const {
  return double(frame - impl_->shot.output.start_frame) / impl_->shot.animation.fps;
}

render::Scene Production::scene(int frame) const {
  const Impl& d = *impl_;
  const shot::Shot& s = d.shot;
  render::Scene scene;
  scene.prototypes = {d.stage.prototype};
  scene.instances = {{0, render::Mat4::identity()}};
  scene.materials = d.stage.materials;
  scene.materials.insert(scene.materials.end(), d.fur_materials.begin(), d.fur_materials.end());
  scene.sun = d.stage.sun;
  scene.environment = d.stage.environment;

  // Meshes across the shutter: the scene's normalised time [0, 1] is the shutter interval.
  const double t = time_of(frame), half = 0.5 * s.render.shutter / s.animation.fps;
  const bool blur = s.render.motion_steps > 1 && half > 0;
  const anim::Performance& perf = *d.performance;
  const cast::FrameMeshes meshes = cast::skin_frame(
      d.cast->members(), [&](double ti) { return cast::lion_rig_at(perf, ti); },
      blur ? t - half : t, blur ? t + half : t, blur ? s.render.motion_steps : 1);
  for (std::size_t m = 0; m < meshes.steps.front().size(); ++m) {
    render::Mesh mesh;
    const cast::SkinnedMesh& first = meshes.steps.front()[m];
    mesh.name = first.name;
    mesh.material = first.material;
    mesh.indices = first.indices;
    for (std::size_t v = 0; v + 1 < first.uvs.size(); v += 2)
      mesh.uvs.push_back({first.uvs[v], first.uvs[v + 1]});
    for (const auto& step : meshes.steps) {
      const cast::SkinnedMesh& sm = step[m];
      std::vector<render::Vec3> p, n;
      p.reserve(sm.positions.size() / 3);
      n.reserve(sm.normals.size() / 3);
      for (std::size_t v = 0; v + 2 < sm.positions.size(); v += 3)
        p.push_back(y_up(sm.positions[v], sm.positions[v + 1], sm.positions[v + 2]));
      for (std::size_t v = 0; v + 2 < sm.normals.size(); v += 3)
        n.push_back(y_up(sm.normals[v], sm.normals[v + 1], sm.normals[v + 2]));
      mesh.positions.push_back(std::move(p));
      if (!n.empty()) mesh.normals.push_back(std::move(n));
    }
    scene.meshes.push_back(std::move(mesh));
  }

  // Fur on the skinned meshes, one Curves per region (its hair material), y up.
  if (d.groom) {
    const cast::Strands strands = d.groom->strands(meshes);
    const std::size_t pps = std::size_t(strands.points_per_strand);
    std::vector<render::Curves> fur(strands.region_names.size());
    std::vector<std::size_t> count(fur.size(), 0);
    for (std::uint16_t r : strands.region)
      ++count[r];
    for (std::size_t r = 0; r < fur.size(); ++r) {
      fur[r].name = "fur/" + strands.region_names[r];
      fur[r].material = strands.region_materials[r];
      fur[r].basis = render::Curves::Basis::kFlatLinear;  // sub-pixel fibres at shot distances
      fur[r].control_points.resize(strands.xyzr_per_step.size());
      for (auto& step : fur[r].control_points)
        step.reserve(count[r] * pps);
      fur[r].points_per_strand.assign(count[r], std::uint32_t(pps));
      fur[r].colours.reserve(count[r]);
    }
    for (std::size_t i = 0; i < strands.strand_count(); ++i) {
      render::Curves& c = fur[strands.region[i]];
      for (std::size_t k = 0; k < strands.xyzr_per_step.size(); ++k) {
        const float* p = &strands.xyzr_per_step[k][4 * pps * i];
        for (std::size_t j = 0; j < pps; ++j, p += 4)
          c.control_points[k].push_back({y_up(p[0], p[1], p[2]), p[3]});
      }
      const float* rgb = &strands.colour[3 * i];
      c.colours.push_back(d.working({rgb[0], rgb[1], rgb[2]}));
    }
    for (render::Curves& c : fur)
      if (!c.points_per_strand.empty()) scene.curves.push_back(std::move(c));
  }

  // Camera (looking straight down or up, Mat4::look_at turns the image's up to the shot's +y)
  const shot::CameraInput& c = s.camera;
  const auto [eye, target] = d.camera_at(t);
  if (const CameraProblem bad = camera_problem(c, eye, target); !bad.problem.empty())
    throw ProductionError(s.file + ": " + bad.pointer + ": " + bad.problem, 2);
  render::Camera& cam = scene.camera;
  cam.camera_to_world = render::Mat4::look_at(y_up(eye[0], eye[1], eye[2]),
                                              y_up(target[0], target[1], target[2]), {0, 1, 0});
  cam.focal_length_mm = float(c.focal_length_mm);
  cam.sensor_height_mm = float(c.sensor_height_mm);
  cam.f_stop = float(c.f_stop);
  if (c.focus_distance > 0) {
    cam.focus_distance = float(c.focus_distance);
  } else {  // on the lion (its centre) or its head prop: that point's depth along the view axis
    std::array<double, 3> l = d.centre(t);
    if (c.focus == shot::CameraInput::Focus::kLionHead) {
      const anim::Vec3 head = cast::lion_rig_at(perf, t).anchors[cast::kAnchorLionHead].translation;
      l = {head.x, head.y, head.z};
    }
    const double dx = l[0] - eye[0], dy = l[1] - eye[1], dz = l[2] - eye[2];
    const double vx = target[0] - eye[0], vy = target[1] - eye[1], vz = target[2] - eye[2];
    const double vl = std::sqrt(vx * vx + vy * vy + vz * vz);
    cam.focus_distance = float(std::max(0.1, (dx * vx + dy * vy + dz * vz) / vl));
  }
  cam.shutter_open = 0.0f;
  cam.shutter_close = blur ? 1.0f : 0.0f;
  return scene;
}

render::RenderSettings Production::settings(int frame, int threads) const {
  const shot::RenderInput& r = impl_->shot.render;
  render::RenderSettings s;
  s.width = r.width;
  s.height = r.height;
  s.spp = r.spp;
  s.max_bounces = s.max_diffuse_bounces = s.max_glossy_bounces = r.bounces;
  s.seed = r.seed;
  s.frame = frame;
  s.threads = threads > 0 ? threads : r.threads;
  return s;
}

namespace {

// The shot's character sources; a missing asset file is a ShotError naming its field.
cast::CastSources cast_sources(const shot::Shot& shot) {
  cast::CastSources sources;
  const auto& chars = shot.animation.characters;
  auto source = [&](const char* role) -> std::optional<cast::CharacterSource> {
    auto it = chars.find(role);
    if (it == chars.end()) return std::nullopt;
    const std::filesystem::path path = shot.resolve(it->second.asset);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw shot::ShotError(shot.file, it->second.pointer, it->second.line,
                            "character asset not found: " + path.string());
    return cast::CharacterSource{path, it->second.joint_map};
  };
  sources.head_dancer = source(chars.count("dancer") ? "dancer" : "head_dancer");
  sources.tail_dancer = source(chars.count("dancer") ? "dancer" : "tail_dancer");
  sources.costume = source("costume");
  if (!shot.animation.scheme.empty()) {
    sources.scheme = cast::find_costume_scheme(shot.animation.scheme);
    if (!sources.scheme) {
      std::string names;
      for (const cast::CostumeScheme& s : cast::costume_schemes())
        names += (names.empty() ? "" : ", ") + s.name;
      throw shot::ShotError(
          shot.file, shot.animation.scheme_pointer, shot.animation.scheme_line,
          "unknown costume scheme \"" + shot.animation.scheme + "\" (use " + names + ")");
    }
  }
  return sources;
}

}  // namespace

cast::Cast make_shot_cast(const shot::Shot& shot, const anim::Performance& performance) {
  const cast::CastSources sources = cast_sources(shot);
  try {
    return cast::make_cast(performance, sources);
  } catch (const std::exception& e) {
    // The error names the asset's file: blame the field that gave it.
    for (const auto& [role, c] : shot.animation.characters)
      if (std::string(e.what()).find(shot.resolve(c.asset).string()) != std::string::npos)
        throw shot::ShotError(shot.file, c.pointer, c.line, e.what());
    throw ProductionError(shot.file + ": " + e.what(), 2);
  }
}

std::string shot_name(const std::string& shot_file) {
  return std::filesystem::path(shot_file).stem().string();
}

std::filesystem::path expand_pattern(const std::string& pattern, const std::string& name,
                                     int frame) {
  std::string out = pattern;
  for (std::size_t at; (at = out.find("<shot>")) != std::string::npos;)
    out.replace(at, 6, name);
  const std::size_t first = out.find('#');
  if (first != std::string::npos) {
    std::size_t last = first;
    while (last < out.size() && out[last] == '#')
      ++last;
    std::string number = std::to_string(frame);
    if (number.size() < last - first) number.insert(0, last - first - number.size(), '0');
    out.replace(first, last - first, number);
  }
  return out;
}

std::filesystem::path frame_file(const std::string& pattern, const std::string& shot_file,
                                 int frame) {
  return expand_pattern(pattern, shot_name(shot_file), frame);
}

std::filesystem::path output_folder(const std::string& pattern, const std::string& shot_file) {
  const std::filesystem::path first = frame_file(pattern, shot_file, 0);
  return first.parent_path().empty() ? std::filesystem::path(".") : first.parent_path();
}

std::filesystem::path cache_folder(const std::string& pattern, const std::string& shot_file) {
  return output_folder(pattern, shot_file) / ".liondance-cache";
}

std::filesystem::path render_log_file(const std::string& pattern, const std::string& shot_file) {
  return output_folder(pattern, shot_file) / (shot_name(shot_file) + ".render.jsonl");
}

std::filesystem::path Production::frame_path(int frame) const {
  return frame_file(impl_->shot.output.pattern, impl_->shot.file, frame);
}

}  // namespace liondance::pipeline
