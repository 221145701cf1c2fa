#include "farm/submit.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "core/atomic_file.h"
#include "core/process.h"
#include "farm/job_script.h"
#include "farm/slurm.h"

namespace liondance::farm {

namespace fs = std::filesystem;

namespace {

void write_executable(const fs::path& file, const std::string& text) {
  write_file_atomically(file, text);
  fs::permissions(file, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
}

fs::path job_index() {
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x)
    return fs::path(x) / "liondance" / "farm-jobs";
  if (const char* h = std::getenv("HOME"); h && *h)
    return fs::path(h) / ".local" / "state" / "liondance" / "farm-jobs";
  return {};
}

}  // namespace

void write_scripts(const FarmState& state, const Submission& sub,
                   const std::vector<std::string>& after_any) {
  fs::create_directories(state.logs());
  fs::create_directories(state.tasks());
  write_executable(state.dir / "assemble.sbatch", assemble_script(state));
  if (sub.chunks.empty()) return;  // an assemble job alone
  write_executable(state.dir / sub.script(), render_script(state, sub));
  write_executable(state.dir / ("submit-" + std::to_string(sub.number) + ".sh"),
                   submit_script(state, sub, after_any));
}

void submit_slurm(const FarmState& state, Submission& sub,
                  const std::vector<std::string>& after_any) {
  sub.submitted_at = unix_now();
  sub.array_job = sbatch(array_sbatch_args(state, sub));
  remember_job(sub.array_job, state.dir);
  sub.assemble_job = sbatch(assemble_sbatch_args(state, sub.array_job, after_any));
  remember_job(sub.assemble_job, state.dir);
}

std::string submit_assemble(const FarmState& state, const std::vector<std::string>& after_any) {
  const std::string id = sbatch(assemble_sbatch_args(state, "", after_any));
  remember_job(id, state.dir);
  return id;
}

void wait_for(const Submission& sub, double poll_seconds) {
  for (;;) {
    bool busy = false;
    for (const std::string& id : {sub.array_job, sub.assemble_job}) {
      if (id.empty()) continue;
      if (const auto records = query_job(id))
        for (const JobRecord& r : *records)
          if (in_flight(r.state)) busy = true;
    }
    if (!busy) return;
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_seconds));
  }
}

void remember_job(const std::string& job, const fs::path& farm_dir) {
  const fs::path index = job_index();
  if (index.empty()) return;
  std::error_code ec;
  fs::create_directories(index.parent_path(), ec);
  // One short line per job, appended (O_APPEND: whole lines even with several writers).
  std::ofstream out(index, std::ios::app);
  out << job << '\t' << farm_dir.string() << '\n';
}

fs::path find_job_dir(const std::string& job) {
  const std::string array = job.substr(0, job.find('_'));
  // Slurm's record names the script, which lives in the farm folder.
  const Captured r = run_capture({"timeout", "20", "scontrol", "show", "job", "-o", array});
  if (r.status == 0) {
    const std::size_t at = r.out.find(" Command=");
    if (at != std::string::npos) {
      const std::size_t start = at + 9;
      std::size_t end = r.out.find(" WorkDir=", start);
      if (end == std::string::npos) end = r.out.find_first_of(" \n", start);
      const fs::path dir = fs::path(r.out.substr(start, end - start)).parent_path();
      if (fs::exists(dir / "farm.json")) return dir;
    }
  }
  // The index: the newest line for the job wins (ids restart when a cluster is rebuilt).
  std::ifstream in(job_index());
  fs::path found;
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos && line.substr(0, tab) == array) found = line.substr(tab + 1);
  }
  if (!found.empty() && fs::exists(found / "farm.json")) return found;
  return {};
}

}  // namespace liondance::farm
