#include "pipeline/plan_cache.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/fnv.h"
#include "pipeline/exact_double.h"
#include "pipeline/frame_digest.h"
#include "pipeline/planning.h"

namespace liondance::pipeline {

namespace {

// Bump when the planner's results change for the same input.
constexpr const char* kPlannerRevision = "planner-3";

bool read_cache(const std::filesystem::path& file, const std::string& key,
                const shot::PlannerInput& input, planner::Plan& plan) {
  std::ifstream in(file);
  if (!in) return false;
  std::string magic, stored_key;
  std::size_t n = 0;
  double cost = 0;
  if (!(in >> magic >> stored_key >> n >> cost) || magic != "liondance-plan" || stored_key != key)
    return false;
  if (n == 0 || n > 10000000) return false;
  plan.configurations.resize(n);
  for (planner::Configuration& q : plan.configurations)
    for (int k = 0; k < planner::kLegCount; ++k) {
      long long p = -1;
      if (!(in >> p) || p < 0 || std::size_t(p) >= input.piles.size()) return false;
      q[k] = planner::PileIndex(p);
    }
  std::string end;
  if (!(in >> end) || end != "end") return false;
  if (plan.configurations.front() != input.start || plan.configurations.back() != input.goal)
    return false;
  plan.status = planner::PlanStatus::kFound;
  plan.cost = cost;
  return true;
}

}  // namespace

const std::string& executable_digest() {
  static const std::string digest = [] {
    const std::string d = file_digest("/proc/self/exe");
    // Unreadable: a key no other process shares, so no cache is ever trusted.
    return d.empty() ? "unreadable-" + std::to_string(getpid()) : d;
  }();
  return digest;
}

std::string plan_key(const shot::PlannerInput& input) {
  Fnv1a h;
  h.add(shot::planner_input_json(input) + kPlannerRevision);
  return h.hex();
}

std::string animation_key_text(const shot::PlannerInput& input, const anim::Rhythm& rhythm) {
  std::string text = plan_key(input);
  for (double x : {rhythm.bpm, rhythm.beats_per_step, rhythm.exaggeration, rhythm.anticipation,
                   rhythm.settle, rhythm.lead_in_beats, rhythm.hold_beats})
    text += " " + exact_double(x);
  return text + " " + executable_digest();
}

CachedPlan cached_plan(const shot::PlannerInput& input, const std::filesystem::path& dir) {
  Fnv1a h;
  h.add(plan_key(input) + " " + executable_digest());
  const std::string key = h.hex();
  CachedPlan out;
  out.file = dir / ("plan-" + key + ".txt");
  if (read_cache(out.file, key, input, out.plan)) {
    out.from_cache = true;
    return out;
  }
  out.plan = plan_shot(input).plan;
  if (out.plan.status != planner::PlanStatus::kFound) return out;
  std::ostringstream text;
  text << "liondance-plan " << key << " " << out.plan.configurations.size() << " ";
  char cost[32];
  std::snprintf(cost, sizeof cost, "%.17g", out.plan.cost);
  text << cost << "\n";
  for (const planner::Configuration& q : out.plan.configurations)
    text << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  text << "end\n";
  std::filesystem::create_directories(dir);
  write_file_atomically(out.file, text.str());
  return out;
}

}  // namespace liondance::pipeline
