#pragma once
// Sending a submission out: its scripts into the farm folder, then to Slurm (the render array,
// then the assemble job after it) or through the local engine; and waiting for it to end.

#include <ostream>
#include <string>
#include <vector>

#include "farm/farm_state.h"

namespace liondance::farm {

// Writes render-<n>.sbatch, assemble.sbatch and submit-<n>.sh (executable) for `sub`; only
// assemble.sbatch when `sub` has no chunks.
// `after_any`: arrays of earlier submissions still running (the assemble job waits for them).
void write_scripts(const FarmState& state, const Submission& sub,
                   const std::vector<std::string>& after_any);

// sbatch the array, then the assemble job afterok on it (and afterany on `after_any`); sets
// sub.array_job and sub.assemble_job. Throws FarmError when sbatch fails (an array that was
// submitted keeps its id in `sub`).
void submit_slurm(const FarmState& state, Submission& sub,
                  const std::vector<std::string>& after_any);

// Submits only an assemble job (frames all there or rendering in `after_any`); its id.
std::string submit_assemble(const FarmState& state, const std::vector<std::string>& after_any);

// Polls Slurm until submission `sub`'s array and assemble job have left the queue.
void wait_for(const Submission& sub, double poll_seconds = 0.5);

// Records `job` -> farm folder in the user's job index ($XDG_STATE_HOME/liondance/farm-jobs,
// else ~/.local/state/...), so `farm status JOB` finds the folder after Slurm forgot the job.
void remember_job(const std::string& job, const std::filesystem::path& farm_dir);
// The farm folder of `job`: Slurm's record of its script while it has one, else the index.
std::filesystem::path find_job_dir(const std::string& job);

}  // namespace liondance::farm
