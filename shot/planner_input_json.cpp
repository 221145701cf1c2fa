// planner_input_json: a shot's planner input written back as a shot file (millimetres for the
// piles, exact doubles for the limits and costs), for `piles` and the plan cache's key.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "shot/shot.h"

namespace liondance::shot {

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
  if (input.finish != planner::Finish::kNone) {  // left out when none: older keys stay
    out += ",\n    \"finish\": \"";
    out += planner::finish_name(input.finish);
    out += "\"";
  }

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
  for (const auto& [name, value] :
       {std::pair{"max_jump", l.max_jump}, std::pair{"max_jump_up", l.max_jump_up},
        std::pair{"max_jump_down", l.max_jump_down},
        std::pair{"shared_plate_radius", l.shared_plate_radius},
        std::pair{"lion_jump_lag", l.lion_jump_lag}}) {
    out += ",\n      \"";
    out += name;
    out += "\": ";
    append_exact(out, value);
  }
  out += ",\n      \"grip\": ";
  out += l.grip.enabled() ? "true" : "false";
  if (!std::isinf(l.max_swing_lift)) {  // infinite means off: the field is left out
    out += ",\n      \"max_swing_lift\": ";
    append_exact(out, l.max_swing_lift);
  }

  const planner::CostWeights& c = input.costs;
  const std::pair<const char*, double> costs[] = {{"step", c.step},
                                                  {"jump", c.jump},
                                                  {"lion_jump", c.lion_jump},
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
