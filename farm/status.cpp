#include "farm/status.h"

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <deque>
#include <fstream>
#include <map>
#include <optional>

#include "farm/assemble.h"
#include "farm/slurm.h"
#include "pipeline/frame_check.h"
#include "pipeline/frame_digest.h"
#include "pipeline/frame_list.h"
#include "pipeline/production.h"

namespace liondance::farm {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct ExitRecord {
  int exit = 0;
  double start = 0, end = 0;
  std::string host;
};

std::optional<ExitRecord> read_exit_record(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    ExitRecord r;
    r.exit = j.at("exit").get<int>();
    r.start = j.value("start", 0.0);
    r.end = j.value("end", 0.0);
    r.host = j.value("host", "");
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

// Slurm's record of task `task` of array `array_job` among `records`.
const JobRecord* find_task(const std::vector<JobRecord>& records, const std::string& array_job,
                           std::size_t task) {
  for (const JobRecord& r : records)
    if (r.array_job_id == array_job &&
        std::find(r.tasks.begin(), r.tasks.end(), int(task)) != r.tasks.end())
      return &r;
  return nullptr;
}

// Is the local engine that runs a submission's tasks (`runner`: "<host> <pid>") still running?
bool runner_alive(const std::string& runner) {
  const std::size_t space = runner.find(' ');
  if (space == std::string::npos) return false;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  if (runner.substr(0, space) != host) return false;
  // /proc/PID/stat: "pid (name) S ...": alive unless gone or a zombie.
  std::ifstream stat("/proc/" + runner.substr(space + 1) + "/stat");
  std::string text;
  std::getline(stat, text);
  const std::size_t paren = text.rfind(") ");
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] != 'Z' &&
         text[paren + 2] != 'X';
}

}  // namespace

bool failed_state(const std::string& state) {
  for (const char* s : {"FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL",
                        "DEADLINE", "PREEMPTED", "NO_RECORD", "SPECIAL_EXIT"})
    if (state == s) return true;
  return false;
}

std::string tail_lines(const fs::path& file, int lines) {
  std::ifstream in(file);
  if (!in) return "";
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (int(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const std::string& l : last)
    out += l + "\n";
  return out;
}

pipeline::ShotDigest farm_digest(const FarmState& state, const shot::Shot& shot) {
  return pipeline::ShotDigest(shot, pipeline::file_digest(state.liondance));
}

FarmStatus farm_status(const FarmState& state, const shot::Shot& shot) {
  FarmStatus st;
  st.state = state;

  // Tasks and assemble jobs, submission by submission.
  std::map<int, std::vector<std::size_t>> frame_tasks;  // frame -> indices into st.tasks
  for (const Submission& sub : state.submissions) {
    SubmissionStatus ss;
    ss.number = sub.number;
    ss.engine = sub.engine;
    ss.array_job = sub.array_job;
    ss.assemble_job = sub.assemble_job;
    ss.submitted_at = sub.submitted_at;
    JobQuery query;
    if (sub.engine == "slurm" && !sub.dry_run && !sub.array_job.empty()) {
      query = ask_job(sub.array_job);
      if (query.answer == JobQuery::Answer::kNoAnswer) {
        st.slurm_problem = query.message;
        ss.in_flight = true;  // cannot tell: assume its tasks may still run
      }
    }
    const bool no_answer =
        sub.engine == "slurm" && !sub.dry_run && query.answer == JobQuery::Answer::kNoAnswer;
    for (std::size_t t = 0; t < sub.chunks.size(); ++t) {
      TaskStatus ts;
      ts.submission = sub.number;
      ts.task = t;
      ts.id = sub.task_id(t);
      ts.frames = sub.chunks[t];
      ts.log = state.logs() / (ts.id + ".log");
      const std::optional<ExitRecord> exit = read_exit_record(state.tasks() / (ts.id + ".json"));
      if (exit) {
        ts.start = exit->start;
        ts.end = exit->end;
        ts.host = exit->host;
        ++ss.timed_tasks;
        ss.task_seconds += exit->end - exit->start;
        if (ss.first_start == 0 || exit->start < ss.first_start) ss.first_start = exit->start;
        ss.last_end = std::max(ss.last_end, exit->end);
        // Render seconds only of tasks that ended, so that the two sums compare.
        std::ifstream in(state.logs() / (ts.id + ".render.jsonl"));
        for (std::string line; std::getline(in, line);) {
          try {
            const json j = json::parse(line);
            if (j.value("status", "") != "rendered") continue;
            ss.render_seconds += j.value("seconds", 0.0);
            ++ss.rendered_frames;
          } catch (const json::exception&) {
          }
        }
      }
      const JobRecord* rec = find_task(query.records, sub.array_job, t);
      if (sub.dry_run) {
        ts.state = "NOT_SUBMITTED";
      } else if (rec) {
        ts.state = rec->state;
        ts.reason = rec->reason;
        if (ts.host.empty() && rec->nodes != "(null)") ts.host = rec->nodes;
      } else if (exit) {
        ts.state = exit->exit == 0 ? "COMPLETED" : "FAILED";
        ts.reason = "exit " + std::to_string(exit->exit);
      } else if (no_answer) {
        ts.state = "NO_ANSWER";
      } else if (sub.engine == "local" && runner_alive(sub.runner)) {
        ts.state = fs::exists(ts.log) ? "RUNNING" : "PENDING";
      } else if (fs::exists(ts.log)) {
        ts.state = "NO_RECORD";
      } else {
        ts.state = "UNKNOWN";
      }
      if (in_flight(ts.state)) ss.in_flight = true;
      for (int f : pipeline::parse_frame_list(ts.frames))
        frame_tasks[f].push_back(st.tasks.size());
      st.tasks.push_back(ts);
    }
    // The assemble job.
    if (sub.dry_run) {
      ss.assemble_state = "NOT_SUBMITTED";
    } else if (!sub.assemble_job.empty()) {
      const std::optional<std::vector<JobRecord>> a = query_job(sub.assemble_job);
      if (a && !a->empty()) {
        ss.assemble_state = a->front().state;
        if (a->front().reason != "None") ss.assemble_state += " (" + a->front().reason + ")";
        if (in_flight(a->front().state)) ss.in_flight = true;
      } else {
        ss.assemble_state = "UNKNOWN";
      }
    } else {
      ss.assemble_state = sub.engine == "local" ? "IN_PROCESS" : "NONE";
    }
    st.submissions.push_back(ss);
  }

  // Frames: on disk first, else what their latest task is doing.
  const std::vector<std::string> channels = pipeline::expected_channels(shot.render);
  const pipeline::ShotDigest digest = farm_digest(state, shot);
  for (int f : pipeline::parse_frame_list(state.frames)) {
    FrameStatus fs_;
    fs_.frame = f;
    fs_.file = pipeline::frame_file(state.pattern, state.shot, f);
    const pipeline::FrameDigest expected = digest.frame(f);
    const pipeline::FrameCheck c =
        pipeline::check_frame(fs_.file, shot.render.width, shot.render.height, channels, &expected);
    const auto tasks = frame_tasks.find(f);
    const TaskStatus* task = tasks == frame_tasks.end() ? nullptr : &st.tasks[tasks->second.back()];
    if (task) fs_.task = task->id;
    if (c.ok) {
      fs_.state = "done";
      fs_.pixel_hash = c.pixel_hash;
      ++st.done;
    } else {
      fs_.problem = c.problem;
      if (task && task->state == "NO_ANSWER") {
        fs_.state = "unknown";
        ++st.unknown;
      } else if (c.stale && (!task || !in_flight(task->state))) {
        fs_.state = "stale";
        fs_.problem = c.problem.substr(c.problem.find(": ") + 2);  // "rendered with other ..."
        ++st.stale;
      } else if (!task || task->state == "UNKNOWN" || task->state == "NOT_SUBMITTED") {
        fs_.state = "missing";
        ++st.missing;
      } else if (task->state == "RUNNING" || task->state == "COMPLETING") {
        fs_.state = "running";
        ++st.running;
      } else if (in_flight(task->state)) {
        fs_.state = "pending";
        ++st.pending;
      } else {
        fs_.state = "failed";
        if (task->state == "COMPLETED")
          fs_.problem = "its task completed but the frame is " + c.problem;
        ++st.failed;
      }
    }
    st.frames.push_back(fs_);
  }

  // The manifest of the last assemble step.
  st.manifest = manifest_path(state);
  try {
    const Manifest m = read_manifest(st.manifest);
    st.assembled = m.complete && m.frames == state.frames;
  } catch (const FarmError&) {
  }
  return st;
}

std::string format_status(const FarmStatus& st, int log_lines) {
  const FarmState& s = st.state;
  std::string out = fmt::format("farm {}\n  shot {}, {} frames ({}), {} per task\n", s.dir.string(),
                                s.shot, st.frames.size(), s.frames, s.chunk);
  if (!st.slurm_problem.empty())
    out += "warning: Slurm did not answer (" + st.slurm_problem +
           "): states of tasks without an exit record are unknown\n";
  out += fmt::format("frames: {} done, {} running, {} pending, {} failed, {} missing{}{}\n",
                     st.done, st.running, st.pending, st.failed, st.missing,
                     st.stale > 0 ? fmt::format(", {} stale", st.stale) : "",
                     st.unknown > 0 ? fmt::format(", {} unknown", st.unknown) : "");
  for (const SubmissionStatus& ss : st.submissions) {
    std::map<std::string, int> counts;
    int n = 0;
    for (const TaskStatus& t : st.tasks)
      if (t.submission == ss.number) {
        ++counts[t.state];
        ++n;
      }
    std::string summary;
    for (const auto& [state, count] : counts)
      summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", count, state);
    out += fmt::format("submission {} ({}): {} job {}, {} tasks: {}", ss.number, ss.engine,
                       ss.engine == "slurm" ? "array" : "run", ss.array_job, n, summary);
    if (!ss.assemble_job.empty())
      out += fmt::format("; assemble job {} {}", ss.assemble_job, ss.assemble_state);
    out += "\n";
    if (ss.timed_tasks > 0) {
      const double beyond = (ss.task_seconds - ss.render_seconds) / ss.timed_tasks;
      out += fmt::format(
          "  timing: {} ended tasks took {:.2f} s, rendering their {} frames {:.2f} s: {:.2f} s a "
          "task beyond the render; first start {:.2f} s, last end {:.2f} s after submitting\n",
          ss.timed_tasks, ss.task_seconds, ss.rendered_frames, ss.render_seconds, beyond,
          ss.first_start - ss.submitted_at, ss.last_end - ss.submitted_at);
    }
  }
  for (const TaskStatus& t : st.tasks) {
    if (!failed_state(t.state)) continue;
    // Only tasks whose frames are still not done matter.
    bool open = false;
    for (const FrameStatus& f : st.frames)
      if (f.task == t.id && f.state != "done") open = true;
    if (!open) continue;
    out += fmt::format("task {} {}{} (frames {}{}), log {}:\n", t.id, t.state,
                       t.reason.empty() || t.reason == "None" ? "" : " " + t.reason, t.frames,
                       t.host.empty() ? "" : ", on " + t.host, t.log.string());
    std::string tail = tail_lines(t.log, log_lines);
    if (tail.empty()) tail = "(no log)\n";
    std::size_t at = 0;
    while (at < tail.size()) {
      const std::size_t nl = tail.find('\n', at);
      out += "  | " + tail.substr(at, nl - at) + "\n";
      at = nl + 1;
    }
  }
  std::string not_done;
  int listed = 0;
  for (const FrameStatus& f : st.frames)
    if (f.state == "failed" || f.state == "missing" || f.state == "stale") {
      if (listed++ < 8)
        not_done += f.problem == f.state
                        ? fmt::format("  frame {} {}\n", f.frame, f.state)
                        : fmt::format("  frame {} {}: {}\n", f.frame, f.state, f.problem);
    }
  if (listed > 8) not_done += fmt::format("  ... and {} more\n", listed - 8);
  out += not_done;
  out += st.assembled ? fmt::format("assembled: {}\n", st.manifest.string())
                      : std::string("not assembled yet\n");
  return out;
}

std::string status_json(const FarmStatus& st) {
  json frames = json::array(), tasks = json::array(), subs = json::array();
  for (const FrameStatus& f : st.frames) {
    json j{{"frame", f.frame}, {"file", f.file.string()}, {"state", f.state}, {"task", f.task}};
    if (f.state == "done")
      j["pixel_hash"] = hash_hex(f.pixel_hash);
    else
      j["problem"] = f.problem;
    frames.push_back(j);
  }
  for (const TaskStatus& t : st.tasks)
    tasks.push_back(json{{"submission", t.submission},
                         {"task", t.task},
                         {"id", t.id},
                         {"frames", t.frames},
                         {"state", t.state},
                         {"reason", t.reason},
                         {"host", t.host},
                         {"start", t.start},
                         {"end", t.end},
                         {"log", t.log.string()}});
  for (const SubmissionStatus& s : st.submissions)
    subs.push_back(json{{"number", s.number},
                        {"engine", s.engine},
                        {"array_job", s.array_job},
                        {"assemble_job", s.assemble_job},
                        {"assemble_state", s.assemble_state},
                        {"in_flight", s.in_flight},
                        {"submitted_at", s.submitted_at},
                        {"first_start", s.first_start},
                        {"last_end", s.last_end},
                        {"task_seconds", s.task_seconds},
                        {"render_seconds", s.render_seconds},
                        {"timed_tasks", s.timed_tasks},
                        {"rendered_frames", s.rendered_frames}});
  const json j{{"farm", st.state.dir.string()},
               {"shot", st.state.shot},
               {"frame_list", st.state.frames},
               {"done", st.done},
               {"running", st.running},
               {"pending", st.pending},
               {"failed", st.failed},
               {"missing", st.missing},
               {"stale", st.stale},
               {"unknown", st.unknown},
               {"slurm_problem", st.slurm_problem},
               {"assembled", st.assembled},
               {"manifest", st.manifest.string()},
               {"frames", frames},
               {"tasks", tasks},
               {"submissions", subs}};
  return j.dump(2) + "\n";
}

}  // namespace liondance::farm
