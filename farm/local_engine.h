#pragma once
// --engine local: a submission's tasks on this machine, `jobs` at a time, each the same task
// script Slurm would run (bash render-<n>.sbatch with LIONDANCE_TASK_ID set), with the same
// per-task logs and exit records; the caller assembles afterwards.

#include <ostream>

#include "farm/farm_state.h"

namespace liondance::farm {

// Runs every task of `sub`; a line per task as it ends goes to `out`. Returns how many failed.
int run_local(const FarmState& state, const Submission& sub, int jobs, std::ostream& out);

}  // namespace liondance::farm
