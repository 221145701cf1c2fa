#include "farm/slurm.h"

#include <algorithm>
#include <sstream>

#include "core/process.h"
#include "farm/farm_state.h"

namespace liondance::farm {

std::vector<int> parse_task_ids(const std::string& spec) {
  std::vector<int> out;
  const std::string s = spec.substr(0, spec.find('%'));
  std::stringstream items(s);
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) continue;
    try {
      const std::size_t dash = item.find('-');
      const std::size_t colon = item.find(':');
      const int step = colon == std::string::npos ? 1 : std::stoi(item.substr(colon + 1));
      const int a = std::stoi(item.substr(0, dash));
      const int b = dash == std::string::npos ? a : std::stoi(item.substr(dash + 1, colon));
      for (int t = a; t <= b; t += std::max(step, 1))
        out.push_back(t);
    } catch (const std::exception&) {
    }
  }
  return out;
}

std::vector<JobRecord> parse_scontrol(const std::string& text) {
  std::vector<JobRecord> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.compare(0, 6, "JobId=") != 0) continue;
    JobRecord r;
    std::istringstream words(line);
    for (std::string w; words >> w;) {
      const std::size_t eq = w.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = w.substr(0, eq), value = w.substr(eq + 1);
      if (key == "JobId") r.job_id = value;
      if (key == "ArrayJobId") r.array_job_id = value;
      if (key == "ArrayTaskId") r.tasks = parse_task_ids(value);
      if (key == "JobState") r.state = value;
      if (key == "Reason") r.reason = value;
      if (key == "ExitCode") r.exit_code = value;
      if (key == "NodeList") r.nodes = value;
    }
    out.push_back(r);
  }
  return out;
}

std::optional<std::string> parse_parsable(const std::string& out) {
  std::istringstream lines(out);
  std::optional<std::string> id;
  for (std::string line; std::getline(lines, line);) {
    const std::string head = line.substr(0, line.find(';'));
    if (!head.empty() && head.find_first_not_of("0123456789") == std::string::npos) id = head;
  }
  return id;
}

std::string sbatch(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"sbatch"};
  argv.insert(argv.end(), args.begin(), args.end());
  const Captured r = run_capture(argv);
  if (r.status == 127 && r.out.empty())
    throw FarmError(
        "sbatch not found: is Slurm installed here? (scripts/slurm-cluster up brings up a "
        "local cluster; --engine local runs without Slurm)");
  const std::optional<std::string> id = parse_parsable(r.out);
  if (r.status != 0 || !id) {
    std::string message = r.err.empty() ? r.out : r.err;
    while (!message.empty() && message.back() == '\n')
      message.pop_back();
    throw FarmError("sbatch failed (exit " + std::to_string(r.status) + "): " + message);
  }
  return *id;
}

JobQuery ask_job(const std::string& id) {
  // A controller that does not answer makes scontrol retry for a long while (up to a minute
  // for a missing config): bounded, and asked only once per process after that.
  static std::string no_answer;
  JobQuery q;
  if (!no_answer.empty()) {
    q.message = no_answer;
    return q;
  }
  const Captured r = run_capture({"timeout", "20", "scontrol", "show", "job", "-o", id});
  q.records = parse_scontrol(r.out);
  if (r.status == 0 && !q.records.empty()) {
    q.answer = JobQuery::Answer::kKnown;
  } else if (r.err.find("Invalid job id") != std::string::npos) {
    q.answer = JobQuery::Answer::kUnknownJob;
  } else {
    q.message = r.status == 124   ? "scontrol did not answer within 20 s"
                : r.status == 127 ? "no scontrol here"
                : r.err.empty()   ? "scontrol exited with " + std::to_string(r.status)
                                  : r.err.substr(0, r.err.find('\n'));
    no_answer = q.message;
  }
  return q;
}

std::optional<std::vector<JobRecord>> query_job(const std::string& id) {
  JobQuery q = ask_job(id);
  if (q.answer != JobQuery::Answer::kKnown) return std::nullopt;
  return std::move(q.records);
}

bool scancel(const std::string& id) {
  return run_capture({"scancel", id}).status == 0;
}

bool in_flight(const std::string& state) {
  for (const char* s : {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED",
                        "REQUEUE_HOLD", "REQUEUE_FED", "RESIZING", "SIGNALING", "STAGE_OUT",
                        "STOPPED", "RESV_DEL_HOLD", "POWER_UP_NODE"})
    if (state == s) return true;
  return false;
}

}  // namespace liondance::farm
