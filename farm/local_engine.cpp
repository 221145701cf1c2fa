#include "farm/local_engine.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>

#include "core/process.h"

namespace liondance::farm {

int run_local(const FarmState& state, const Submission& sub, int jobs, std::ostream& out) {
  std::map<pid_t, std::size_t> running;  // pid -> task
  std::size_t next = 0;
  int failed = 0;
  const std::string script = (state.dir / sub.script()).string();
  while (next < sub.chunks.size() || !running.empty()) {
    // Start tasks until `jobs` run.
    while (next < sub.chunks.size() && int(running.size()) < std::max(jobs, 1)) {
      const std::size_t t = next++;
      const pid_t pid = spawn_logged(
          {"bash", script},
          {{"LIONDANCE_TASK_ID", std::to_string(t)}, {"LIONDANCE_JOB_ID", sub.array_job}},
          state.logs() / (sub.task_id(t) + ".log"));
      if (pid < 0) {
        out << fmt::format("task {}: cannot start bash: {}\n", sub.task_id(t),
                           std::strerror(errno));
        ++failed;
        continue;
      }
      running[pid] = t;
    }
    if (running.empty()) continue;
    // Wait for one of ours to end.
    const auto [pid, status] = wait_any();
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t t = it->second;
    running.erase(it);
    if (status != 0) ++failed;
    out << fmt::format("task {} (frames {}): {}\n", sub.task_id(t), sub.chunks[t],
                       status == 0 ? std::string("done") : fmt::format("exit {}", status));
  }
  return failed;
}

}  // namespace liondance::farm
