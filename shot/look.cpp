#include "shot/look.h"

#include <algorithm>

#include "shot/field_reader.h"

namespace liondance::shot::detail {

namespace {

using Kind = JsonValue::Kind;

class LookReader : public FieldReader {
 public:
  using FieldReader::FieldReader;

  void camera(const JsonValue& v, CameraInput& c) const {
    const std::string p = "/camera";
    expect(v, Kind::kObject, p);
    only<13>(v, p,
             {"mode", "position", "look_at", "distance", "height", "azimuth_degrees",
              "smoothing_seconds", "aim_offset", "focal_length_mm", "sensor_height_mm", "f_stop",
              "focus_distance", "type"});
    const JsonValue* mode = v.find("mode");
    if (!mode) mode = v.find("type");
    if (mode) {
      const std::string& m = string(*mode, p + (v.find("mode") ? "/mode" : "/type"));
      if (m == "follow")
        c.mode = CameraInput::Mode::kFollow;
      else if (m == "fixed")
        c.mode = CameraInput::Mode::kFixed;
      else
        fail(p + "/mode", mode->line, "unknown camera mode \"" + m + "\" (use follow or fixed)");
    }
    if (auto* x = v.find("position")) c.position = vec3(*x, p + "/position");
    if (auto* x = v.find("look_at")) c.look_at = vec3(*x, p + "/look_at");
    if (c.mode == CameraInput::Mode::kFixed && c.position == c.look_at)
      fail(p + "/look_at", v.line, "look_at is the camera's position");
    if (auto* x = v.find("aim_offset")) c.aim_offset = vec3(*x, p + "/aim_offset");
    if (auto* x = v.find("distance")) c.distance = number_in(*x, p + "/distance", 0.1, 1e4);
    if (auto* x = v.find("height")) c.height = number_in(*x, p + "/height", -1e3, 1e3);
    if (auto* x = v.find("azimuth_degrees"))
      c.azimuth_degrees = number_in(*x, p + "/azimuth_degrees", -360, 360);
    if (auto* x = v.find("smoothing_seconds"))
      c.smoothing_seconds = number_in(*x, p + "/smoothing_seconds", 0, 60);
    if (auto* x = v.find("focal_length_mm"))
      c.focal_length_mm = number_in(*x, p + "/focal_length_mm", 1, 2000);
    if (auto* x = v.find("sensor_height_mm"))
      c.sensor_height_mm = number_in(*x, p + "/sensor_height_mm", 1, 200);
    if (auto* x = v.find("f_stop")) {
      c.f_stop = number_in(*x, p + "/f_stop", 0, 256);
      if (c.f_stop > 0 && c.f_stop < 0.5)
        fail(p + "/f_stop", x->line, "expected 0 (pinhole) or an f-stop of at least 0.5");
    }
    if (auto* x = v.find("focus_distance"))
      c.focus_distance = number_in(*x, p + "/focus_distance", 0, 1e5);
  }

  std::array<double, 3> colour(const JsonValue& v, const std::string& p) const {
    std::array<double, 3> c = vec3(v, p);
    for (std::size_t i = 0; i < 3; ++i)
      if (c[i] < 0)
        fail(pointer_append(p, i), v.elements[i].line, "expected a non-negative colour component");
    return c;
  }

  void lighting(const JsonValue& v, LightingInput& l) const {
    const std::string p = "/lighting";
    expect(v, Kind::kObject, p);
    only<4>(v, p, {"sun", "sky", "ground_colour", "lamps"});
    if (auto* x = v.find("lamps")) {
      expect(*x, Kind::kArray, p + "/lamps");
      for (std::size_t i = 0; i < x->elements.size(); ++i) {
        const JsonValue& e = x->elements[i];
        const std::string q = pointer_append(p + "/lamps", i);
        expect(e, Kind::kObject, q);
        only<4>(e, q, {"position", "radius", "colour", "intensity"});
        LampInput lamp;
        lamp.position = vec3(member(e, q, "position"), q + "/position");
        if (auto* y = e.find("radius")) lamp.radius = number_in(*y, q + "/radius", 0.001, 100);
        if (auto* y = e.find("colour")) lamp.colour = colour(*y, q + "/colour");
        if (auto* y = e.find("intensity")) lamp.intensity = number_in(*y, q + "/intensity", 0, 1e9);
        l.lamps.push_back(lamp);
      }
    }
    if (auto* x = v.find("ground_colour")) l.ground_colour = colour(*x, p + "/ground_colour");
    if (auto* s = v.find("sun")) {
      const std::string q = p + "/sun";
      expect(*s, Kind::kObject, q);
      only<6>(*s, q,
              {"enabled", "elevation_degrees", "azimuth_degrees", "irradiance", "colour",
               "angular_diameter_degrees"});
      SunInput& sun = l.sun;
      if (auto* x = s->find("enabled")) sun.enabled = boolean(*x, q + "/enabled");
      if (auto* x = s->find("elevation_degrees"))
        sun.elevation_degrees = number_in(*x, q + "/elevation_degrees", -90, 90);
      if (auto* x = s->find("azimuth_degrees"))
        sun.azimuth_degrees = number_in(*x, q + "/azimuth_degrees", -360, 360);
      if (auto* x = s->find("irradiance"))
        sun.irradiance = number_in(*x, q + "/irradiance", 0, 1e6);
      if (auto* x = s->find("colour")) sun.colour = colour(*x, q + "/colour");
      if (auto* x = s->find("angular_diameter_degrees"))
        sun.angular_diameter_degrees = number_in(*x, q + "/angular_diameter_degrees", 0.01, 30);
    }
    if (auto* s = v.find("sky")) {
      const std::string q = p + "/sky";
      expect(*s, Kind::kObject, q);
      only<8>(*s, q,
              {"type", "zenith", "horizon", "ground", "colour", "intensity", "image",
               "rotation_degrees"});
      SkyInput& sky = l.sky;
      if (auto* x = s->find("type")) {
        const std::string& t = string(*x, q + "/type");
        if (t == "gradient")
          sky.type = SkyInput::Type::kGradient;
        else if (t == "uniform")
          sky.type = SkyInput::Type::kUniform;
        else if (t == "image")
          sky.type = SkyInput::Type::kImage;
        else if (t == "none")
          sky.type = SkyInput::Type::kNone;
        else
          fail(q + "/type", x->line,
               "unknown sky \"" + t + "\" (use gradient, uniform, image or none)");
      }
      if (auto* x = s->find("zenith")) sky.zenith = colour(*x, q + "/zenith");
      if (auto* x = s->find("horizon")) sky.horizon = colour(*x, q + "/horizon");
      if (auto* x = s->find("ground")) sky.ground = colour(*x, q + "/ground");
      if (auto* x = s->find("colour")) sky.colour = colour(*x, q + "/colour");
      if (auto* x = s->find("intensity")) sky.intensity = number_in(*x, q + "/intensity", 0, 1e6);
      if (auto* x = s->find("rotation_degrees"))
        sky.rotation_degrees = number_in(*x, q + "/rotation_degrees", -360, 360);
      if (auto* x = s->find("image")) {
        sky.image = string(*x, q + "/image");
        sky.pointer = q + "/image";
        sky.line = x->line;
        if (!s->find("type")) sky.type = SkyInput::Type::kImage;
      }
      if (sky.type == SkyInput::Type::kImage && sky.image.empty())
        fail(q + "/image", s->line, "a sky of type image needs an image (a lat-long EXR)");
    }
  }

  void render(const JsonValue& v, RenderInput& r) const {
    const std::string p = "/render";
    expect(v, Kind::kObject, p);
    only<11>(v, p,
             {"width", "height", "spp", "bounces", "aovs", "shutter", "motion_steps", "seed",
              "half", "compression", "threads"});
    if (auto* x = v.find("width")) r.width = integer_in(*x, p + "/width", 1, 16384);
    if (auto* x = v.find("height")) r.height = integer_in(*x, p + "/height", 1, 16384);
    if (auto* x = v.find("spp")) r.spp = integer_in(*x, p + "/spp", 1, 1 << 20);
    if (auto* x = v.find("bounces")) r.bounces = integer_in(*x, p + "/bounces", 0, 1024);
    if (auto* x = v.find("shutter")) r.shutter = number_in(*x, p + "/shutter", 0, 1);
    if (auto* x = v.find("motion_steps"))
      r.motion_steps = integer_in(*x, p + "/motion_steps", 1, 16);
    if (auto* x = v.find("seed"))
      r.seed = std::uint32_t(integer_in(*x, p + "/seed", 0, 2147483647));
    if (auto* x = v.find("half")) r.half = boolean(*x, p + "/half");
    if (auto* x = v.find("threads")) r.threads = integer_in(*x, p + "/threads", 0, 4096);
    if (auto* x = v.find("compression")) {
      r.compression = string(*x, p + "/compression");
      static constexpr std::string_view kKnown[] = {"zip", "piz", "dwaa", "none"};
      if (std::find(std::begin(kKnown), std::end(kKnown), r.compression) == std::end(kKnown))
        fail(p + "/compression", x->line,
             "unknown compression \"" + r.compression + "\" (use zip, piz, dwaa or none)");
    }
    if (auto* x = v.find("aovs")) {
      expect(*x, Kind::kArray, p + "/aovs");
      static constexpr std::string_view kKnown[] = {"albedo", "N", "Z", "P", "samples", "variance"};
      r.aovs.clear();
      for (std::size_t i = 0; i < x->elements.size(); ++i) {
        const std::string at = pointer_append(p + "/aovs", i);
        const std::string& name = string(x->elements[i], at);
        if (std::find(std::begin(kKnown), std::end(kKnown), name) == std::end(kKnown))
          fail(at, x->elements[i].line,
               "unknown AOV \"" + name + "\" (use albedo, N, Z, P, samples, variance)");
        if (std::find(r.aovs.begin(), r.aovs.end(), name) != r.aovs.end())
          fail(at, x->elements[i].line, "AOV \"" + name + "\" listed twice");
        r.aovs.push_back(name);
      }
    }
  }

  void output(const JsonValue& v, OutputInput& o) const {
    const std::string p = "/output";
    if (v.kind == Kind::kString) {  // shorthand: just the pattern
      o.pattern = v.text;
    } else {
      expect(v, Kind::kObject, p);
      only<6>(v, p, {"pattern", "frames", "start_frame", "colour_config", "display", "view"});
      if (auto* x = v.find("pattern")) o.pattern = string(*x, p + "/pattern");
      if (auto* x = v.find("frames")) {
        o.frames = string(*x, p + "/frames");
        o.frames_line = x->line;
      }
      if (auto* x = v.find("start_frame"))
        o.start_frame = integer_in(*x, p + "/start_frame", 0, 9999999);
      if (auto* x = v.find("colour_config")) o.colour_config = string(*x, p + "/colour_config");
      if (auto* x = v.find("display")) o.display = string(*x, p + "/display");
      if (auto* x = v.find("view")) o.view = string(*x, p + "/view");
    }
    const std::string at = v.kind == Kind::kString ? p : p + "/pattern";
    const std::string problem = output_pattern_problem(o.pattern);
    if (!problem.empty()) fail(at, v.line, problem);
  }
};

}  // namespace

void read_look(const JsonValue& root, Shot& shot) {
  const LookReader r(shot.file);
  if (auto* v = root.find("camera")) r.camera(*v, shot.camera);
  if (auto* v = root.find("lighting")) r.lighting(*v, shot.lighting);
  if (auto* v = root.find("render")) r.render(*v, shot.render);
  if (auto* v = root.find("output")) r.output(*v, shot.output);
  if (auto* v = root.find("frames")) {
    shot.output.frames = r.string(*v, "/frames");
    shot.output.frames_pointer = "/frames";
    shot.output.frames_line = v->line;
  }
}

}  // namespace liondance::shot::detail
