#pragma once
// The scripts a farm folder holds. render-<n>.sbatch is one job array: task i renders chunk i
// with `liondance render SHOT --frames <chunk> --resume --no-preview --threads C -q`, writes
// its frames' JSON log and its exit record; Slurm runs it with SLURM_ARRAY_TASK_ID, the local
// engine with LIONDANCE_TASK_ID. Every name and path in them is single-quoted (shell_quote).

#include <string>
#include <vector>

#include "farm/farm_state.h"

namespace liondance::farm {

// The task script of submission `sub` (its chunks, cpus per task, array throttle).
std::string render_script(const FarmState& state, const Submission& sub);

// The assemble job's script: `liondance farm assemble <farm folder>` in the work folder.
std::string assemble_script(const FarmState& state);

// sbatch's arguments for submission `sub`'s array (without "sbatch"; the script path last).
std::vector<std::string> array_sbatch_args(const FarmState& state, const Submission& sub);

// sbatch's arguments for the assemble job after `after_ok` (the new array) and `after_any`
// (arrays of earlier submissions still running, whose frames it also checks).
std::vector<std::string> assemble_sbatch_args(const FarmState& state, const std::string& after_ok,
                                              const std::vector<std::string>& after_any);

// submit-<n>.sh: the two sbatch commands, quoted, the second using the first's job id.
std::string submit_script(const FarmState& state, const Submission& sub,
                          const std::vector<std::string>& after_any);

// "0-11%4": the --array value of `tasks` tasks with at most `max_running` at once (0: no cap).
std::string array_spec(std::size_t tasks, int max_running);

}  // namespace liondance::farm
