#include "shot/shot.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "planner/layout.h"
#include "shot/field_reader.h"
#include "shot/json_source.h"
#include "shot/look.h"

namespace liondance::shot {

namespace {

std::string error_message(const std::string& file, const std::string& pointer, int line,
                          const std::string& problem) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!pointer.empty()) out += pointer + ": ";
  return out + problem;
}

}  // namespace

ShotError::ShotError(std::string file, std::string pointer, int line, const std::string& problem)
    : std::runtime_error(error_message(file, pointer, line, problem)),
      file_(std::move(file)),
      pointer_(std::move(pointer)),
      problem_(problem),
      line_(line) {}

namespace {

using detail::JsonValue;
using detail::pointer_append;

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Turns the line-annotated JSON tree into a PlannerInput; every failure names the field.
class Reader : public detail::FieldReader {
 public:
  explicit Reader(const std::string& file) : FieldReader(file) {}

  // Piles explicitly, or a generated layout (which also gives the start and goal, unless
  // the lion section names its own).
  PlannerInput read(const JsonValue& root) {
    expect(root, Kind::kObject, "");
    PlannerInput input;
    const JsonValue* layout = root.find("layout");
    const JsonValue* lion = root.find("lion");
    if (lion) expect(*lion, Kind::kObject, "/lion");
    if (lion)
      if (const JsonValue* limits = lion->find("limits"))
        input.limits = read_limits(*limits, "/lion/limits");
    if (lion)
      if (const JsonValue* costs = lion->find("costs"))
        input.costs = read_costs(*costs, "/lion/costs");
    if (layout && root.find("piles"))
      fail("/layout", layout->line, "give either piles or layout, not both");
    if (layout) {
      const planner::Layout generated = read_layout(*layout, "/layout", input.limits);
      input.piles = generated.piles;
      input.start = generated.start;
      input.goal = generated.goal;
    } else {
      input.piles = read_piles(member(root, "", "piles"), "/piles");
      if (!lion) member(root, "", "lion");
    }
    if (lion && (!layout || lion->find("start")))
      input.start = read_configuration(member(*lion, "/lion", "start"), "/lion/start", input.piles);
    if (lion && (!layout || lion->find("goal")))
      input.goal = read_configuration(member(*lion, "/lion", "goal"), "/lion/goal", input.piles);
    return input;
  }

  planner::Layout read_layout(const JsonValue& v, const std::string& pointer,
                              const planner::Limits& limits) const {
    expect(v, Kind::kObject, pointer);
    only<4>(v, pointer, {"kind", "seed", "count", "tall"});
    planner::LayoutOptions options;
    if (const JsonValue* kind = v.find("kind")) {
      const std::string& name = string(*kind, pointer + "/kind");
      auto k = planner::layout_from_name(name);
      if (!k)
        fail(pointer + "/kind", kind->line,
             "unknown layout \"" + name + "\" (use competition, grid, quincunx or random)");
      options.kind = *k;
    }
    if (const JsonValue* seed = v.find("seed"))
      options.seed = std::uint64_t(integer_in(*seed, pointer + "/seed", 0, 2147483647));
    if (const JsonValue* count = v.find("count"))
      options.count = integer_in(*count, pointer + "/count", 1, 100000);
    if (const JsonValue* tall = v.find("tall"))
      options.tall = integer_in(*tall, pointer + "/tall", 0, 64);
    try {
      return planner::generate_layout(options, limits);
    } catch (const std::exception& e) {
      fail(pointer, v.line, e.what());
    }
  }

  // lion.rhythm, lion.characters and fps; every field optional.
  AnimationInput read_animation(const JsonValue& root) const {
    AnimationInput a;
    if (const JsonValue* fps = root.find("fps")) {
      a.fps = positive_number(*fps, "/fps");
      if (a.fps > 1000)
        fail("/fps", fps->line, "expected at most 1000 frames a second, got " + fps->text);
    }
    const JsonValue* lion = root.find("lion");
    if (!lion) return a;
    if (const JsonValue* r = lion->find("rhythm")) a.rhythm = read_rhythm(*r, "/lion/rhythm");
    if (const JsonValue* c = lion->find("characters"))
      a.characters = read_characters(*c, "/lion/characters");
    return a;
  }

 private:
  planner::Piles read_piles(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kArray, pointer);
    if (v.elements.empty()) fail(pointer, v.line, "expected at least one pile");
    if (v.elements.size() > planner::kMaxPiles)
      fail(pointer, v.line,
           "too many piles: " + std::to_string(v.elements.size()) + ", at most " +
               std::to_string(planner::kMaxPiles));
    planner::Piles piles;
    piles.reserve(v.elements.size());
    for (std::size_t i = 0; i < v.elements.size(); ++i) {
      const JsonValue& p = v.elements[i];
      std::string at = pointer_append(pointer, i);
      expect(p, Kind::kObject, at);
      planner::Pile pile;
      pile.x = finite_number(member(p, at, "x"), at + "/x");
      pile.y = finite_number(member(p, at, "y"), at + "/y");
      pile.height = non_negative_number(member(p, at, "height"), at + "/height");
      if (const JsonValue* r = p.find("radius")) pile.radius = positive_number(*r, at + "/radius");
      piles.push_back(pile);
    }
    check_overlaps(piles, v, pointer);
    return piles;
  }

  // Plates may touch but not overlap. Piles go into a uniform grid of cells two largest radii
  // wide, so only neighbouring cells need a look (65,535 piles in a line stay fast). The
  // reported pair is the one whose later pile comes first in the file.
  void check_overlaps(const planner::Piles& piles, const JsonValue& v,
                      const std::string& pointer) const {
    double max_radius = 0.0;
    for (const planner::Pile& p : piles)
      max_radius = std::max(max_radius, p.radius);
    const double cell = 2.0 * max_radius;
    // Clamping keeps huge coordinates from overflowing; it only merges far-away cells.
    auto cell_of = [cell](double coordinate) {
      double c = std::floor(coordinate / cell);
      return static_cast<std::int64_t>(std::clamp(c, -1e15, 1e15));
    };
    auto key = [](std::int64_t cx, std::int64_t cy) {
      return static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull ^
             static_cast<std::uint64_t>(cy);
    };
    struct Cell {
      std::int64_t cx, cy;
      std::vector<std::size_t> piles;
    };
    std::unordered_map<std::uint64_t, std::vector<Cell>> grid;
    for (std::size_t j = 0; j < piles.size(); ++j) {
      const planner::Pile& b = piles[j];
      std::int64_t cx = cell_of(b.x), cy = cell_of(b.y);
      std::size_t first = piles.size();
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          auto it = grid.find(key(cx + dx, cy + dy));
          if (it == grid.end()) continue;
          for (const Cell& c : it->second) {
            if (c.cx != cx + dx || c.cy != cy + dy) continue;
            for (std::size_t i : c.piles) {
              const planner::Pile& a = piles[i];
              if (i < first && std::hypot(a.x - b.x, a.y - b.y) < a.radius + b.radius) first = i;
            }
          }
        }
      }
      if (first < piles.size()) {
        const planner::Pile& a = piles[first];
        char detail[160];
        std::snprintf(detail, sizeof detail,
                      ": centres %.3f m apart, less than the radii %.3f + %.3f",
                      std::hypot(a.x - b.x, a.y - b.y), a.radius, b.radius);
        fail(pointer_append(pointer, j), v.elements[j].line,
             "pile " + std::to_string(j) + " overlaps pile " + std::to_string(first) + " (" +
                 pointer_append(pointer, first) + ")" + detail);
      }
      std::vector<Cell>& bucket = grid[key(cx, cy)];
      auto it = std::find_if(bucket.begin(), bucket.end(),
                             [&](const Cell& c) { return c.cx == cx && c.cy == cy; });
      if (it == bucket.end()) {
        bucket.push_back({cx, cy, {}});
        it = bucket.end() - 1;
      }
      it->piles.push_back(j);
    }
  }

  planner::Configuration read_configuration(const JsonValue& v, const std::string& pointer,
                                            const planner::Piles& piles) const {
    expect(v, Kind::kArray, pointer);
    if (v.elements.size() != static_cast<std::size_t>(planner::kLegCount))
      fail(pointer, v.line,
           "expected 4 pile indices (head-left, head-right, tail-left, tail-right), got " +
               std::to_string(v.elements.size()));
    planner::Configuration q;
    for (int leg = 0; leg < planner::kLegCount; ++leg) {
      const JsonValue& e = v.elements[leg];
      std::string at = pointer_append(pointer, static_cast<std::size_t>(leg));
      expect(e, Kind::kNumber, at);
      double n = e.number;
      if (!(std::isfinite(n) && n >= 0 && n == std::floor(n)))
        fail(at, e.line, "expected a non-negative integer pile index, got " + e.text);
      if (n >= static_cast<double>(piles.size()))
        fail(at, e.line,
             "index out of range: " + e.text + ", field has " + plural(piles.size(), "pile"));
      q[leg] = static_cast<planner::PileIndex>(n);
    }
    return q;
  }

  planner::Limits read_limits(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kObject, pointer);
    struct Field {
      const char* name;
      double planner::Limits::*member;
    };
    static constexpr Field kFields[] = {
        {"max_step", &planner::Limits::max_step},
        {"max_step_up", &planner::Limits::max_step_up},
        {"max_step_down", &planner::Limits::max_step_down},
        {"min_spread", &planner::Limits::min_spread},
        {"max_spread", &planner::Limits::max_spread},
        {"max_height_gap", &planner::Limits::max_height_gap},
        {"min_separation", &planner::Limits::min_separation},
        {"max_separation", &planner::Limits::max_separation},
    };
    planner::Limits limits = shot_limits();
    for (const Field& f : kFields)
      if (const JsonValue* x = v.find(f.name))
        limits.*f.member = positive_number(*x, pointer_append(pointer, f.name));
    // Absent or null: no swing clearance test. Zero is meaningful (nothing may stick up).
    if (const JsonValue* x = v.find("max_swing_lift"); x && x->kind != Kind::kNull)
      limits.max_swing_lift = non_negative_number(*x, pointer + "/max_swing_lift");

    auto ordered = [&](const char* low, const char* high, double lo, double hi) {
      if (lo <= hi) return;
      // Blame the field the file sets (the other one is a default), preferring the minimum.
      const char* blamed = v.find(low) ? low : high;
      fail(pointer_append(pointer, blamed), v.find(blamed)->line,
           std::string(low) + " (" + number_text(lo) + ") is larger than " + high + " (" +
               number_text(hi) + ")");
    };
    ordered("min_spread", "max_spread", limits.min_spread, limits.max_spread);
    ordered("min_separation", "max_separation", limits.min_separation, limits.max_separation);
    return limits;
  }

  planner::CostWeights read_costs(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kObject, pointer);
    struct Field {
      const char* name;
      double planner::CostWeights::*member;
    };
    static constexpr Field kFields[] = {
        {"step", &planner::CostWeights::step},
        {"distance", &planner::CostWeights::distance},
        {"climb", &planner::CostWeights::climb},
        {"posture", &planner::CostWeights::posture},
        {"connection", &planner::CostWeights::connection},
    };
    planner::CostWeights costs = shot_costs();
    for (const Field& f : kFields)
      if (const JsonValue* x = v.find(f.name))
        costs.*f.member = non_negative_number(*x, pointer_append(pointer, f.name));
    return costs;
  }

  anim::Rhythm read_rhythm(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kObject, pointer);
    anim::Rhythm r;
    for (const anim::RhythmField& f : anim::rhythm_fields()) {
      const JsonValue* x = v.find(f.name);
      if (!x) continue;
      const std::string at = pointer_append(pointer, f.name);
      const double value = f.above_min ? positive_number(*x, at) : finite_number(*x, at);
      if (!f.admits(value))
        fail(at, x->line, "expected a number in " + f.range() + ", got " + x->text);
      r.*f.member = value;
    }
    return r;
  }

  std::map<std::string, CharacterInput> read_characters(const JsonValue& v,
                                                        const std::string& pointer) const {
    expect(v, Kind::kObject, pointer);
    static constexpr const char* kRoles[] = {"dancer", "head_dancer", "tail_dancer", "costume"};
    std::map<std::string, CharacterInput> out;
    for (std::size_t i = 0; i < v.keys.size(); ++i) {
      const std::string& role = v.keys[i];
      const JsonValue& c = v.elements[i];
      const std::string at = pointer_append(pointer, role);
      if (std::find_if(std::begin(kRoles), std::end(kRoles),
                       [&](const char* r) { return role == r; }) == std::end(kRoles))
        fail(
            at, c.line,
            "unknown character \"" + role + "\" (use dancer, head_dancer, tail_dancer or costume)");
      CharacterInput ch;
      ch.pointer = at;
      ch.line = c.line;
      if (c.kind == Kind::kString) {  // shorthand: just the asset path
        ch.asset = c.text;
      } else {
        expect(c, Kind::kObject, at);
        const JsonValue& asset = member(c, at, "asset");
        expect(asset, Kind::kString, at + "/asset");
        ch.asset = asset.text;
        ch.pointer = at + "/asset";
        ch.line = asset.line;
        if (const JsonValue* map = c.find("joint_map")) {
          const std::string mp = at + "/joint_map";
          expect(*map, Kind::kObject, mp);
          for (std::size_t k = 0; k < map->keys.size(); ++k) {
            const JsonValue& target = map->elements[k];
            expect(target, Kind::kString, pointer_append(mp, map->keys[k]));
            ch.joint_map[map->keys[k]] = target.text;
          }
        }
      }
      if (ch.asset.empty()) fail(ch.pointer, ch.line, "expected a path to a .glb or .gltf file");
      out[role] = ch;
    }
    if (out.count("dancer") && (out.count("head_dancer") || out.count("tail_dancer"))) {
      const CharacterInput& d = out["dancer"];
      fail(d.pointer, d.line, "give either dancer or head_dancer/tail_dancer, not both");
    }
    return out;
  }
};

}  // namespace

Shot parse_shot(const std::string& text, const std::string& file) {
  JsonValue root;
  try {
    root = detail::parse_json(text);
  } catch (const detail::JsonSyntaxError& e) {
    throw ShotError(file, e.pointer, e.line, "invalid JSON: " + e.problem);
  }
  Shot shot;
  shot.file = file;
  Reader reader(file);
  shot.planner = reader.read(root);
  shot.animation = reader.read_animation(root);
  detail::read_look(root, shot);
  return shot;
}

std::string output_pattern_problem(const std::string& pattern) {
  if (pattern.find('#') == std::string::npos)
    return "the output pattern needs #### for the frame number, got \"" + pattern + "\"";
  if (pattern.size() < 4 || pattern.substr(pattern.size() - 4) != ".exr")
    return "the output pattern must end in .exr, got \"" + pattern + "\"";
  return "";
}

std::filesystem::path Shot::resolve(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p;
  return std::filesystem::path(file).parent_path() / p;
}

Shot load_shot(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ShotError(file, "", 0, "cannot read the shot file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ShotError(file, "", 0, std::string("cannot open the shot file: ") + std::strerror(errno));
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw ShotError(file, "", 0, "cannot read the shot file");
  return parse_shot(contents.str(), file);
}

namespace {

// Millimetres are plenty for a pole set, and keep the file readable.
void append_mm(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";  // keeps the file valid JSON; reading it back names the field
    return;
  }
  if (std::round(x * 1000.0) == 0.0) x = 0.0;  // no "-0.000"
  char buf[400];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, 3);
  out.append(buf, ec == std::errc() ? end : buf);
}

// Weights and limits are not lengths on the field: shortest text that reads back exactly.
void append_exact(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, ec == std::errc() ? end : buf);
}

void append_configuration(std::string& out, const planner::Configuration& q) {
  out += "[";
  for (int leg = 0; leg < planner::kLegCount; ++leg) {
    if (leg) out += ", ";
    out += std::to_string(q[leg]);
  }
  out += "]";
}

}  // namespace

std::string planner_input_json(const PlannerInput& input) {
  std::string out = "{\n  \"piles\": [";
  for (std::size_t i = 0; i < input.piles.size(); ++i) {
    const planner::Pile& p = input.piles[i];
    out += i ? ",\n    " : "\n    ";
    out += "{\"x\": ";
    append_mm(out, p.x);
    out += ", \"y\": ";
    append_mm(out, p.y);
    out += ", \"height\": ";
    append_mm(out, p.height);
    out += ", \"radius\": ";
    append_mm(out, p.radius);
    out += "}";
  }
  out += input.piles.empty() ? "],\n" : "\n  ],\n";
  out += "  \"lion\": {\n    \"start\": ";
  append_configuration(out, input.start);
  out += ",\n    \"goal\": ";
  append_configuration(out, input.goal);

  const planner::Limits& l = input.limits;
  const std::pair<const char*, double> limits[] = {
      {"max_step", l.max_step},
      {"max_step_up", l.max_step_up},
      {"max_step_down", l.max_step_down},
      {"min_spread", l.min_spread},
      {"max_spread", l.max_spread},
      {"max_height_gap", l.max_height_gap},
      {"min_separation", l.min_separation},
      {"max_separation", l.max_separation},
  };
  out += ",\n    \"limits\": {";
  for (std::size_t i = 0; i < std::size(limits); ++i) {
    out += i ? ",\n      \"" : "\n      \"";
    out += limits[i].first;
    out += "\": ";
    append_exact(out, limits[i].second);
  }
  if (!std::isinf(l.max_swing_lift)) {  // infinite means off: the field is left out
    out += ",\n      \"max_swing_lift\": ";
    append_exact(out, l.max_swing_lift);
  }

  const planner::CostWeights& c = input.costs;
  const std::pair<const char*, double> costs[] = {{"step", c.step},
                                                  {"distance", c.distance},
                                                  {"climb", c.climb},
                                                  {"posture", c.posture},
                                                  {"connection", c.connection}};
  out += "\n    },\n    \"costs\": {";
  for (std::size_t i = 0; i < std::size(costs); ++i) {
    out += i ? ",\n      \"" : "\n      \"";
    out += costs[i].first;
    out += "\": ";
    append_exact(out, costs[i].second);
  }
  out += "\n    }\n  }\n}\n";
  return out;
}

}  // namespace liondance::shot
