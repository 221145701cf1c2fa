#include "shot/look.h"

#include <algorithm>

#include "shot/field_reader.h"

namespace liondance::shot::detail {

namespace {

using Kind = JsonValue::Kind;

// Bounds that keep every value the renderer derives from these finite in float: positions
// within 1e6 m (as the piles'), emitted colours up to 1e4 a component (times the largest
// irradiance or intensity, and over the smallest sun disc, far below float's 3.4e38), and
// reflectances at most 1 (a floor giving back more light than reaches it multiplies a path's
// throughput at every bounce).
constexpr double kMaxMetres = 1e6;
constexpr double kMaxColour = 1e4;

class LookReader : public FieldReader {
 public:
  using FieldReader::FieldReader;

  void camera(const JsonValue& v, CameraInput& c) const {
    const std::string p = "/camera";
    expect(v, Kind::kObject, p);
    only(v, p,
         {"mode", "position", "look_at", "distance", "height", "azimuth_degrees",
          "smoothing_seconds", "aim_offset", "focal_length_mm", "sensor_height_mm", "f_stop",
          "focus_distance", "focus", "keys", "type"});
    const char* mode_key = v.find("mode") ? "mode" : "type";
    field(v, p, mode_key, [&](const JsonValue& x, const std::string& at) {
      const std::string& m = string(x, at);
      if (m == "follow")
        c.mode = CameraInput::Mode::kFollow;
      else if (m == "fixed")
        c.mode = CameraInput::Mode::kFixed;
      else if (m == "keyed")
        c.mode = CameraInput::Mode::kKeyed;
      else
        fail(at, x.line, "unknown camera mode \"" + m + "\" (use follow, fixed or keyed)");
    });
    // Keys make a keyed camera unless the mode says otherwise.
    field(v, p, "keys", [&](const JsonValue& x, const std::string& at) {
      if (!v.find(mode_key)) c.mode = CameraInput::Mode::kKeyed;
      c.keys = keys(x, at);
    });
    if (c.mode == CameraInput::Mode::kKeyed && !v.find("keys"))
      report(p + "/keys", v.line, "a keyed camera needs keys: at least 2 of them");
    if (c.mode != CameraInput::Mode::kKeyed && !c.keys.empty())
      report(p + "/keys", v.find("keys")->line, "keys are for a keyed camera (mode \"keyed\")");
    field(v, p, "focus", [&](const JsonValue& x, const std::string& at) {
      const std::string& f = string(x, at);
      if (f == "lion")
        c.focus = CameraInput::Focus::kLion;
      else if (f == "lion_head")
        c.focus = CameraInput::Focus::kLionHead;
      else
        fail(at, x.line, "unknown focus \"" + f + "\" (use lion or lion_head)");
    });
    auto position = [&](std::array<double, 3>& out) {
      return [&](const JsonValue& x, const std::string& at) {
        out = vec3(x, at, -kMaxMetres, kMaxMetres);
      };
    };
    const bool positioned = field(v, p, "position", position(c.position));
    const bool aimed = field(v, p, "look_at", position(c.look_at));
    const bool placed = positioned && aimed;
    if (placed && c.mode == CameraInput::Mode::kFixed && c.position == c.look_at)
      report(p + "/look_at", v.line, "look_at is the camera's position");
    field(v, p, "aim_offset", position(c.aim_offset));
    auto number = [&](double& out, double lo, double hi) {
      return [&, lo, hi](const JsonValue& x, const std::string& at) {
        out = number_in(x, at, lo, hi);
      };
    };
    field(v, p, "distance", number(c.distance, 0.1, 1e4));
    field(v, p, "height", number(c.height, -1e3, 1e3));
    field(v, p, "azimuth_degrees", number(c.azimuth_degrees, -360, 360));
    field(v, p, "smoothing_seconds", number(c.smoothing_seconds, 0, 60));
    field(v, p, "focal_length_mm", number(c.focal_length_mm, 1, 2000));
    field(v, p, "sensor_height_mm", number(c.sensor_height_mm, 1, 200));
    field(v, p, "f_stop", [&](const JsonValue& x, const std::string& at) {
      c.f_stop = number_in(x, at, 0, 256);
      if (c.f_stop > 0 && c.f_stop < 0.5)
        fail(at, x.line, "expected 0 (pinhole) or an f-stop of at least 0.5");
    });
    field(v, p, "focus_distance", number(c.focus_distance, 0, 1e5));
    if (v.find("focus") && c.focus_distance > 0)
      report(p + "/focus", v.find("focus")->line,
             "give focus (a tracked subject) or focus_distance (metres), not both");
  }

  // camera.keys: at least two, each finite, their times strictly increasing.
  std::vector<CameraKey> keys(const JsonValue& x, const std::string& p) const {
    expect(x, Kind::kArray, p);
    if (x.elements.size() < 2)
      fail(p, x.line, "expected at least 2 camera keys, got " + std::to_string(x.elements.size()));
    std::vector<CameraKey> out;
    bool all = true;
    for (std::size_t i = 0; i < x.elements.size(); ++i) {
      const JsonValue& e = x.elements[i];
      const std::string q = pointer_append(p, i);
      CameraKey key;
      all = attempt([&] {
              expect(e, Kind::kObject, q);
              only(e, q, {"time", "position", "look_at"});
              bool ok =
                  attempt([&] { key.time = number_in(member(e, q, "time"), q + "/time", 0, 1e6); });
              ok = attempt([&] {
                     key.position =
                         vec3(member(e, q, "position"), q + "/position", -kMaxMetres, kMaxMetres);
                   }) &&
                   ok;
              ok = attempt([&] {
                     key.look_at =
                         vec3(member(e, q, "look_at"), q + "/look_at", -kMaxMetres, kMaxMetres);
                   }) &&
                   ok;
              if (!ok) return;
              if (key.position == key.look_at)
                fail(q + "/look_at", e.line, "look_at is the key's position");
              if (!out.empty() && !(key.time > out.back().time))
                fail(q + "/time", e.find("time")->line,
                     "camera keys must be sorted by time: " + number_text(key.time) +
                         " does not come after " + number_text(out.back().time));
            }) &&
            all;
      out.push_back(key);
    }
    if (!all) out.clear();
    return out;
  }

  // An emitted colour (a light's tint, the sky's radiance).
  auto emitted(std::array<double, 3>& out) const {
    return [this, &out](const JsonValue& x, const std::string& at) {
      out = vec3(x, at, 0, kMaxColour);
    };
  }

  // A surface's reflectance.
  auto reflectance(std::array<double, 3>& out) const {
    return [this, &out](const JsonValue& x, const std::string& at) { out = vec3(x, at, 0, 1); };
  }

  void lighting(const JsonValue& v, LightingInput& l) const {
    const std::string p = "/lighting";
    expect(v, Kind::kObject, p);
    only(v, p, {"sun", "sky", "ground_colour", "lamps"});
    field(v, p, "lamps", [&](const JsonValue& x, const std::string& at) { lamps(x, at, l); });
    field(v, p, "ground_colour", reflectance(l.ground_colour));
    field(v, p, "sun", [&](const JsonValue& x, const std::string& at) { sun(x, at, l.sun); });
    field(v, p, "sky", [&](const JsonValue& x, const std::string& at) { sky(x, at, l.sky); });
  }

  void lamps(const JsonValue& x, const std::string& p, LightingInput& l) const {
    expect(x, Kind::kArray, p);
    for (std::size_t i = 0; i < x.elements.size(); ++i) {
      const JsonValue& e = x.elements[i];
      const std::string q = pointer_append(p, i);
      LampInput lamp;
      attempt([&] {
        expect(e, Kind::kObject, q);
        only(e, q, {"position", "radius", "colour", "intensity"});
        attempt([&] {
          lamp.position = vec3(member(e, q, "position"), q + "/position", -kMaxMetres, kMaxMetres);
        });
        field(e, q, "radius", [&](const JsonValue& y, const std::string& at) {
          lamp.radius = number_in(y, at, 0.001, 100);
        });
        field(e, q, "colour", emitted(lamp.colour));
        field(e, q, "intensity", [&](const JsonValue& y, const std::string& at) {
          lamp.intensity = number_in(y, at, 0, 1e9);
        });
      });
      l.lamps.push_back(lamp);
    }
  }

  void sun(const JsonValue& s, const std::string& q, SunInput& sun) const {
    expect(s, Kind::kObject, q);
    only(s, q,
         {"enabled", "elevation_degrees", "azimuth_degrees", "irradiance", "colour",
          "angular_diameter_degrees"});
    auto number = [&](double& out, double lo, double hi) {
      return [&, lo, hi](const JsonValue& x, const std::string& at) {
        out = number_in(x, at, lo, hi);
      };
    };
    field(s, q, "enabled",
          [&](const JsonValue& x, const std::string& at) { sun.enabled = boolean(x, at); });
    field(s, q, "elevation_degrees", number(sun.elevation_degrees, -90, 90));
    field(s, q, "azimuth_degrees", number(sun.azimuth_degrees, -360, 360));
    field(s, q, "irradiance", number(sun.irradiance, 0, 1e6));
    field(s, q, "colour", emitted(sun.colour));
    field(s, q, "angular_diameter_degrees", number(sun.angular_diameter_degrees, 0.01, 30));
  }

  void sky(const JsonValue& s, const std::string& q, SkyInput& sky) const {
    expect(s, Kind::kObject, q);
    only(s, q,
         {"type", "zenith", "horizon", "ground", "colour", "intensity", "image", "rotation_degrees",
          "model", "turbidity"});
    const bool typed = field(s, q, "type", [&](const JsonValue& x, const std::string& at) {
      const std::string& t = string(x, at);
      if (t == "gradient")
        sky.type = SkyInput::Type::kGradient;
      else if (t == "uniform")
        sky.type = SkyInput::Type::kUniform;
      else if (t == "image")
        sky.type = SkyInput::Type::kImage;
      else if (t == "preetham" || t == "physical")
        sky.type = SkyInput::Type::kPreetham;
      else if (t == "none")
        sky.type = SkyInput::Type::kNone;
      else
        fail(at, x.line,
             "unknown sky \"" + t +
                 "\" (use gradient, uniform, image, preetham (or physical) or none)");
    });
    // {"type": "physical", "model": "preetham"} says the same as {"type": "preetham"}: the
    // one physical model there is.
    field(s, q, "model", [&](const JsonValue& x, const std::string& at) {
      if (string(x, at) != "preetham")
        fail(at, x.line, "unknown sky model \"" + x.text + "\" (use preetham)");
      if (!s.find("type")) sky.type = SkyInput::Type::kPreetham;
      if (sky.type != SkyInput::Type::kPreetham)
        fail(at, x.line, "a model is for a physical sky (type \"preetham\" or \"physical\")");
    });
    field(s, q, "turbidity", [&](const JsonValue& x, const std::string& at) {
      sky.turbidity = number_in(x, at, 1.7, 10);
    });
    field(s, q, "zenith", emitted(sky.zenith));
    field(s, q, "horizon", emitted(sky.horizon));
    field(s, q, "ground", emitted(sky.ground));
    field(s, q, "colour", emitted(sky.colour));
    field(s, q, "intensity", [&](const JsonValue& x, const std::string& at) {
      sky.intensity = number_in(x, at, 0, 1e6);
    });
    field(s, q, "rotation_degrees", [&](const JsonValue& x, const std::string& at) {
      sky.rotation_degrees = number_in(x, at, -360, 360);
    });
    const bool imaged = field(s, q, "image", [&](const JsonValue& x, const std::string& at) {
      sky.image = string(x, at);
      sky.pointer = at;
      sky.line = x.line;
      if (!s.find("type")) sky.type = SkyInput::Type::kImage;
    });
    if (typed && imaged && sky.type == SkyInput::Type::kImage && sky.image.empty())
      report(q + "/image", s.line, "a sky of type image needs an image (a lat-long EXR)");
  }

  void set(const JsonValue& v, SetInput& set) const {
    const std::string p = "/set";
    expect(v, Kind::kObject, p);
    only(v, p, {"floor", "backdrop"});
    field(v, p, "floor",
          [&](const JsonValue& x, const std::string& at) { floor(x, at, set.floor); });
    field(v, p, "backdrop",
          [&](const JsonValue& x, const std::string& at) { backdrop(x, at, set.backdrop); });
  }

  void floor(const JsonValue& v, const std::string& p, FloorInput& f) const {
    expect(v, Kind::kObject, p);
    only(v, p, {"type", "colour", "board_width", "board_length"});
    field(v, p, "type", [&](const JsonValue& x, const std::string& at) {
      const std::string& t = string(x, at);
      if (t == "plain")
        f.type = FloorInput::Type::kPlain;
      else if (t == "wood")
        f.type = FloorInput::Type::kWood;
      else if (t == "painted")
        f.type = FloorInput::Type::kPainted;
      else
        fail(at, x.line, "unknown floor \"" + t + "\" (use plain, wood or painted)");
    });
    field(v, p, "colour",
          [&](const JsonValue& x, const std::string& at) { f.colour = vec3(x, at, 0, 1); });
    field(v, p, "board_width", [&](const JsonValue& x, const std::string& at) {
      f.board_width = number_in(x, at, 0.02, 2);
    });
    field(v, p, "board_length", [&](const JsonValue& x, const std::string& at) {
      f.board_length = number_in(x, at, 0.1, 20);
    });
  }

  void backdrop(const JsonValue& v, const std::string& p, BackdropInput& b) const {
    expect(v, Kind::kObject, p);
    only(v, p, {"type", "colour", "height", "distance", "azimuth_degrees"});
    field(v, p, "type", [&](const JsonValue& x, const std::string& at) {
      const std::string& t = string(x, at);
      if (t == "none")
        b.type = BackdropInput::Type::kNone;
      else if (t == "wall")
        b.type = BackdropInput::Type::kWall;
      else if (t == "cyclorama")
        b.type = BackdropInput::Type::kCyclorama;
      else
        fail(at, x.line, "unknown backdrop \"" + t + "\" (use none, wall or cyclorama)");
    });
    field(v, p, "colour", reflectance(b.colour));
    field(v, p, "height", [&](const JsonValue& x, const std::string& at) {
      b.height = number_in(x, at, 0.5, 100);
    });
    field(v, p, "distance", [&](const JsonValue& x, const std::string& at) {
      b.distance = number_in(x, at, 0.5, 1000);
    });
    field(v, p, "azimuth_degrees", [&](const JsonValue& x, const std::string& at) {
      b.azimuth_degrees = number_in(x, at, -360, 360);
    });
  }

  void render(const JsonValue& v, RenderInput& r) const {
    const std::string p = "/render";
    expect(v, Kind::kObject, p);
    only(v, p,
         {"width", "height", "spp", "bounces", "aovs", "shutter", "motion_steps", "seed", "half",
          "compression", "threads", "fur"});
    auto whole = [&](int& out, int lo, int hi) {
      return [&, lo, hi](const JsonValue& x, const std::string& at) {
        out = integer_in(x, at, lo, hi);
      };
    };
    field(v, p, "width", whole(r.width, 1, 16384));
    field(v, p, "height", whole(r.height, 1, 16384));
    field(v, p, "spp", whole(r.spp, 1, 1 << 20));
    field(v, p, "bounces", whole(r.bounces, 0, 1024));
    field(v, p, "shutter",
          [&](const JsonValue& x, const std::string& at) { r.shutter = number_in(x, at, 0, 1); });
    field(v, p, "motion_steps", whole(r.motion_steps, 1, 16));
    field(v, p, "seed", [&](const JsonValue& x, const std::string& at) {
      r.seed = std::uint32_t(integer_in(x, at, 0, 2147483647));
    });
    field(v, p, "half",
          [&](const JsonValue& x, const std::string& at) { r.half = boolean(x, at); });
    field(v, p, "threads", whole(r.threads, 0, 4096));
    field(v, p, "fur", [&](const JsonValue& x, const std::string& at) { r.fur = boolean(x, at); });
    field(v, p, "compression", [&](const JsonValue& x, const std::string& at) {
      r.compression = string(x, at);
      static constexpr std::string_view kKnown[] = {"zip", "piz", "dwaa", "none"};
      if (std::find(std::begin(kKnown), std::end(kKnown), r.compression) == std::end(kKnown))
        fail(at, x.line,
             "unknown compression \"" + r.compression + "\" (use zip, piz, dwaa or none)");
    });
    field(v, p, "aovs", [&](const JsonValue& x, const std::string& p_aovs) {
      expect(x, Kind::kArray, p_aovs);
      static constexpr std::string_view kKnown[] = {"albedo", "N", "Z", "P", "samples", "variance"};
      r.aovs.clear();
      for (std::size_t i = 0; i < x.elements.size(); ++i) {
        const std::string at = pointer_append(p_aovs, i);
        attempt([&] {
          const std::string& name = string(x.elements[i], at);
          if (std::find(std::begin(kKnown), std::end(kKnown), name) == std::end(kKnown))
            fail(at, x.elements[i].line,
                 "unknown AOV \"" + name + "\" (use albedo, N, Z, P, samples, variance)");
          if (std::find(r.aovs.begin(), r.aovs.end(), name) != r.aovs.end())
            fail(at, x.elements[i].line, "AOV \"" + name + "\" listed twice");
          r.aovs.push_back(name);
        });
      }
    });
  }

  void output(const JsonValue& v, OutputInput& o) const {
    const std::string p = "/output";
    bool patterned = true;
    if (v.kind == Kind::kString) {  // shorthand: just the pattern
      o.pattern = v.text;
    } else {
      expect(v, Kind::kObject, p);
      only(v, p, {"pattern", "frames", "start_frame", "colour_config", "display", "view"});
      patterned = field(v, p, "pattern", [&](const JsonValue& x, const std::string& at) {
        o.pattern = string(x, at);
      });
      field(v, p, "frames", [&](const JsonValue& x, const std::string& at) {
        o.frames = string(x, at);
        o.frames_line = x.line;
      });
      field(v, p, "start_frame", [&](const JsonValue& x, const std::string& at) {
        o.start_frame = integer_in(x, at, 0, 9999999);
      });
      for (const auto& named : {std::pair{"colour_config", &o.colour_config},
                                std::pair{"display", &o.display}, std::pair{"view", &o.view}}) {
        std::string* out = named.second;
        field(v, p, named.first,
              [&](const JsonValue& x, const std::string& at) { *out = string(x, at); });
      }
    }
    const std::string at = v.kind == Kind::kString ? p : p + "/pattern";
    const std::string problem = output_pattern_problem(o.pattern);
    if (patterned && !problem.empty()) fail(at, v.line, problem);
  }
};

}  // namespace

void read_look(const JsonValue& root, Shot& shot, Problems& problems) {
  const LookReader r(shot.file, problems);
  r.field(root, "", "camera",
          [&](const JsonValue& v, const std::string&) { r.camera(v, shot.camera); });
  r.field(root, "", "lighting",
          [&](const JsonValue& v, const std::string&) { r.lighting(v, shot.lighting); });
  r.field(root, "", "set", [&](const JsonValue& v, const std::string&) { r.set(v, shot.set); });
  r.field(root, "", "render",
          [&](const JsonValue& v, const std::string&) { r.render(v, shot.render); });
  r.field(root, "", "output",
          [&](const JsonValue& v, const std::string&) { r.output(v, shot.output); });
  r.field(root, "", "frames", [&](const JsonValue& v, const std::string& at) {
    shot.output.frames = r.string(v, at);
    shot.output.frames_pointer = at;
    shot.output.frames_line = v.line;
  });
}

}  // namespace liondance::shot::detail
