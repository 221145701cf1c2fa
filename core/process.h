#pragma once
// Child processes without a shell (posix_spawnp: the arguments arrive exactly as given):
// run-and-capture (sbatch, scontrol, scancel, ffmpeg for the preview movie), and
// start-then-wait for the farm's local engine.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace liondance {

struct Captured {
  int status = 127;  // exit status; 127 when it could not be started, 128 + N for signal N
  std::string out, err;
};

// Runs argv[0] (found on PATH), waits, returns its exit status and what it printed.
Captured run_capture(const std::vector<std::string>& argv);

// Starts argv[0] (found on PATH) with `env` added to this process's environment, stdin from
// /dev/null, stdout and stderr appended to `log`. Returns the pid, or -1 (errno kept).
pid_t spawn_logged(const std::vector<std::string>& argv,
                   const std::vector<std::pair<std::string, std::string>>& env,
                   const std::filesystem::path& log);

// Waits for any child started by spawn_logged; returns (pid, exit status as run_capture gives).
// pid -1 when there are none.
std::pair<pid_t, int> wait_any();

// True when `program` is found on PATH (or is a path to an executable file).
bool on_path(const std::string& program);

}  // namespace liondance
