#pragma once
// A farm folder (<output folder>/farm/<shot>-<time>/) and its state file farm.json: what was
// submitted (the shot, the binary, the output pattern, the frames and their chunks) and every
// submission's job ids, so that `farm status` and `farm resubmit` can find their way back.
//
// Layout of a farm folder:
//   farm.json                 this state
//   render-<n>.sbatch         submission n's task script (a job array; also run by --engine local)
//   assemble.sbatch           the assemble job's script
//   submit-<n>.sh             the sbatch commands of submission n, quoted, to rerun by hand
//   logs/<job>_<task>.log     each task's output (Slurm's %A_%a); assemble-<job>.log
//   logs/<job>_<task>.render.jsonl   the frames the task rendered (liondance render --log)
//   tasks/<job>_<task>.json   the task's exit record: exit status, start, end, host

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "shot/shot.h"

namespace liondance::farm {

struct Submission {
  int number = 1;                   // 1, 2, ...: render-<number>.sbatch
  std::string engine = "slurm";     // "slurm" or "local"
  std::string array_job;            // the Slurm array job id, or "local-<number>"
  std::string assemble_job;         // the assemble job id ("" when none: local, dry run)
  std::vector<std::string> chunks;  // task i renders chunks[i] (a frame list)
  int max_running = 0;              // 0: no cap
  int cpus_per_task = 1;
  double submitted_at = 0;  // Unix seconds
  bool dry_run = false;
  std::string runner;  // local engine: "<host> <pid>" of the process running the tasks

  std::string script() const { return "render-" + std::to_string(number) + ".sbatch"; }
  std::string task_id(std::size_t task) const { return array_job + "_" + std::to_string(task); }
};

struct FarmState {
  std::filesystem::path dir;  // the farm folder (not stored: where it was read)
  std::string shot;           // absolute path of the shot file
  std::string workdir;        // the folder the tasks run in (where submit ran)
  std::string liondance;      // absolute path of the binary the tasks run
  std::string pattern;        // the output pattern, absolute ("<shot>" and #### unexpanded)
  std::string frames;         // every frame of the farm, as a frame list
  int chunk = 8;              // frames per task
  std::string partition;
  std::vector<std::string> sbatch_args;  // extra sbatch options, passed as given
  double created = 0;                    // Unix seconds
  std::vector<Submission> submissions;

  std::filesystem::path logs() const { return dir / "logs"; }
  std::filesystem::path tasks() const { return dir / "tasks"; }
  std::filesystem::path file() const { return dir / "farm.json"; }
};

class FarmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads <dir>/farm.json; throws FarmError naming the file.
FarmState read_state(const std::filesystem::path& dir);
// Writes <state.dir>/farm.json atomically (and makes logs/ and tasks/).
void write_state(const FarmState& state);

// The farm folders of a shot, newest first (<output folder>/farm/<shot>-*/farm.json).
std::vector<std::filesystem::path> farm_dirs_of(const shot::Shot& shot, const std::string& pattern);
// A new farm folder for the shot: <output folder>/farm/<shot>-<YYYYmmdd-HHMMSS>[-k], made.
std::filesystem::path new_farm_dir(const shot::Shot& shot, const std::string& pattern);

// The shot's output pattern made absolute against the current folder (tasks may start
// anywhere): "out/<shot>.####.exr" -> "/work/run/out/<shot>.####.exr".
std::string absolute_pattern(const std::string& pattern);

// Unix time now, in seconds.
double unix_now();

}  // namespace liondance::farm
