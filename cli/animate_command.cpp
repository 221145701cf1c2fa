// liondance animate SHOT.json: plans the shot, animates both dancers and the costume, and
// exports the animated shot (glTF binary), a quality report and a contact sheet.

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "anim/performance.h"
#include "anim/quality.h"
#include "cast/asset_generator.h"
#include "cast/cast.h"
#include "cast/costume_stretch.h"
#include "cast/lion_rig.h"
#include "cast/shot_export.h"
#include "cast/skinning.h"
#include "cli/commands.h"
#include "cli/contact_sheet.h"
#include "pipeline/planning.h"
#include "pipeline/production.h"
#include "planner/search.h"
#include "shot/shot.h"

namespace liondance::cli {

namespace {

using ordered_json = nlohmann::ordered_json;

struct AnimateArgs {
  std::string shot;
  std::string glb;
  bool report = false;
  bool json = false;
  double fps = 0.0;
  CLI::Option* fps_option = nullptr;
  std::string interpolation = "linear";
  std::string contact_sheet;
  int sheet_frames = 6;
};

int bad_input(const std::string& message) {
  std::cerr << "liondance animate: " << message << "\n";
  return kExitBadInput;
}

std::string table(const anim::QualityReport& q, const cast::ShotStretch& s) {
  std::string out;
  auto row = [&](const std::string& name, const std::string& value) {
    out += fmt::format("  {:<34} {}\n", name, value);
  };
  out += "quality\n";
  row("frames",
      fmt::format("{} at {:g} fps ({:.2f} s, {} samples)", s.frames, q.fps, q.seconds, q.samples));
  row("planted foot slide", fmt::format("{:.3f} mm", q.planted_slide_mm));
  row("sole offset from plate centre", fmt::format("{:.1f} mm", q.plate_offset_mm));
  row("sole corners off a plate", fmt::format("{} foot-samples", q.sole_outside_plate));
  row("foot penetration", fmt::format("{:.2f} mm", q.penetration_mm));
  row("min swing clearance", std::isfinite(q.min_swing_clearance_m)
                                 ? fmt::format("{:.3f} m", q.min_swing_clearance_m)
                                 : std::string("n/a"));
  row("IK failures", fmt::format("{} limb-samples", q.ik_failures));
  row("joint limit violations", fmt::format("{} (worst {:.2f} deg {})", q.limit_violations,
                                            q.worst_limit_excess_deg, q.worst_limit_dof));
  row("min body distance", fmt::format("{:.3f} m ({})", q.min_body_distance_m, q.closest_parts));
  row("interpenetration", fmt::format("{:.1f} mm", q.interpenetration_mm));
  row("max grip gap", fmt::format("{:.1f} mm", q.max_grip_gap_mm));
  row("hands off the waist (> 50 mm)",
      fmt::format("{:.1f} % of samples", 100.0 * q.grip_off_fraction));
  if (q.thigh_samples > 0)
    row("high stand: soles into / above thighs",
        fmt::format("{:.2f} / {:.2f} mm", q.thigh_penetration_mm, q.thigh_gap_mm));
  row("max joint jerk", fmt::format("{:.1f} m/s^3", q.max_joint_jerk));
  row("dimensionless jerk (max / mean)",
      fmt::format("{:.0f} / {:.0f}", q.max_dimensionless_jerk, q.mean_dimensionless_jerk));
  out += "costume\n";
  row("cloth stretch max (edge / rest)",
      fmt::format("{:.3f} at frame {} (t {:.2f} s)", s.max_ratio, s.worst_frame, s.worst_time));
  row("cloth stretch mean", fmt::format("{:.3f}", s.mean_ratio));
  row("cloth compression min", fmt::format("{:.3f}", s.min_ratio));
  row("cloth edges measured", fmt::format("{}", s.edges));
  return out;
}

ordered_json report_json(const anim::QualityReport& q, const cast::ShotStretch& s,
                         const std::string& shot_file) {
  auto num = [](double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); };
  ordered_json j;
  j["shot"] = shot_file;
  j["fps"] = q.fps;
  j["frames"] = s.frames;
  j["seconds"] = q.seconds;
  j["quality"] = {{"planted_slide_mm", num(q.planted_slide_mm)},
                  {"plate_offset_mm", num(q.plate_offset_mm)},
                  {"sole_outside_plate", q.sole_outside_plate},
                  {"penetration_mm", num(q.penetration_mm)},
                  {"min_swing_clearance_m", num(q.min_swing_clearance_m)},
                  {"ik_failures", q.ik_failures},
                  {"limit_violations", q.limit_violations},
                  {"worst_limit_excess_deg", num(q.worst_limit_excess_deg)},
                  {"worst_limit_dof", q.worst_limit_dof},
                  {"min_body_distance_m", num(q.min_body_distance_m)},
                  {"interpenetration_mm", num(q.interpenetration_mm)},
                  {"closest_parts", q.closest_parts},
                  {"max_grip_gap_mm", num(q.max_grip_gap_mm)},
                  {"grip_off_fraction", num(q.grip_off_fraction)},
                  {"max_joint_jerk", num(q.max_joint_jerk)},
                  {"max_dimensionless_jerk", num(q.max_dimensionless_jerk)},
                  {"mean_dimensionless_jerk", num(q.mean_dimensionless_jerk)}};
  if (q.thigh_samples > 0)
    j["quality"]["high_stand"] = {{"samples", q.thigh_samples},
                                  {"thigh_penetration_mm", num(q.thigh_penetration_mm)},
                                  {"thigh_gap_mm", num(q.thigh_gap_mm)}};
  j["costume_stretch"] = {{"max_ratio", num(s.max_ratio)},     {"mean_ratio", num(s.mean_ratio)},
                          {"min_ratio", num(s.min_ratio)},     {"worst_frame", s.worst_frame},
                          {"worst_time_s", num(s.worst_time)}, {"edges", s.edges}};
  return j;
}

// Piles as closed cylinders for the contact sheet.
SheetMesh pile_mesh(const planner::Piles& piles) {
  SheetMesh m;
  m.colour = {0.55f, 0.18f, 0.12f};
  constexpr int kSeg = 16;
  for (const planner::Pile& p : piles) {
    const auto base = static_cast<std::uint32_t>(m.positions.size() / 3);
    for (int j = 0; j < kSeg; ++j) {
      const double a = 2 * anim::kPi * j / kSeg;
      const float x = float(p.x + p.radius * std::cos(a)), y = float(p.y + p.radius * std::sin(a));
      m.positions.insert(m.positions.end(), {x, y, 0.0f, x, y, float(p.height)});
    }
    m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.height)});
    const std::uint32_t centre = base + 2 * kSeg;
    for (int j = 0; j < kSeg; ++j) {
      const std::uint32_t b0 = base + 2 * j, t0 = b0 + 1, b1 = base + 2 * ((j + 1) % kSeg),
                          t1 = b1 + 1;
      m.indices.insert(m.indices.end(), {b0, b1, t1, b0, t1, t0, centre, t0, t1});
    }
  }
  return m;
}

std::array<float, 3> display_colour(const cast::Character& c, const std::string& material) {
  for (const cast::Material& m : c.asset().materials)
    if (m.name == material) {
      std::array<float, 3> out;
      for (int k = 0; k < 3; ++k)  // linear base colour to display (gamma 2.2 is plenty here)
        out[k] = float(std::pow(std::clamp(m.base_color[k], 0.0f, 1.0f), 1.0 / 2.2));
      return out;
    }
  return {0.8f, 0.8f, 0.8f};
}

// The middle of the earliest flight (a dancer's both feet off their plates); negative when the
// performance has no jump.
double first_flight(const anim::Performance& perf) {
  double first = -1.0;
  for (const anim::Flight& f : perf.flights()) {
    const double middle = 0.5 * (f.t_off + f.t_land);
    if (first < 0.0 || middle < first) first = middle;
  }
  return first;
}

// Returns the time of the frame shown in the air, negative when none is.
double write_sheet(const AnimateArgs& args, const shot::Shot& shot, const anim::Performance& perf,
                   const cast::Cast& cast) {
  const int n = std::max(1, args.sheet_frames);
  std::vector<double> times;
  for (int i = 0; i < n; ++i)
    times.push_back(n == 1 ? 0.0 : perf.duration() * i / (n - 1));
  // A plan with jumps shows one in the air: the frame nearest it moves there.
  const double flight = first_flight(perf);
  std::size_t in_air = times.size();
  if (flight >= 0.0 && n > 2) {
    in_air = 1;
    for (std::size_t i = 1; i + 1 < times.size(); ++i)
      if (std::abs(times[i] - flight) < std::abs(times[in_air] - flight)) in_air = i;
    times[in_air] = flight;
  }
  std::vector<SheetFrame> frames;
  const SheetMesh piles = pile_mesh(perf.piles());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    SheetFrame f;
    f.label = fmt::format("t {:.2f} s{}", t, i == in_air ? " (in the air)" : "");
    f.meshes.push_back(piles);
    const cast::LionRig rig = cast::lion_rig_at(perf, t);  // the head acting too
    for (const cast::CastMember& member : cast.members())
      for (cast::SkinnedMesh& m :
           cast::skin(*member.character, rig, cast::SkinMethod::kLinear, member.prefix)) {
        SheetMesh s;
        s.positions = std::move(m.positions);
        s.indices = std::move(m.indices);
        s.colour = display_colour(*member.character, m.material);
        f.meshes.push_back(std::move(s));
      }
    frames.push_back(std::move(f));
  }
  SheetOptions options;
  options.title = fmt::format("{}: {} steps, {:.1f} s (side view above, top view below)",
                              std::filesystem::path(shot.file).filename().string(), perf.steps(),
                              perf.duration());
  write_contact_sheet(args.contact_sheet, frames, options);
  return in_air < times.size() ? times[in_air] : -1.0;
}

int run_animate(const AnimateArgs& args) {
  cast::ExportOptions export_options;
  if (args.interpolation == "linear")
    export_options.interpolation = cast::Interpolation::kLinear;
  else if (args.interpolation == "cubic")
    export_options.interpolation = cast::Interpolation::kCubicSpline;
  else
    return bad_input("unknown --interpolation '" + args.interpolation + "' (use linear or cubic)");
  if (args.fps_option->count() > 0 &&
      !(std::isfinite(args.fps) && args.fps > 0 && args.fps <= 1000))
    return bad_input(fmt::format("--fps must be a number in (0, 1000], got {}", args.fps));
  if (args.sheet_frames < 1 || args.sheet_frames > 32)
    return bad_input("--sheet-frames must be between 1 and 32");

  shot::Shot shot;
  try {
    shot = shot::load_shot(args.shot);
  } catch (const shot::ShotError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const double fps = args.fps_option->count() > 0 ? args.fps : shot.animation.fps;
  export_options.fps = fps;

  // Plan the moves, on the road render takes (pipeline/planning.h): the same moves.
  const shot::PlannerInput& input = shot.planner;
  pipeline::ShotPlan shot_plan;
  try {
    shot_plan = pipeline::plan_shot(input);
  } catch (const std::invalid_argument& e) {
    return bad_input(shot.file + ": " + e.what());
  }
  const planner::Plan& plan = shot_plan.plan;
  if (plan.status != planner::PlanStatus::kFound) {
    std::cerr << "liondance animate: " << shot.file << ": " << planner::status_name(plan.status)
              << ": " << plan.reason << "\n";
    return plan.status == planner::PlanStatus::kNoPath ? kExitNoPath : kExitGaveUp;
  }

  auto performance =
      std::make_unique<anim::Performance>(input.piles, plan.configurations, shot.animation.rhythm);
  if (input.finish == planner::Finish::kHighStand) performance->finish_in_high_stand();
  std::unique_ptr<cast::Cast> cast;
  try {
    cast = std::make_unique<cast::Cast>(pipeline::make_shot_cast(shot, *performance));
  } catch (const shot::ShotError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const pipeline::ProductionError& e) {
    std::cerr << "liondance animate: " << e.what() << "\n";
    return e.exit_code;
  }

  if (!args.glb.empty()) cast::export_shot_glb(*performance, *cast, args.glb, export_options);
  const double in_air =
      args.contact_sheet.empty() ? -1.0 : write_sheet(args, shot, *performance, *cast);

  if (args.report || args.json) {
    anim::QualityOptions q;
    q.fps = fps;
    anim::QualityReport quality = anim::measure_quality(*performance, q);
    const cast::ShotStretch stretch = cast::measure_costume_stretch(*performance, *cast, fps);
    quality.costume_stretch = stretch.max_ratio;
    if (args.json)
      std::cout << report_json(quality, stretch, shot.file).dump(2) << "\n";
    else
      std::cout << table(quality, stretch);
  } else {
    std::cout << fmt::format("{}: {} steps, {:.2f} s, {} frames at {:g} fps", shot.file,
                             performance->steps(), performance->duration(),
                             performance->frame_count(fps), fps);
    if (!args.glb.empty()) std::cout << ", glTF " << args.glb;
    if (!args.contact_sheet.empty()) {
      std::cout << ", contact sheet " << args.contact_sheet;
      if (in_air >= 0.0) std::cout << fmt::format(" (a jump in the air at t {:.2f} s)", in_air);
    }
    std::cout << "\n";
  }
  return kExitOk;
}

}  // namespace

Runner add_animate_command(CLI::App& app) {
  auto args = std::make_shared<AnimateArgs>();
  CLI::App* sub = app.add_subcommand(
      "animate", "Plan and animate the shot; export glTF, a quality report, a contact sheet");
  sub->add_option("shot", args->shot, "Shot file (JSON)")->required();
  sub->add_option("--glb", args->glb, "Write the animated shot as glTF binary to this file");
  sub->add_flag("--report", args->report, "Print the quality report (motion and costume)");
  sub->add_flag("--json", args->json, "Print the quality report as JSON");
  args->fps_option =
      sub->add_option("--fps", args->fps, "Frames per second (default: the shot's, else 24)");
  sub->add_option("--interpolation", args->interpolation,
                  "glTF animation sampling: linear or cubic (CUBICSPLINE)")
      ->capture_default_str();
  sub->add_option("--contact-sheet", args->contact_sheet,
                  "Write a contact sheet (PNG) of a few frames: side and top views");
  sub->add_option("--sheet-frames", args->sheet_frames, "Frames on the contact sheet (1-32)")
      ->capture_default_str();
  return [args] { return run_animate(*args); };
}

}  // namespace liondance::cli
