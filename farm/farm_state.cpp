#include "farm/farm_state.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "pipeline/production.h"

namespace liondance::farm {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json to_json(const Submission& s) {
  return json{{"number", s.number},
              {"engine", s.engine},
              {"array_job", s.array_job},
              {"assemble_job", s.assemble_job},
              {"chunks", s.chunks},
              {"max_running", s.max_running},
              {"cpus_per_task", s.cpus_per_task},
              {"submitted_at", s.submitted_at},
              {"dry_run", s.dry_run},
              {"runner", s.runner}};
}

Submission submission_from(const json& j) {
  Submission s;
  s.number = j.at("number").get<int>();
  s.engine = j.at("engine").get<std::string>();
  s.array_job = j.at("array_job").get<std::string>();
  s.assemble_job = j.value("assemble_job", "");
  s.chunks = j.at("chunks").get<std::vector<std::string>>();
  s.max_running = j.value("max_running", 0);
  s.cpus_per_task = j.value("cpus_per_task", 1);
  s.submitted_at = j.value("submitted_at", 0.0);
  s.dry_run = j.value("dry_run", false);
  s.runner = j.value("runner", "");
  return s;
}

}  // namespace

FarmState read_state(const fs::path& dir) {
  const fs::path file = dir / "farm.json";
  std::ifstream in(file);
  if (!in) throw FarmError(file.string() + ": no farm state here (not a farm folder?)");
  FarmState s;
  try {
    const json j = json::parse(in);
    s.shot = j.at("shot").get<std::string>();
    s.workdir = j.at("workdir").get<std::string>();
    s.liondance = j.at("liondance").get<std::string>();
    s.pattern = j.at("pattern").get<std::string>();
    s.frames = j.at("frames").get<std::string>();
    s.chunk = j.at("chunk").get<int>();
    s.partition = j.value("partition", "");
    s.sbatch_args = j.value("sbatch_args", std::vector<std::string>{});
    s.created = j.value("created", 0.0);
    for (const json& sub : j.at("submissions"))
      s.submissions.push_back(submission_from(sub));
  } catch (const json::exception& e) {
    throw FarmError(file.string() + ": " + e.what());
  }
  s.dir = dir;
  return s;
}

void write_state(const FarmState& s) {
  fs::create_directories(s.logs());
  fs::create_directories(s.tasks());
  json subs = json::array();
  for (const Submission& sub : s.submissions)
    subs.push_back(to_json(sub));
  const json j{{"version", 1},
               {"shot", s.shot},
               {"workdir", s.workdir},
               {"liondance", s.liondance},
               {"pattern", s.pattern},
               {"frames", s.frames},
               {"chunk", s.chunk},
               {"partition", s.partition},
               {"sbatch_args", s.sbatch_args},
               {"created", s.created},
               {"submissions", subs}};
  write_file_atomically(s.file(), j.dump(2) + "\n");
}

std::string absolute_pattern(const std::string& pattern) {
  return fs::absolute(fs::path(pattern)).lexically_normal().string();
}

std::vector<fs::path> farm_dirs_of(const shot::Shot& shot, const std::string& pattern) {
  const fs::path root = pipeline::output_folder(pattern, shot.file) / "farm";
  const std::string prefix = pipeline::shot_name(shot.file) + "-";
  std::vector<std::pair<double, fs::path>> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
    const std::string name = e.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0 || !fs::exists(e.path() / "farm.json"))
      continue;
    try {
      found.emplace_back(read_state(e.path()).created, e.path());
    } catch (const FarmError&) {
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second > b.second;
  });
  std::vector<fs::path> out;
  for (const auto& f : found)
    out.push_back(f.second);
  return out;
}

fs::path new_farm_dir(const shot::Shot& shot, const std::string& pattern) {
  const fs::path root = pipeline::output_folder(pattern, shot.file) / "farm";
  fs::create_directories(root);
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  const std::string base = pipeline::shot_name(shot.file) + "-" + stamp;
  for (int k = 1;; ++k) {
    const fs::path dir = root / (k == 1 ? base : base + "-" + std::to_string(k));
    // create_directory is atomic: two submits in the same second get different folders.
    if (fs::create_directory(dir)) return dir;
  }
}

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace liondance::farm
