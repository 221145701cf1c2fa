#include "shot/shot.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include "planner/layout.h"
#include "shot/field_reader.h"
#include "shot/json_source.h"
#include "shot/look.h"
#include "shot/pile_overlaps.h"

namespace liondance::shot {

namespace {

// Control characters from the file (a key may hold a newline) are written as JSON escapes:
// one problem stays one line.
std::string printable(const std::string& text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

std::string problem_line(const std::string& file, const ShotProblem& p) {
  std::string out = printable(file);
  if (p.line > 0) out += ":" + std::to_string(p.line);
  out += ": ";
  if (!p.pointer.empty()) out += printable(p.pointer) + ": ";
  return out + printable(p.problem);
}

std::string error_message(const std::string& file, const std::vector<ShotProblem>& problems,
                          std::size_t total) {
  std::string out;
  for (const ShotProblem& p : problems)
    out += (out.empty() ? "" : "\n") + problem_line(file, p);
  if (total > problems.size())
    out += "\n(and " + std::to_string(total - problems.size()) + " more)";
  return out;
}

std::vector<ShotProblem> first_reported(std::vector<ShotProblem> problems) {
  if (problems.empty()) problems.push_back({"", 0, "unknown problem"});
  if (problems.size() > ShotError::kMaxReportedProblems)
    problems.resize(ShotError::kMaxReportedProblems);
  return problems;
}

}  // namespace

ShotError::ShotError(std::string file, std::string pointer, int line, const std::string& problem)
    : ShotError(std::move(file), {ShotProblem{std::move(pointer), line, problem}}, 1) {}

ShotError::ShotError(std::string file, std::vector<ShotProblem> problems, std::size_t total)
    : std::runtime_error(
          error_message(file, first_reported(problems), std::max(total, problems.size()))),
      file_(std::move(file)),
      problems_(first_reported(std::move(problems))),
      total_(std::max(total, problems_.size())) {}

namespace {

using detail::JsonValue;
using detail::pointer_append;

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// The largest position or length in metres a shot may give: the renderer works in float, and
// a scene wider than this has neither a useful picture nor representable ray offsets.
constexpr double kMaxMetres = 1e6;

// The top level's fields; "$schema" and "description" are there for editors and people.
const std::vector<std::string_view> kTopLevel = {"piles",  "layout", "lion",     "fps",
                                                 "frames", "camera", "lighting", "set",
                                                 "render", "output", "$schema",  "description"};

// Turns the line-annotated JSON tree into a PlannerInput; every problem names the field.
class Reader : public detail::FieldReader {
 public:
  using FieldReader::FieldReader;

  // Piles explicitly, or a generated layout (which also gives the start and goal, unless
  // the lion section names its own).
  PlannerInput read(const JsonValue& root) {
    PlannerInput input;
    const JsonValue* layout = root.find("layout");
    const JsonValue* lion = root.find("lion");
    if (lion && !attempt([&] { expect(*lion, Kind::kObject, "/lion"); })) lion = nullptr;
    const std::size_t before_limits = problem_count();
    if (lion) {
      only(*lion, "/lion",
           {"start", "goal", "limits", "costs", "rhythm", "characters", "finish", "scheme"});
      field(*lion, "/lion", "finish", [&](const JsonValue& v, const std::string& at) {
        const std::string& name = string(v, at);
        const std::optional<planner::Finish> finish = planner::finish_from_name(name);
        if (!finish) fail(at, v.line, "expected \"none\" or \"high_stand\", got \"" + name + "\"");
        input.finish = *finish;
      });
      field(*lion, "/lion", "limits",
            [&](const JsonValue& v, const std::string& at) { input.limits = read_limits(v, at); });
      field(*lion, "/lion", "costs",
            [&](const JsonValue& v, const std::string& at) { input.costs = read_costs(v, at); });
    }
    const bool limits_read = problem_count() == before_limits;

    // The number of piles when known, for the start's and goal's indices.
    std::optional<std::size_t> pile_count;
    if (layout && root.find("piles")) {
      report("/layout", layout->line, "give either piles or layout, not both");
    } else if (layout) {
      if (std::optional<planner::Layout> generated =
              read_layout(*layout, "/layout", input.limits, limits_read)) {
        input.piles = generated->piles;
        input.start = generated->start;
        input.goal = generated->goal;
        pile_count = input.piles.size();
      }
    } else {
      attempt([&] { pile_count = read_piles(member(root, "", "piles"), "/piles", input.piles); });
      if (!root.find("lion")) attempt([&] { member(root, "", "lion"); });
    }
    if (!lion) return input;
    for (const auto& named : {std::pair{"start", &input.start}, std::pair{"goal", &input.goal}}) {
      const char* key = named.first;
      planner::Configuration* q = named.second;
      if (layout && !lion->find(key)) continue;
      const std::string at = std::string("/lion/") + key;
      attempt([&] {
        if (auto read = read_configuration(member(*lion, "/lion", key), at, pile_count)) *q = *read;
      });
    }
    return input;
  }

  // lion.rhythm, lion.characters and fps; every field optional.
  AnimationInput read_animation(const JsonValue& root) const {
    AnimationInput a;
    field(root, "", "fps", [&](const JsonValue& v, const std::string& at) {
      a.fps = positive_number(v, at);
      if (a.fps > 1000) fail(at, v.line, "expected at most 1000 frames a second, got " + v.text);
    });
    const JsonValue* lion = root.find("lion");
    if (!lion || lion->kind != Kind::kObject) return a;
    field(*lion, "/lion", "rhythm",
          [&](const JsonValue& v, const std::string& at) { a.rhythm = read_rhythm(v, at); });
    field(*lion, "/lion", "scheme", [&](const JsonValue& v, const std::string& at) {
      a.scheme = string(v, at);
      a.scheme_line = v.line;
    });
    field(*lion, "/lion", "characters", [&](const JsonValue& v, const std::string& at) {
      a.characters = read_characters(v, at);
    });
    return a;
  }

  void read_notes(const JsonValue& root) const {
    for (const char* key : {"$schema", "description"})
      field(root, "", key, [&](const JsonValue& v, const std::string& at) { string(v, at); });
  }

 private:
  // The generated layout, or nothing when a field is bad (or the limits it uses are).
  std::optional<planner::Layout> read_layout(const JsonValue& v, const std::string& pointer,
                                             const planner::Limits& limits,
                                             bool limits_read) const {
    if (!attempt([&] { expect(v, Kind::kObject, pointer); })) return std::nullopt;
    const std::size_t before = problem_count();
    only(v, pointer, {"kind", "spacing", "seed", "count", "tall"});
    planner::LayoutOptions options;
    field(v, pointer, "kind", [&](const JsonValue& x, const std::string& at) {
      const std::string& name = string(x, at);
      auto k = planner::layout_from_name(name);
      if (!k)
        fail(at, x.line,
             "unknown layout \"" + name + "\" (use competition, grid, quincunx or random)");
      options.kind = *k;
    });
    field(v, pointer, "spacing", [&](const JsonValue& x, const std::string& at) {
      const std::string& name = string(x, at);
      auto spacing = planner::spacing_from_name(name);
      if (!spacing) fail(at, x.line, "unknown spacing \"" + name + "\" (use close or real)");
      options.spacing = *spacing;
    });
    field(v, pointer, "seed", [&](const JsonValue& x, const std::string& at) {
      options.seed = std::uint64_t(integer_in(x, at, 0, 2147483647));
    });
    field(v, pointer, "count", [&](const JsonValue& x, const std::string& at) {
      options.count = integer_in(x, at, 1, 100000);
    });
    field(v, pointer, "tall", [&](const JsonValue& x, const std::string& at) {
      options.tall = integer_in(x, at, 0, 64);
    });
    if (problem_count() != before || !limits_read) return std::nullopt;
    std::optional<planner::Layout> out;
    attempt([&] {
      try {
        out = planner::generate_layout(options, limits);
      } catch (const std::exception& e) {
        fail(pointer, v.line, e.what());
      }
    });
    return out;
  }

  // Reads every pile it can into `piles`; the number of piles the file gives, or nothing when
  // there are too many to index.
  std::optional<std::size_t> read_piles(const JsonValue& v, const std::string& pointer,
                                        planner::Piles& piles) const {
    expect(v, Kind::kArray, pointer);
    if (v.elements.empty()) fail(pointer, v.line, "expected at least one pile");
    if (v.elements.size() > planner::kMaxPiles)
      fail(pointer, v.line,
           "too many piles: " + std::to_string(v.elements.size()) + ", at most " +
               std::to_string(planner::kMaxPiles));
    const std::size_t before = problem_count();
    piles.reserve(v.elements.size());
    for (std::size_t i = 0; i < v.elements.size(); ++i) {
      const JsonValue& p = v.elements[i];
      const std::string at = pointer_append(pointer, i);
      planner::Pile pile;
      if (attempt([&] { expect(p, Kind::kObject, at); })) {
        only(p, at, {"x", "y", "height", "radius"});
        for (const auto& named : {std::pair{"x", &pile.x}, std::pair{"y", &pile.y}}) {
          const char* key = named.first;
          double* value = named.second;
          attempt([&] {
            *value = number_in(member(p, at, key), at + "/" + key, -kMaxMetres, kMaxMetres);
          });
        }
        attempt([&] {
          const JsonValue& h = member(p, at, "height");
          pile.height = non_negative_number(h, at + "/height");
          if (pile.height > kMaxMetres)
            fail(at + "/height", h.line,
                 "expected at most " + number_text(kMaxMetres) + " m, got " + h.text);
        });
        field(p, at, "radius", [&](const JsonValue& r, const std::string& rp) {
          pile.radius = positive_number(r, rp);
          if (!(pile.radius >= detail::kMinPileRadius && pile.radius <= detail::kMaxPileRadius))
            fail(rp, r.line,
                 "expected a radius in [" + number_text(detail::kMinPileRadius) + ", " +
                     number_text(detail::kMaxPileRadius) + "] m, got " + r.text);
        });
      }
      piles.push_back(pile);
    }
    // Overlaps are only meaningful between piles that were all read.
    if (problem_count() == before) check_overlaps(piles, v, pointer);
    return v.elements.size();
  }
  // Plates may touch but not overlap. The reported pair is the one whose later pile comes
  // first in the file.
  void check_overlaps(const planner::Piles& piles, const JsonValue& v,
                      const std::string& pointer) const {
    const auto pair = detail::first_overlap(piles);
    if (!pair) return;
    const auto [j, first] = *pair;
    const planner::Pile &a = piles[first], &b = piles[j];
    char detail[160];
    std::snprintf(detail, sizeof detail, ": centres %.3f m apart, less than the radii %.3f + %.3f",
                  std::hypot(a.x - b.x, a.y - b.y), a.radius, b.radius);
    fail(pointer_append(pointer, j), v.elements[j].line,
         "pile " + std::to_string(j) + " overlaps pile " + std::to_string(first) + " (" +
             pointer_append(pointer, first) + ")" + detail);
  }

  // Every index is checked (against the number of piles when it is known); nothing when one
  // is bad.
  std::optional<planner::Configuration> read_configuration(
      const JsonValue& v, const std::string& pointer, std::optional<std::size_t> pile_count) const {
    expect(v, Kind::kArray, pointer);
    if (v.elements.size() != static_cast<std::size_t>(planner::kLegCount))
      fail(pointer, v.line,
           "expected 4 pile indices (head-left, head-right, tail-left, tail-right), got " +
               std::to_string(v.elements.size()));
    planner::Configuration q{};
    bool all = true;
    for (int leg = 0; leg < planner::kLegCount; ++leg) {
      const JsonValue& e = v.elements[leg];
      const std::string at = pointer_append(pointer, static_cast<std::size_t>(leg));
      all =
          attempt([&] {
            expect(e, Kind::kNumber, at);
            double n = e.number;
            if (!(std::isfinite(n) && n >= 0 && n == std::floor(n)))
              fail(at, e.line, "expected a non-negative integer pile index, got " + e.text);
            if (pile_count && n >= static_cast<double>(*pile_count))
              fail(at, e.line,
                   "index out of range: " + e.text + ", field has " + plural(*pile_count, "pile"));
            if (n > double(planner::kMaxPiles)) fail(at, e.line, "index out of range: " + e.text);
            q[leg] = static_cast<planner::PileIndex>(n);
          }) &&
          all;
    }
    if (!all) return std::nullopt;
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
    // Zero is meaningful for these: no jumps, no plate shared.
    static constexpr Field kMayBeZero[] = {
        {"max_jump", &planner::Limits::max_jump},
        {"max_jump_up", &planner::Limits::max_jump_up},
        {"max_jump_down", &planner::Limits::max_jump_down},
        {"shared_plate_radius", &planner::Limits::shared_plate_radius},
        {"lion_jump_lag", &planner::Limits::lion_jump_lag},
    };
    std::vector<std::string_view> known;
    for (const Field& f : kFields)
      known.push_back(f.name);
    for (const Field& f : kMayBeZero)
      known.push_back(f.name);
    known.push_back("max_swing_lift");
    known.push_back("grip");
    only(v, pointer, known);
    planner::Limits limits = shot_limits();
    std::map<std::string, bool> read;  // false: given but not readable
    for (const Field& f : kFields)
      read[f.name] = field(v, pointer, f.name, [&](const JsonValue& x, const std::string& at) {
        limits.*f.member = positive_number(x, at);
      });
    for (const Field& f : kMayBeZero)
      field(v, pointer, f.name, [&](const JsonValue& x, const std::string& at) {
        limits.*f.member = non_negative_number(x, at);
      });
    // The grip (L7) is on in shot files: the animated tail dancer must hold the belt.
    field(v, pointer, "grip", [&](const JsonValue& x, const std::string& at) {
      if (!boolean(x, at)) limits.grip = planner::GripReach();
    });
    // Absent or null: no swing clearance test. Zero is meaningful (nothing may stick up).
    field(v, pointer, "max_swing_lift", [&](const JsonValue& x, const std::string& at) {
      if (x.kind != Kind::kNull) limits.max_swing_lift = non_negative_number(x, at);
    });

    auto ordered = [&](const char* low, const char* high, double lo, double hi) {
      if (lo <= hi || !read[low] || !read[high]) return;
      // Blame the field the file sets (the other one is a default), preferring the minimum.
      const char* blamed = v.find(low) ? low : high;
      report(pointer_append(pointer, blamed), v.find(blamed)->line,
             std::string(low) + " (" + number_text(lo) + ") is larger than " + high + " (" +
                 number_text(hi) + ")");
    };
    ordered("min_spread", "max_spread", limits.min_spread, limits.max_spread);
    ordered("min_separation", "max_separation", limits.min_separation, limits.max_separation);
    if (limits.lion_jump_lag > 1.0)  // a share of the flight
      report(pointer_append(pointer, "lion_jump_lag"), v.find("lion_jump_lag")->line,
             "expected a share of the flight in [0, 1], got " + number_text(limits.lion_jump_lag));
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
        {"jump", &planner::CostWeights::jump},
        {"lion_jump", &planner::CostWeights::lion_jump},
        {"distance", &planner::CostWeights::distance},
        {"climb", &planner::CostWeights::climb},
        {"posture", &planner::CostWeights::posture},
        {"connection", &planner::CostWeights::connection},
    };
    std::vector<std::string_view> known;
    for (const Field& f : kFields)
      known.push_back(f.name);
    only(v, pointer, known);
    planner::CostWeights costs = shot_costs();
    for (const Field& f : kFields)
      field(v, pointer, f.name, [&](const JsonValue& x, const std::string& at) {
        costs.*f.member = non_negative_number(x, at);
      });
    return costs;
  }

  anim::Rhythm read_rhythm(const JsonValue& v, const std::string& pointer) const {
    expect(v, Kind::kObject, pointer);
    std::vector<std::string_view> known;
    for (const anim::RhythmField& f : anim::rhythm_fields())
      known.push_back(f.name);
    only(v, pointer, known);
    anim::Rhythm r;
    for (const anim::RhythmField& f : anim::rhythm_fields())
      field(v, pointer, f.name, [&](const JsonValue& x, const std::string& at) {
        const double value = f.above_min ? positive_number(x, at) : finite_number(x, at);
        if (!f.admits(value))
          fail(at, x.line, "expected a number in " + f.range() + ", got " + x.text);
        r.*f.member = value;
      });
    return r;
  }

  std::map<std::string, CharacterInput> read_characters(const JsonValue& v,
                                                        const std::string& pointer) const {
    expect(v, Kind::kObject, pointer);
    static const std::vector<std::string_view> kRoles = {"dancer", "head_dancer", "tail_dancer",
                                                         "costume"};
    std::map<std::string, CharacterInput> out;
    for (std::size_t i = 0; i < v.keys.size(); ++i) {
      const std::string& role = v.keys[i];
      const JsonValue& c = v.elements[i];
      const std::string at = pointer_append(pointer, role);
      if (std::find(kRoles.begin(), kRoles.end(), role) == kRoles.end()) {
        report(at, c.line, detail::unknown_name_problem("character", role, kRoles));
        continue;
      }
      attempt([&] { out[role] = read_character(c, at); });
    }
    if (out.count("dancer") && (out.count("head_dancer") || out.count("tail_dancer"))) {
      const CharacterInput& d = out["dancer"];
      fail(d.pointer, d.line, "give either dancer or head_dancer/tail_dancer, not both");
    }
    return out;
  }

  CharacterInput read_character(const JsonValue& c, const std::string& at) const {
    CharacterInput ch;
    ch.pointer = at;
    ch.line = c.line;
    if (c.kind == Kind::kString) {  // shorthand: just the asset path
      ch.asset = c.text;
    } else {
      expect(c, Kind::kObject, at);
      only(c, at, {"asset", "joint_map"});
      field(c, at, "joint_map", [&](const JsonValue& map, const std::string& mp) {
        expect(map, Kind::kObject, mp);
        for (std::size_t k = 0; k < map.keys.size(); ++k) {
          const JsonValue& target = map.elements[k];
          attempt(
              [&] { ch.joint_map[map.keys[k]] = string(target, pointer_append(mp, map.keys[k])); });
        }
      });
      const JsonValue& asset = member(c, at, "asset");
      ch.asset = string(asset, at + "/asset");
      ch.pointer = at + "/asset";
      ch.line = asset.line;
    }
    if (ch.asset.empty()) fail(ch.pointer, ch.line, "expected a path to a .glb or .gltf file");
    return ch;
  }
};

}  // namespace

Shot parse_shot(const std::string& text, const std::string& file) {
  if (text.size() > kMaxShotFileBytes)
    throw ShotError(file, "", 0,
                    "the shot file has " + std::to_string(text.size()) + " bytes, at most " +
                        std::to_string(kMaxShotFileBytes) + " are read");
  JsonValue root;
  try {
    root = detail::parse_json(text);
  } catch (const detail::JsonSyntaxError& e) {
    throw ShotError(file, e.pointer, e.line, "invalid JSON: " + e.problem);
  }
  Shot shot;
  shot.file = file;
  detail::Problems problems;
  Reader reader(file, problems);
  if (reader.attempt([&] { reader.expect(root, JsonValue::Kind::kObject, ""); })) {
    reader.only(root, "", kTopLevel);
    reader.read_notes(root);
    shot.planner = reader.read(root);
    shot.animation = reader.read_animation(root);
    // One lag for the planner's flight check and the animator's flight.
    shot.animation.rhythm.lion_jump_lag = shot.planner.limits.lion_jump_lag;
    detail::read_look(root, shot, problems);
  }
  if (!problems.empty()) problems.raise(file);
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
  // Read at most one byte past the limit, so that an endless device cannot hold the reader;
  // in chunks, so that a small file costs a small buffer.
  std::string contents;
  char chunk[65536];
  while (contents.size() <= kMaxShotFileBytes && in) {
    const std::size_t want = std::min(sizeof chunk, kMaxShotFileBytes + 1 - contents.size());
    in.read(chunk, std::streamsize(want));
    contents.append(chunk, std::size_t(in.gcount()));
  }
  if (in.bad()) throw ShotError(file, "", 0, "cannot read the shot file");
  if (contents.size() > kMaxShotFileBytes)
    throw ShotError(file, "", 0,
                    "the shot file is larger than " + std::to_string(kMaxShotFileBytes) +
                        " bytes, the most that is read");
  return parse_shot(contents, file);
}

}  // namespace liondance::shot
