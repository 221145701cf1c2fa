#include "planner/plan_svg.h"
#include "core/markup.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace liondance::planner {

const char* leg_colour(int leg) {
  static const char* const colours[kLegCount] = {"#f2c500", "#2e9e44", "#2f6fd0", "#8e44ad"};
  return leg >= 0 && leg < kLegCount ? colours[leg] : "#808080";
}

namespace {

// Text on blue and purple markers is white, on yellow and green black: readable either way.
const char* leg_text_colour(int leg) {
  return leg >= 2 ? "#ffffff" : "#000000";
}

const char* const kStartColour = "#222222";
const char* const kGoalColour = "#c0392b";

// Fixed two-decimal pixel coordinates via to_chars: locale-independent, same bytes everywhere.
std::string num(double v) {
  if (!std::isfinite(v)) v = 0.0;
  if (std::abs(v) < 0.005) v = 0.0;  // no "-0.00"
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  return std::string(buf, res.ptr);
}

std::string metres(double v) {
  if (std::abs(v) < 0.0005) v = 0.0;
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  return std::string(buf, res.ptr) + " m";
}

// Height ramp: pale sand (low) through orange to dark rust (high); it stays clear of the four
// leg colours so markers read on any plate.
struct Rgb {
  double r, g, b;
};
const Rgb kRamp[3] = {{0.992, 0.953, 0.890}, {0.925, 0.620, 0.337}, {0.478, 0.204, 0.063}};

Rgb ramp(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.5, 0.0, 1.0);
  int i = t < 0.5 ? 0 : 1;
  double u = (t - 0.5 * i) * 2.0;
  const Rgb& a = kRamp[i];
  const Rgb& b = kRamp[i + 1];
  return {a.r + (b.r - a.r) * u, a.g + (b.g - a.g) * u, a.b + (b.b - a.b) * u};
}

std::string hex(const Rgb& c) {
  auto byte = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

Vec2 normalised(Vec2 v) {
  double n = std::sqrt(dot(v, v));
  return n > 1e-12 ? (1.0 / n) * v : Vec2{};
}

Vec2 centroid(const Piles& piles, const Configuration& q) {
  Vec2 c{};
  for (int k = 0; k < kLegCount; ++k)
    c = c + 0.25 * piles[q[k]].ground();
  return c;
}

Vec2 head_mid(const Piles& piles, const Configuration& q) {
  return 0.5 * (piles[q[kHeadLeft]].ground() + piles[q[kHeadRight]].ground());
}
Vec2 tail_mid(const Piles& piles, const Configuration& q) {
  return 0.5 * (piles[q[kTailLeft]].ground() + piles[q[kTailRight]].ground());
}

// World metres to SVG pixels, y flipped so that world y points up on the page.
struct Mapping {
  double scale, min_x, max_y, ox, oy;
  double x(double wx) const { return ox + (wx - min_x) * scale; }
  double y(double wy) const { return oy + (max_y - wy) * scale; }
};

// One marker: a leg standing on a plate, with every label of its visits there.
struct Mark {
  int leg;
  PileIndex pile;
  std::vector<std::string> labels;
};

}  // namespace

std::string plan_svg(const Piles& piles, const std::vector<Configuration>& configurations,
                     const SvgOptions& options) {
  for (const Configuration& q : configurations)
    for (int k = 0; k < kLegCount; ++k)
      if (q[k] >= piles.size())
        throw std::out_of_range("plan_svg: configuration " + to_string(q) +
                                " names a pile beyond the field");

  // Field bounds and page geometry
  double min_x = 0.0, max_x = 1.0, min_y = 0.0, max_y = 1.0;
  double min_h = 0.0, max_h = 0.0;
  if (!piles.empty()) {
    min_x = min_y = min_h = std::numeric_limits<double>::infinity();
    max_x = max_y = max_h = -std::numeric_limits<double>::infinity();
    for (const Pile& p : piles) {
      min_x = std::min(min_x, p.x - p.radius);
      max_x = std::max(max_x, p.x + p.radius);
      min_y = std::min(min_y, p.y - p.radius);
      max_y = std::max(max_y, p.y + p.radius);
      min_h = std::min(min_h, p.height);
      max_h = std::max(max_h, p.height);
    }
  }
  const double scale = options.pixels_per_metre > 0.0 ? options.pixels_per_metre : 120.0;
  const double pad = 24.0;
  const double title_h = options.title.empty() ? 0.0 : 34.0;
  const double legend_row = 24.0;
  const double legend_h = 3 * legend_row + 12.0;
  const double legend_w = 640.0;
  const double field_w = (max_x - min_x) * scale;
  const double field_h = (max_y - min_y) * scale;
  const double width = std::ceil(std::max(field_w + 2 * pad, legend_w + 2 * pad));
  const double height = std::ceil(pad + title_h + field_h + pad + legend_h);
  const Mapping m{scale, min_x, max_y, 0.5 * (width - field_w), pad + title_h};

  std::string s;
  s.reserve(4096 + piles.size() * 256 + configurations.size() * 192);
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
       num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
       "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  if (!options.title.empty()) s += "<title>" + escape_markup(options.title) + "</title>\n";

  // Shared definitions: the height gradient and the arrowheads of the start and goal.
  s += "<defs>\n<linearGradient id=\"ld-height-ramp\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">\n";
  for (int i = 0; i < 3; ++i)
    s += "<stop offset=\"" + num(0.5 * i) + "\" stop-color=\"" + hex(kRamp[i]) + "\"/>\n";
  s += "</linearGradient>\n";
  for (auto [id, colour] :
       {std::pair{"ld-arrow-start", kStartColour}, std::pair{"ld-arrow-goal", kGoalColour}}) {
    s += std::string("<marker id=\"") + id +
         "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"5\" markerHeight=\"5\" "
         "orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"" +
         colour + "\"/></marker>\n";
  }
  s += "</defs>\n";
  s += "<rect x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) +
       "\" fill=\"#ffffff\"/>\n";
  if (!options.title.empty())
    s += "<text class=\"title\" x=\"" + num(width / 2) + "\" y=\"" + num(pad + 14.0) +
         "\" font-size=\"18\" font-weight=\"bold\" text-anchor=\"middle\">" +
         escape_markup(options.title) + "</text>\n";

  // Plates, shaded by height, with their index
  std::vector<bool> raised(piles.size(), false);
  for (PileIndex i : options.raised)
    if (i < piles.size()) raised[i] = true;
  const double h_span = max_h - min_h;
  s += "<g class=\"piles\">\n";
  for (std::size_t i = 0; i < piles.size(); ++i) {
    const Pile& p = piles[i];
    double t = h_span > 1e-12 ? (p.height - min_h) / h_span : 0.5;
    double r = p.radius * scale;
    s += "<circle class=\"pile\" cx=\"" + num(m.x(p.x)) + "\" cy=\"" + num(m.y(p.y)) + "\" r=\"" +
         num(r) + "\" fill=\"" + hex(ramp(t)) + "\" stroke=\"" +
         (raised[i] ? "#000000\" stroke-width=\"3" : "#5a4a3a\" stroke-width=\"0.8") + "\"/>\n";
    s += "<text class=\"pile-index\" x=\"" + num(m.x(p.x)) + "\" y=\"" + num(m.y(p.y)) +
         "\" dy=\"0.35em\" font-size=\"" + num(std::max(0.30 * r, 4.0)) +
         "\" text-anchor=\"middle\" fill=\"" + (t > 0.6 ? "#f0f0f0" : "#6b5a48") + "\">" +
         std::to_string(i) + "</text>\n";
  }
  s += "</g>\n";

  if (!configurations.empty()) {
    // Quadrant frame: forward along the whole trip (start to goal), else the start's facing.
    const Configuration& first = configurations.front();
    const Configuration& last = configurations.back();
    Vec2 fwd = normalised(centroid(piles, last) - centroid(piles, first));
    if (dot(fwd, fwd) == 0.0) fwd = normalised(head_mid(piles, first) - tail_mid(piles, first));
    if (dot(fwd, fwd) == 0.0) fwd = {1.0, 0.0};
    const Vec2 left{-fwd.y, fwd.x};
    auto spot = [&](int leg, PileIndex pile) {
      const Pile& p = piles[pile];
      // The square of four spots is turned 20 degrees so that each leg's path runs at its own
      // lateral offset: a straight walk would otherwise draw head and tail lines on top of
      // each other. Each spot stays inside its quadrant.
      const double c = 0.93969262078590838, sn = 0.34202014332566873;  // cos, sin 20 deg
      double front = leg < 2 ? 1.0 : -1.0;
      double side = leg % 2 == 0 ? 1.0 : -1.0;
      double f = front * c - side * sn, l = front * sn + side * c;
      Vec2 w = p.ground() + (0.42 * p.radius) * (f * fwd + l * left);
      return Vec2{m.x(w.x), m.y(w.y)};
    };

    // Each leg's visits: the start, then every landing numbered by its global move; and per
    // landing whether the leg got there in a jump (its dancer's both feet moved at once).
    std::vector<Mark> marks;
    std::vector<std::vector<PileIndex>> paths(kLegCount);
    std::vector<std::vector<bool>> jumped(kLegCount);
    auto visit = [&](int leg, PileIndex pile, std::string label, bool jump) {
      paths[leg].push_back(pile);
      jumped[leg].push_back(jump);
      for (Mark& mk : marks) {
        if (mk.leg == leg && mk.pile == pile) {
          mk.labels.push_back(std::move(label));
          return;
        }
      }
      marks.push_back({leg, pile, {std::move(label)}});
    };
    for (int k = 0; k < kLegCount; ++k)
      visit(k, first[k], "S", false);
    for (std::size_t i = 1; i < configurations.size(); ++i) {
      const Configuration& a = configurations[i - 1];
      const Configuration& b = configurations[i];
      for (int k = 0; k < kLegCount; ++k) {
        if (b[k] == a[k]) continue;
        const int partner = k ^ 1;
        visit(k, b[k], std::to_string(i), b[partner] != a[partner]);
      }
    }

    // Paths, one per leg through its own quadrant of each plate: straight for a step, an arc
    // bulging to the leg's own side for a jump (a flight, not a stride).
    s += "<g class=\"paths\" fill=\"none\" stroke-width=\"2.2\" stroke-linejoin=\"round\" "
         "stroke-linecap=\"round\" stroke-opacity=\"0.9\">\n";
    for (int k = 0; k < kLegCount; ++k) {
      if (paths[k].size() < 2) continue;
      s += "<path class=\"path leg" + std::to_string(k + 1) + "\" stroke=\"" + leg_colour(k) +
           "\" d=\"";
      Vec2 from = spot(k, paths[k][0]);
      s += "M" + num(from.x) + "," + num(from.y);
      int arcs = 0;
      for (std::size_t j = 1; j < paths[k].size(); ++j) {
        const Vec2 to = spot(k, paths[k][j]);
        if (jumped[k][j]) {
          // Control point off the chord's middle, a third of its length to the leg's side.
          const Vec2 chord = to - from;
          const double side = k % 2 == 0 ? 1.0 : -1.0;
          const Vec2 normal{chord.y * side, -chord.x * side};  // page y points down
          const Vec2 c = from + 0.5 * chord + (1.0 / 3.0) * normal;
          s += " Q" + num(c.x) + "," + num(c.y) + " " + num(to.x) + "," + num(to.y);
          ++arcs;
        } else {
          s += " L" + num(to.x) + "," + num(to.y);
        }
        from = to;
      }
      s += "\" data-jumps=\"" + std::to_string(arcs) + "\"/>\n";
    }
    s += "</g>\n";

    // Start and goal stances: feet outline and the facing arrow T -> H
    auto stance = [&](const Configuration& q, const char* cls, const char* colour,
                      const char* arrow) {
      s += std::string("<g class=\"") + cls + "\" fill=\"none\" stroke=\"" + colour + "\">\n";
      s += "<polygon stroke-width=\"1.6\" stroke-dasharray=\"6 4\" points=\"";
      const int order[kLegCount] = {kHeadLeft, kHeadRight, kTailRight, kTailLeft};
      for (int j = 0; j < kLegCount; ++j) {
        const Pile& p = piles[q[order[j]]];
        if (j) s += ' ';
        s += num(m.x(p.x)) + "," + num(m.y(p.y));
      }
      s += "\"/>\n";
      Vec2 h = head_mid(piles, q), t = tail_mid(piles, q);
      s += "<circle cx=\"" + num(m.x(t.x)) + "\" cy=\"" + num(m.y(t.y)) +
           "\" r=\"4\" stroke-width=\"1.6\"/>\n";
      s += "<line x1=\"" + num(m.x(t.x)) + "\" y1=\"" + num(m.y(t.y)) + "\" x2=\"" + num(m.x(h.x)) +
           "\" y2=\"" + num(m.y(h.y)) + "\" stroke-width=\"2.4\" marker-end=\"url(#" + arrow +
           ")\"/>\n";
      s += "</g>\n";
    };
    stance(first, "start", kStartColour, "ld-arrow-start");
    if (configurations.size() > 1) stance(last, "goal", kGoalColour, "ld-arrow-goal");

    // Numbered markers, each leg in its own quadrant so legs sharing a plate never overlap
    s += "<g class=\"marks\" text-anchor=\"middle\">\n";
    for (const Mark& mk : marks) {
      const Pile& p = piles[mk.pile];
      double r = 0.40 * p.radius * scale;
      Vec2 c = spot(mk.leg, mk.pile);
      std::string label;
      for (const std::string& l : mk.labels)
        label += (label.empty() ? "" : ",") + l;
      double font = std::min(1.2 * r, 3.0 * r / double(std::max<std::size_t>(label.size(), 1)));
      s += "<g class=\"mark leg" + std::to_string(mk.leg + 1) + "\" data-pile=\"" +
           std::to_string(mk.pile) + "\" data-steps=\"" + label + "\"><circle cx=\"" + num(c.x) +
           "\" cy=\"" + num(c.y) + "\" r=\"" + num(r) + "\" fill=\"" + leg_colour(mk.leg) +
           "\" stroke=\"#000000\" stroke-width=\"0.6\"/><text x=\"" + num(c.x) + "\" y=\"" +
           num(c.y) + "\" dy=\"0.35em\" font-size=\"" + num(font) + "\" fill=\"" +
           leg_text_colour(mk.leg) + "\">" + label + "</text></g>\n";
    }
    s += "</g>\n";
  }

  // The high stand: the head dancer's soles on the tail dancer's thighs
  if (!options.high_stand.empty()) {
    s += "<g class=\"high-stand\" fill=\"none\" stroke=\"" + std::string(kGoalColour) +
         "\" stroke-width=\"2\">\n";
    double top = std::numeric_limits<double>::infinity(), mid_x = 0.0;
    for (const Vec2& p : options.high_stand) {
      const double x = m.x(p.x), y = m.y(p.y), r = 6.0;
      s += "<polygon points=\"" + num(x) + "," + num(y - r) + " " + num(x + r) + "," + num(y) +
           " " + num(x) + "," + num(y + r) + " " + num(x - r) + "," + num(y) + "\"/>\n";
      top = std::min(top, y - r);
      mid_x += x / double(options.high_stand.size());
    }
    s += "<text x=\"" + num(mid_x) + "\" y=\"" + num(top - 4.0) +
         "\" font-size=\"11\" text-anchor=\"middle\" stroke=\"none\" fill=\"" + kGoalColour +
         "\">high stand</text>\n</g>\n";
  }

  // Legend: height ramp, the four legs, start and goal
  const double lx = pad;
  double ly = m.oy + field_h + pad + 0.5 * legend_row;
  s += "<g class=\"legend\" font-size=\"12\" fill=\"#000000\">\n";
  s += "<text x=\"" + num(lx) + "\" y=\"" + num(ly) + "\" dy=\"0.35em\">plate height</text>\n";
  s += "<text x=\"" + num(lx + 90) + "\" y=\"" + num(ly) + "\" dy=\"0.35em\">" +
       metres(piles.empty() ? 0.0 : min_h) + "</text>\n";
  s += "<rect x=\"" + num(lx + 140) + "\" y=\"" + num(ly - 6) +
       "\" width=\"160\" height=\"12\" fill=\"url(#ld-height-ramp)\" stroke=\"#5a4a3a\" "
       "stroke-width=\"0.8\"/>\n";
  s += "<text x=\"" + num(lx + 306) + "\" y=\"" + num(ly) + "\" dy=\"0.35em\">" +
       metres(piles.empty() ? 0.0 : max_h) + "</text>\n";
  if (!options.raised.empty())
    s += "<circle cx=\"" + num(lx + 380) + "\" cy=\"" + num(ly) +
         "\" r=\"7\" fill=\"#ffffff\" stroke=\"#000000\" stroke-width=\"3\"/><text x=\"" +
         num(lx + 394) + "\" y=\"" + num(ly) + "\" dy=\"0.35em\">raised pole (obstacle)</text>\n";
  ly += legend_row;
  for (int k = 0; k < kLegCount; ++k) {
    double x = lx + 150.0 * k;
    s += "<circle cx=\"" + num(x + 8) + "\" cy=\"" + num(ly) + "\" r=\"8\" fill=\"" +
         leg_colour(k) + "\" stroke=\"#000000\" stroke-width=\"0.6\"/><text x=\"" + num(x + 8) +
         "\" y=\"" + num(ly) + "\" dy=\"0.35em\" font-size=\"10\" text-anchor=\"middle\" fill=\"" +
         leg_text_colour(k) + "\">" + std::to_string(k + 1) + "</text><text x=\"" + num(x + 22) +
         "\" y=\"" + num(ly) + "\" dy=\"0.35em\">leg " + std::to_string(k + 1) + " " + leg_name(k) +
         "</text>\n";
  }
  ly += legend_row;
  s += "<line x1=\"" + num(lx) + "\" y1=\"" + num(ly) + "\" x2=\"" + num(lx + 30) + "\" y2=\"" +
       num(ly) + "\" stroke=\"" + kStartColour +
       "\" stroke-width=\"2\" stroke-dasharray=\"6 4\"/>" + "<text x=\"" + num(lx + 36) +
       "\" y=\"" + num(ly) + "\" dy=\"0.35em\">start</text>\n";
  s += "<line x1=\"" + num(lx + 80) + "\" y1=\"" + num(ly) + "\" x2=\"" + num(lx + 110) +
       "\" y2=\"" + num(ly) + "\" stroke=\"" + kGoalColour +
       "\" stroke-width=\"2\" stroke-dasharray=\"6 4\"/><text x=\"" + num(lx + 116) + "\" y=\"" +
       num(ly) + "\" dy=\"0.35em\">goal</text>\n";
  s += "<text x=\"" + num(lx + 160) + "\" y=\"" + num(ly) +
       "\" dy=\"0.35em\">arrow: facing T \u2192 H; S: start plate; n: move at which the leg "
       "landed; arc: a jump</text>\n";
  s += "</g>\n</svg>\n";
  return s;
}

}  // namespace liondance::planner
