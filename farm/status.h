#pragma once
// Where a farm stands: each frame (done on disk and valid, running, pending, failed, missing),
// each task (Slurm's state while it remembers the job, else the task's exit record), each
// assemble job, and how long the tasks took beyond the render itself.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "farm/farm_state.h"
#include "pipeline/frame_digest.h"
#include "shot/shot.h"

namespace liondance::farm {

struct TaskStatus {
  int submission = 1;
  std::size_t task = 0;
  std::string id;      // "<job>_<task>", as in the log names
  std::string frames;  // its chunk
  // Slurm's JobState (PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, TIMEOUT, ...), else from
  // the exit record (COMPLETED, FAILED); for the local engine RUNNING or PENDING while the
  // process running the tasks lives; NO_RECORD when it left a log but no exit record (cancelled
  // or killed); UNKNOWN when nothing is known; NO_ANSWER when Slurm could not be asked;
  // NOT_SUBMITTED for a dry run.
  std::string state;
  std::string reason;  // Slurm's Reason, or "exit N"
  std::string host;
  double start = 0, end = 0;  // from the exit record (0 when none)
  std::filesystem::path log;  // logs/<id>.log
};

struct FrameStatus {
  int frame = 0;
  std::filesystem::path file;
  // "done", "running", "pending", "failed", "missing", "unknown"; "stale": whole, but rendered
  // with other settings, shot, assets or build than the farm's now (and no task renders it).
  std::string state;
  std::string problem;  // check_frame's, for frames not done ("missing", "truncated ...")
  std::string task;     // the task that renders (rendered) it, "" when none
  std::uint64_t pixel_hash = 0;
};

struct SubmissionStatus {
  int number = 1;
  std::string engine, array_job, assemble_job;
  std::string assemble_state;  // Slurm's, or COMPLETED/FAILED from the manifest, or UNKNOWN
  bool in_flight = false;      // a task or the assemble job may still run
  // Timing of the tasks that ended with an exit record: their durations and the seconds their
  // render logs give for the frames they rendered.
  double submitted_at = 0, first_start = 0, last_end = 0;
  double task_seconds = 0;    // summed over tasks with an exit record
  double render_seconds = 0;  // summed "seconds" of the frames the tasks rendered
  int timed_tasks = 0, rendered_frames = 0;
};

struct FarmStatus {
  FarmState state;
  std::vector<FrameStatus> frames;
  std::vector<TaskStatus> tasks;
  std::vector<SubmissionStatus> submissions;
  int done = 0, running = 0, pending = 0, failed = 0, missing = 0, stale = 0;
  int unknown = 0;            // frames of tasks Slurm could not be asked about
  std::string slurm_problem;  // why Slurm did not answer ("" when it did, or was not asked)
  bool assembled = false;     // the manifest says every frame was verified
  std::filesystem::path manifest;
};

// What the farm's frames must record (pipeline/frame_digest.h): the shot as it is now, rendered
// by the farm's binary (state.liondance).
pipeline::ShotDigest farm_digest(const FarmState& state, const shot::Shot& shot);

// Reads the disk (every frame is checked, its digest too) and asks Slurm about the farm's jobs.
FarmStatus farm_status(const FarmState& state, const shot::Shot& shot);

// A task state that counts as a failure (FAILED, CANCELLED, TIMEOUT, NODE_FAIL, NO_RECORD, ...).
bool failed_state(const std::string& state);

// The report `farm status` prints, with the last `log_lines` lines of each failed task's log.
std::string format_status(const FarmStatus& status, int log_lines);
// The same as JSON.
std::string status_json(const FarmStatus& status);

// The last `lines` lines of a text file ("" when unreadable).
std::string tail_lines(const std::filesystem::path& file, int lines);

}  // namespace liondance::farm
