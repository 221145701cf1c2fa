#include "pipeline/frame_digest.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>

#include "core/fnv.h"
#include "pipeline/exact_double.h"
#include "pipeline/plan_cache.h"
#include "render/colour.h"
#include "render/embree_scene.h"

namespace liondance::pipeline {

namespace {

// One part's fields as "name=value" lines (doubles exact), hashed when done.
class Part {
 public:
  Part& add(const std::string& name, const std::string& value) {
    text_ += name + "=" + value + "\n";
    return *this;
  }
  Part& add(const std::string& name, double x) { return add(name, exact_double(x)); }
  Part& add(const std::string& name, int x) { return add(name, std::to_string(x)); }
  Part& add(const std::string& name, bool x) { return add(name, std::string(x ? "1" : "0")); }
  Part& add(const std::string& name, const std::array<double, 3>& v) {
    return add(name, exact_double(v[0]) + " " + exact_double(v[1]) + " " + exact_double(v[2]));
  }
  std::string hex() const {
    Fnv1a h;
    h.add(text_);
    return h.hex();
  }

 private:
  std::string text_;
};

// The files a .gltf names beside it (buffers, images), which decide its meshes as much as the
// .gltf itself; a .glb holds its own.
std::vector<std::filesystem::path> gltf_companions(const std::filesystem::path& asset) {
  std::vector<std::filesystem::path> out;
  if (asset.extension() != ".gltf") return out;
  std::ifstream in(asset);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object()) return out;
  for (const char* list : {"buffers", "images"}) {
    const auto it = j.find(list);
    if (it == j.end() || !it->is_array()) continue;
    for (const nlohmann::json& item : *it) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) != 0) out.push_back(asset.parent_path() / uri);
    }
  }
  return out;
}

std::string render_part(const shot::RenderInput& r) {
  Part p;
  p.add("width", r.width).add("height", r.height).add("spp", r.spp).add("bounces", r.bounces);
  std::string aovs;
  for (const std::string& a : r.aovs)
    aovs += a + ",";
  p.add("aovs", aovs).add("shutter", r.shutter).add("motion_steps", r.motion_steps);
  p.add("seed", std::to_string(r.seed)).add("half", r.half).add("compression", r.compression);
  p.add("fur", r.fur);
  return p.hex();
}

std::string camera_part(const shot::CameraInput& c) {
  Part p;
  p.add("mode", int(c.mode)).add("position", c.position).add("look_at", c.look_at);
  p.add("distance", c.distance).add("height", c.height).add("azimuth", c.azimuth_degrees);
  p.add("smoothing", c.smoothing_seconds).add("aim_offset", c.aim_offset);
  p.add("focal_length", c.focal_length_mm).add("sensor_height", c.sensor_height_mm);
  p.add("f_stop", c.f_stop).add("focus_distance", c.focus_distance);
  return p.hex();
}

std::string lighting_part(const shot::LightingInput& l) {
  Part p;
  const shot::SunInput& sun = l.sun;
  p.add("sun.enabled", sun.enabled).add("sun.elevation", sun.elevation_degrees);
  p.add("sun.azimuth", sun.azimuth_degrees).add("sun.irradiance", sun.irradiance);
  p.add("sun.colour", sun.colour).add("sun.angular_diameter", sun.angular_diameter_degrees);
  const shot::SkyInput& sky = l.sky;
  p.add("sky.type", int(sky.type)).add("sky.zenith", sky.zenith).add("sky.horizon", sky.horizon);
  p.add("sky.ground", sky.ground).add("sky.colour", sky.colour).add("sky.intensity", sky.intensity);
  p.add("sky.image", sky.image).add("sky.rotation", sky.rotation_degrees);
  for (const shot::LampInput& lamp : l.lamps) {
    p.add("lamp.position", lamp.position).add("lamp.radius", lamp.radius);
    p.add("lamp.colour", lamp.colour).add("lamp.intensity", lamp.intensity);
  }
  p.add("ground_colour", l.ground_colour);
  return p.hex();
}

std::string animation_part(const shot::Shot& shot) {
  Part p;
  for (const anim::RhythmField& f : anim::rhythm_fields())
    p.add(std::string("rhythm.") + f.name, shot.animation.rhythm.*f.member);
  p.add("fps", shot.animation.fps).add("start_frame", shot.output.start_frame);
  for (const auto& [role, c] : shot.animation.characters) {
    p.add("character." + role, c.asset);
    for (const auto& [from, to] : c.joint_map)
      p.add("character." + role + ".joint." + from, to);
  }
  return p.hex();
}

std::string assets_part(const shot::Shot& shot) {
  Part p;
  auto file = [&](const std::string& name, const std::filesystem::path& path) {
    const std::string d = file_digest(path);
    p.add(name, d.empty() ? "unreadable" : d);
  };
  for (const auto& [role, c] : shot.animation.characters) {
    const std::filesystem::path asset = shot.resolve(c.asset);
    file("character." + role, asset);
    for (const std::filesystem::path& companion : gltf_companions(asset))
      file("character." + role + "." + companion.filename().string(), companion);
  }
  if (shot.lighting.sky.type == shot::SkyInput::Type::kImage)
    file("sky.image", shot.resolve(shot.lighting.sky.image));
  return p.hex();
}

// The colour config the renderer loads (the shot's, else $OCIO, else the project's): its bytes.
std::string colour_part(const shot::Shot& shot) {
  try {
    const std::string config =
        shot.output.colour_config.empty() ? "" : shot.resolve(shot.output.colour_config).string();
    return file_digest(render::ColourConfig::load(config).source());
  } catch (const std::exception&) {
    return "";  // the renderer could not have loaded it either: not compared
  }
}

const std::map<std::string, std::string>& part_descriptions() {
  static const std::map<std::string, std::string> d{{"render", "render settings"},
                                                    {"camera", "camera"},
                                                    {"lighting", "lighting"},
                                                    {"animation", "animation"},
                                                    {"plan", "plan"},
                                                    {"assets", "asset files"},
                                                    {"colour", "colour config"},
                                                    {"build", "build of liondance"},
                                                    {"frame", "frame number"}};
  return d;
}

}  // namespace

std::string FrameDigest::value() const {
  Fnv1a h;
  h.add(text());
  return h.hex();
}

std::string FrameDigest::text() const {
  std::string out;
  for (const auto& [name, hex] : parts)
    out += (out.empty() ? "" : ";") + name + "=" + hex;
  return out;
}

std::string file_digest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  Fnv1a h;
  std::size_t size = 0;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    h.add(buffer, std::size_t(in.gcount()));
    size += std::size_t(in.gcount());
  }
  if (in.bad()) return "";
  return h.hex() + "-" + std::to_string(size);
}

ShotDigest::ShotDigest(const shot::Shot& shot, const std::string& build) {
  std::string build_part;
  if (!build.empty()) {
    Fnv1a h;
    h.add(build + " " + render::default_embree_config());
    build_part = h.hex();
  }
  shared_.parts = {{"render", render_part(shot.render)},
                   {"camera", camera_part(shot.camera)},
                   {"lighting", lighting_part(shot.lighting)},
                   {"animation", animation_part(shot)},
                   {"plan", plan_key(shot.planner)},
                   {"assets", assets_part(shot)},
                   {"colour", colour_part(shot)},
                   {"build", build_part}};
}

FrameDigest ShotDigest::frame(int frame) const {
  FrameDigest d = shared_;
  d.parts.emplace_back("frame", std::to_string(frame));
  return d;
}

std::string stale_reason(const FrameDigest& expected, const std::string& recorded_parts) {
  if (recorded_parts.empty())
    return "no record of the settings it was rendered with (an older liondance's frame)";
  std::map<std::string, std::string> recorded;
  std::size_t at = 0;
  while (at <= recorded_parts.size()) {
    std::size_t end = recorded_parts.find(';', at);
    if (end == std::string::npos) end = recorded_parts.size();
    const std::string item = recorded_parts.substr(at, end - at);
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos) recorded[item.substr(0, eq)] = item.substr(eq + 1);
    at = end + 1;
  }
  std::string differ;
  for (const auto& [name, hex] : expected.parts) {
    if (hex.empty()) continue;  // unknown here: not compared
    const auto r = recorded.find(name);
    if (r != recorded.end() && (r->second == hex || r->second.empty())) continue;
    const auto d = part_descriptions().find(name);
    differ += (differ.empty() ? "" : ", ") + (d == part_descriptions().end() ? name : d->second);
  }
  return differ.empty() ? "" : "rendered with other " + differ;
}

}  // namespace liondance::pipeline
