#include "pipeline/performance_cache.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/fnv.h"
#include "pipeline/exact_double.h"
#include "pipeline/plan_cache.h"

namespace liondance::pipeline {

namespace {

bool read_double(std::istream& in, double& x) {
  std::string word;
  if (!(in >> word)) return false;
  char* end = nullptr;
  x = std::strtod(word.c_str(), &end);
  return end && *end == '\0';
}

std::string performance_key(const shot::Shot& shot) {
  Fnv1a h;
  h.add(animation_key_text(shot.planner, shot.animation.rhythm));
  return h.hex();
}

void write_key(std::ostringstream& out, const anim::KeyPosture& k) {
  for (double x : {k.pelvis.x, k.pelvis.y, k.pelvis.z, k.yaw, k.pelvis_pitch, k.pelvis_roll,
                   k.chest_pitch, k.chest_roll, k.head_pitch})
    out << exact_double(x) << " ";
  out << int(k.stance) << "\n";
}

bool read_key(std::istream& in, anim::KeyPosture& k) {
  double* fields[] = {&k.pelvis.x,    &k.pelvis.y,    &k.pelvis.z,   &k.yaw,       &k.pelvis_pitch,
                      &k.pelvis_roll, &k.chest_pitch, &k.chest_roll, &k.head_pitch};
  for (double* f : fields)
    if (!read_double(in, *f)) return false;
  int stance = -1;
  if (!(in >> stance) || stance < 0 || stance >= anim::kStanceCount) return false;
  k.stance = anim::Stance(stance);
  return true;
}

bool read_cache(const std::filesystem::path& file, const std::string& key,
                anim::PerformanceSearch& search) {
  std::ifstream in(file);
  std::string magic, stored;
  std::size_t keys = 0, plants = 0;
  if (!(in >> magic >> stored >> keys >> plants) || magic != "liondance-performance" ||
      stored != key || keys > 10000000 || plants > 10000000)
    return false;
  search.keys.resize(keys);
  for (auto& pair : search.keys)
    for (anim::KeyPosture& k : pair)
      if (!read_key(in, k)) return false;
  search.plant_yaws.resize(plants);
  for (double& y : search.plant_yaws)
    if (!read_double(in, y)) return false;
  std::string end;
  return (in >> end) && end == "end";
}

}  // namespace

CachedPerformance cached_performance(const shot::Shot& shot, const planner::Plan& plan,
                                     const std::filesystem::path& dir) {
  const std::string key = performance_key(shot);
  CachedPerformance out;
  out.file = dir / ("performance-" + key + ".txt");
  anim::PerformanceSearch search;
  if (read_cache(out.file, key, search)) {
    try {
      out.performance = std::make_unique<anim::Performance>(shot.planner.piles, plan.configurations,
                                                            shot.animation.rhythm, search);
      if (shot.planner.finish == planner::Finish::kHighStand)
        out.performance->finish_in_high_stand();
      out.from_cache = true;
      return out;
    } catch (const std::invalid_argument&) {
      // Does not fit this plan: animate again and replace it.
    }
  }
  out.performance = std::make_unique<anim::Performance>(shot.planner.piles, plan.configurations,
                                                        shot.animation.rhythm);
  if (shot.planner.finish == planner::Finish::kHighStand) out.performance->finish_in_high_stand();
  search = out.performance->search();
  std::ostringstream text;
  text << "liondance-performance " << key << " " << search.keys.size() << " "
       << search.plant_yaws.size() << "\n";
  for (const auto& pair : search.keys)
    for (const anim::KeyPosture& k : pair)
      write_key(text, k);
  for (double y : search.plant_yaws)
    text << exact_double(y) << "\n";
  text << "end\n";
  std::filesystem::create_directories(dir);
  write_file_atomically(out.file, text.str());
  return out;
}

}  // namespace liondance::pipeline
