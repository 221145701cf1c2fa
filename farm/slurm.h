#pragma once
// The few Slurm commands the farm uses, run without a shell: sbatch --parsable to submit,
// scontrol show job -o to read job and array-task states, scancel. The cluster is whatever
// the environment names (SLURM_CONF, else /etc/slurm/slurm.conf).

#include <optional>
#include <string>
#include <vector>

namespace liondance::farm {

// One line of `scontrol show job -o`: a job, an array task, or a pending block of tasks.
struct JobRecord {
  std::string job_id;        // JobId
  std::string array_job_id;  // ArrayJobId ("" for a plain job)
  std::vector<int> tasks;    // ArrayTaskId expanded ("2-3%2" -> 2, 3); empty for a plain job
  std::string state;         // JobState: PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, ...
  std::string reason;        // Reason: None, Dependency, NonZeroExitCode, ...
  std::string exit_code;     // ExitCode "1:0" (status:signal)
  std::string nodes;         // NodeList
};

// Parses `scontrol show job -o` output (one record per line).
std::vector<JobRecord> parse_scontrol(const std::string& text);
// "3", "2-3%2", "0,4-6": the task indices.
std::vector<int> parse_task_ids(const std::string& spec);
// The job id in `sbatch --parsable` output ("123" or "123;cluster"); nullopt when none.
std::optional<std::string> parse_parsable(const std::string& out);

// Submits; returns the job id. Throws FarmError with sbatch's message when it fails.
std::string sbatch(const std::vector<std::string>& args);
// What Slurm says of job `id` (all its array tasks).
struct JobQuery {
  enum class Answer { kKnown, kUnknownJob, kNoAnswer };
  Answer answer = Answer::kNoAnswer;
  std::vector<JobRecord> records;  // kKnown
  std::string message;             // kNoAnswer: why (no scontrol, no controller, ...)
};
// kUnknownJob: Slurm answered but has forgotten the job (it ended more than MinJobAge ago, or
// the cluster was rebuilt); kNoAnswer: no scontrol, or no controller to ask.
JobQuery ask_job(const std::string& id);
// The records when Slurm knows the job, else nullopt.
std::optional<std::vector<JobRecord>> query_job(const std::string& id);
// scancel `id` ("12", "12_3"); false when scancel failed.
bool scancel(const std::string& id);

// States in which a task may still write frames: PENDING, RUNNING, REQUEUED, ...
bool in_flight(const std::string& state);

}  // namespace liondance::farm
