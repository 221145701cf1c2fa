#include "planner/reach_svg.h"

#include <charconv>
#include <cmath>
#include <string>

namespace liondance::planner {

namespace {

std::string num(double v) {
  if (!std::isfinite(v) || std::abs(v) < 0.005) v = 0.0;
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  return std::string(buf, res.ptr);
}

// The chart: separation 0-2 m across, dz -1.5..1.5 m up.
constexpr double kSepMax = 2.0, kDzLow = -1.5, kDzHigh = 1.5;
constexpr double kScale = 200.0;  // pixels per metre
constexpr double kLeft = 70.0, kTop = 50.0;

double px(double separation) {
  return kLeft + separation * kScale;
}
double py(double dz) {
  return kTop + (kDzHigh - dz) * kScale;
}

}  // namespace

std::string reach_svg(const Troupe& troupe, const Limits& limits) {
  const GripReach grip(troupe);
  const double width = kLeft + kSepMax * kScale + 200.0;
  const double height = kTop + (kDzHigh - kDzLow) * kScale + 60.0;
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
       num(height) + "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n";
  s += "<rect x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) +
       "\" fill=\"#ffffff\"/>\n";
  s += "<text x=\"" + num(kLeft) +
       "\" y=\"24\" font-size=\"15\" font-weight=\"bold\">Where the tail dancer holds the "
       "belt (L7)</text>\n";

  // The region, traced down its far edge and back up its near edge, one polygon per run of dz
  // where it is not empty.
  s += "<g class=\"grip\" fill=\"#7fb3d5\" fill-opacity=\"0.6\" stroke=\"#1f618d\" "
       "stroke-width=\"1.2\">\n";
  const double step = GripReach::kDzStep;
  std::string far_edge, near_edge;
  auto flush = [&] {
    if (!far_edge.empty()) s += "<polygon points=\"" + far_edge + near_edge + "\"/>\n";
    far_edge.clear();
    near_edge.clear();
  };
  for (double dz = kDzLow; dz <= kDzHigh + 1e-9; dz += step) {
    const double lo = grip.min_separation(dz), hi = grip.max_separation(dz);
    if (!(lo <= hi)) {
      flush();
      continue;
    }
    far_edge += num(px(std::min(hi, kSepMax))) + "," + num(py(dz)) + " ";
    near_edge = num(px(std::max(lo, 0.0))) + "," + num(py(dz)) + " " + near_edge;
  }
  flush();
  s += "</g>\n";

  // Axes and grid
  s += "<g class=\"axes\" stroke=\"#999999\" stroke-width=\"0.6\">\n";
  for (int i = 0; i <= 8; ++i) {
    const double x = px(0.25 * i);
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(py(kDzHigh)) + "\" x2=\"" + num(x) + "\" y2=\"" +
         num(py(kDzLow)) + "\"/>\n";
  }
  for (int i = 0; i <= 12; ++i) {
    const double y = py(kDzLow + 0.25 * i);
    s += "<line x1=\"" + num(px(0)) + "\" y1=\"" + num(y) + "\" x2=\"" + num(px(kSepMax)) +
         "\" y2=\"" + num(y) + "\"/>\n";
  }
  s += "</g>\n<g class=\"labels\" fill=\"#000000\">\n";
  for (int i = 0; i <= 8; i += 2)
    s += "<text x=\"" + num(px(0.25 * i)) + "\" y=\"" + num(py(kDzLow) + 16) +
         "\" text-anchor=\"middle\">" + num(0.25 * i) + "</text>\n";
  for (int i = 0; i <= 12; i += 2)
    s += "<text x=\"" + num(px(0) - 6) + "\" y=\"" + num(py(kDzLow + 0.25 * i) + 4) +
         "\" text-anchor=\"end\">" + num(kDzLow + 0.25 * i) + "</text>\n";
  s += "<text x=\"" + num(px(kSepMax / 2)) + "\" y=\"" + num(py(kDzLow) + 36) +
       "\" text-anchor=\"middle\">|H - T|: feet midpoints apart (m)</text>\n";
  s += "<text transform=\"translate(18," + num(py(0)) +
       ") rotate(-90)\" text-anchor=\"middle\">dz: head dancer's plates higher (m)</text>\n";
  s += "</g>\n";

  // Separation limits: L5 and the costume
  auto vertical = [&](double x, const char* colour, const std::string& label, const char* cls,
                      int row) {
    if (!(x >= 0.0 && x <= kSepMax)) return;
    s += std::string("<g class=\"") + cls + "\"><line x1=\"" + num(px(x)) + "\" y1=\"" +
         num(py(kDzHigh)) + "\" x2=\"" + num(px(x)) + "\" y2=\"" + num(py(kDzLow)) +
         "\" stroke=\"" + colour + "\" stroke-width=\"1.6\" stroke-dasharray=\"6 4\"/><text x=\"" +
         num(px(x) + 4) + "\" y=\"" + num(py(kDzHigh) + 14 + 16 * row) + "\" fill=\"" + colour +
         "\">" + label + "</text></g>\n";
  };
  vertical(limits.min_separation, "#c0392b", "L5 min " + num(limits.min_separation), "l5-min", 0);
  vertical(limits.max_separation, "#c0392b", "L5 max " + num(limits.max_separation), "l5-max", 1);
  vertical(costume_separation(troupe), "#6c3483", "costume " + num(costume_separation(troupe)),
           "costume", 2);

  // Legend
  const double lx = px(kSepMax) + 20;
  s += "<g class=\"legend\"><rect x=\"" + num(lx) + "\" y=\"" + num(kTop) +
       "\" width=\"14\" height=\"14\" fill=\"#7fb3d5\" stroke=\"#1f618d\"/><text x=\"" +
       num(lx + 20) + "\" y=\"" + num(kTop + 11) + "\">hands on the belt</text>\n";
  s += "<text x=\"" + num(lx) + "\" y=\"" + num(kTop + 34) + "\">for any head-dancer hip</text>\n";
  s += "<text x=\"" + num(lx) + "\" y=\"" + num(kTop + 50) + "\">height in its band</text>\n";
  s += "<text x=\"" + num(lx) + "\" y=\"" + num(kTop + 74) + "\">tail " + num(troupe.tail.height) +
       " m, head " + num(troupe.head.height) + " m</text></g>\n";
  s += "</svg>\n";
  return s;
}

}  // namespace liondance::planner
