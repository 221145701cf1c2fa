// liondance farm: a shot's frames as a job array on Slurm (or child processes here), in chunks
// of frames per task, each task rendering with --resume; an assemble job after them that
// verifies every frame and writes the movie, the contact sheet and a manifest. docs/farm.md.

#include <fmt/format.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/number_arg.h"
#include "core/atomic_file.h"
#include "farm/assemble.h"
#include "farm/chunks.h"
#include "farm/farm_state.h"
#include "farm/job_script.h"
#include "farm/local_engine.h"
#include "farm/shell.h"
#include "farm/slurm.h"
#include "farm/status.h"
#include "farm/submit.h"
#include "pipeline/frame_list.h"
#include "pipeline/production.h"
#include "shot/shot.h"

namespace liondance::cli {

namespace {

namespace fs = std::filesystem;

// Options shared by submit and resubmit; empty strings are "not given" (resubmit then keeps
// the farm's).
struct SubmitArgs {
  std::string shot;
  std::string frames;
  std::string chunk;
  std::string max_running;
  std::string cpus_per_task;
  std::string partition;
  std::vector<std::string> sbatch_args;
  std::string engine;
  std::string jobs;
  std::string liondance;
  std::string farm;  // resubmit: the farm folder (default: the shot's newest)
  bool dry_run = false;
  bool wait = false;
};

struct StatusArgs {
  std::string target;
  bool json = false;
  std::string lines = "20";
};

int bad_input(const std::string& message) {
  std::cerr << "liondance farm: " << message << "\n";
  return kExitBadInput;
}

int failure(const std::string& message) {
  std::cerr << "liondance farm: " << message << "\n";
  return kExitFailure;
}

// A whole-number option in [lo, hi]; nullopt (after a message) when it is not.
std::optional<int> count_option(const std::string& name, const std::string& text, int lo, int hi) {
  const std::optional<std::uint64_t> v = parse_count(text);
  if (!v || *v < std::uint64_t(lo) || *v > std::uint64_t(hi)) {
    std::cerr << fmt::format("liondance farm: {} must be a whole number in {}..{}, got '{}'\n",
                             name, lo, hi, text);
    return std::nullopt;
  }
  return int(*v);
}

bool partition_ok(const std::string& p) {
  if (p.empty()) return true;
  for (char c : p)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
          c == ','))
      return false;
  return true;
}

std::string this_binary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("liondance") : self.string();
}

unsigned cores() {
  return std::max(1u, std::thread::hardware_concurrency());
}

// Loads the shot; prints the error (exit code 2) when it cannot.
std::optional<shot::Shot> load(const std::string& file) {
  try {
    return shot::load_shot(file);
  } catch (const shot::ShotError& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  }
}

void print_status_line(const farm::FarmStatus& st) {
  std::cout << fmt::format(
      "{} frames: {} done, {} running, {} pending, {} failed, {} missing{}{}\n", st.frames.size(),
      st.done, st.running, st.pending, st.failed, st.missing,
      st.stale > 0 ? fmt::format(", {} stale", st.stale) : "", st.assembled ? "; assembled" : "");
}

// Plans and animates the shot, which caches the plan and the performance in `cache` for the
// tasks; kExitOk, or the exit code of the error it printed.
int produce(const shot::Shot& shot, const fs::path& cache,
            std::unique_ptr<pipeline::Production>& production) {
  try {
    production = std::make_unique<pipeline::Production>(shot, cache);
  } catch (const shot::ShotError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const pipeline::ProductionError& e) {
    std::cerr << "liondance farm: " << e.what() << "\n";
    return e.exit_code;
  }
  return kExitOk;
}

// Writes the scripts of `sub`, records it, and submits it (Slurm) or runs it (local).
int launch(farm::FarmState& state, farm::Submission sub, const std::vector<std::string>& after_any,
           const SubmitArgs& args, int jobs, const shot::Shot& shot) {
  if (sub.engine == "local") sub.array_job = "local-" + std::to_string(sub.number);
  if (sub.dry_run && sub.engine == "slurm") sub.array_job = "dry-run-" + std::to_string(sub.number);
  farm::write_scripts(state, sub, after_any);
  state.submissions.push_back(sub);
  farm::write_state(state);
  farm::Submission& recorded = state.submissions.back();
  const std::size_t tasks = sub.chunks.size();

  if (sub.engine == "slurm" && sub.dry_run) {
    std::vector<std::string> array{"sbatch"}, assemble{"sbatch"};
    for (const std::string& a : farm::array_sbatch_args(state, sub))
      array.push_back(a);
    for (const std::string& a : farm::assemble_sbatch_args(state, "<array job id>", after_any))
      assemble.push_back(a);
    std::cout << fmt::format(
        "dry run: {} tasks of up to {} frames; scripts in {}\nwould run:\n  {}\n  {}\n", tasks,
        state.chunk, state.dir.string(), farm::shell_command(array), farm::shell_command(assemble));
    std::cout << "to submit by hand: bash "
              << farm::shell_quote(
                     (state.dir / ("submit-" + std::to_string(sub.number) + ".sh")).string())
              << "\n";
    return kExitOk;
  }

  if (sub.dry_run) {  // the local engine
    std::cout << fmt::format(
        "dry run: {} tasks of up to {} frames; scripts in {}\nwould run here, {} at once:\n  "
        "LIONDANCE_TASK_ID=<0..{}> LIONDANCE_JOB_ID={} bash {}\nthen liondance farm assemble {}\n",
        tasks, state.chunk, state.dir.string(), jobs, tasks - 1, sub.array_job,
        farm::shell_quote((state.dir / sub.script()).string()),
        farm::shell_quote(state.dir.string()));
    return kExitOk;
  }

  if (sub.engine == "slurm") {
    try {
      farm::submit_slurm(state, recorded, after_any);
    } catch (const farm::FarmError& e) {
      farm::write_state(state);
      return failure(e.what());
    }
    farm::write_state(state);
    std::cout << fmt::format(
        "submitted array job {} ({} task{} of up to {} frames{}) and assemble job {}\nfarm folder "
        "{}\nfollow it with: liondance farm status {}\n",
        recorded.array_job, tasks, tasks == 1 ? "" : "s", state.chunk,
        sub.max_running > 0 ? fmt::format(", at most {} at once", sub.max_running) : "",
        recorded.assemble_job, state.dir.string(), recorded.array_job);
    if (!args.wait) return kExitOk;
    farm::wait_for(recorded);
    const farm::FarmStatus st = farm::farm_status(state, shot);
    std::cerr << farm::format_status(st, 20);
    print_status_line(st);
    return st.assembled && st.done == int(st.frames.size()) ? kExitOk : kExitFailure;
  }

  // Local engine: the same task script, `jobs` at a time, then the assemble step here.
  recorded.submitted_at = farm::unix_now();
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  recorded.runner = std::string(host) + " " + std::to_string(getpid());
  farm::write_state(state);
  std::cerr << fmt::format(
      "liondance farm: {} tasks of up to {} frames, {} at once, here; farm "
      "folder {}\n",
      tasks, state.chunk, jobs, state.dir.string());
  const int failed = farm::run_local(state, recorded, jobs, std::cerr);
  farm::write_state(state);
  if (failed > 0) {
    const farm::FarmStatus st = farm::farm_status(state, shot);
    std::cerr << farm::format_status(st, 20);
    print_status_line(st);
    return kExitFailure;
  }
  const farm::Manifest m = farm::assemble(state, std::cerr);
  const farm::FarmStatus st = farm::farm_status(state, shot);
  print_status_line(st);
  return m.complete ? kExitOk : kExitFailure;
}

int run_submit(const SubmitArgs& a) {
  const std::optional<int> chunk =
      count_option("--chunk", a.chunk.empty() ? "8" : a.chunk, 1, 1000000);
  const std::optional<int> max_running =
      count_option("--max-running", a.max_running.empty() ? "0" : a.max_running, 0, 1000000);
  const std::optional<int> jobs = count_option("-j", a.jobs.empty() ? "1" : a.jobs, 1, 4096);
  if (!chunk || !max_running || !jobs) return kExitBadInput;
  const std::string engine = a.engine.empty() ? "slurm" : a.engine;
  if (engine != "slurm" && engine != "local")
    return bad_input("--engine must be slurm or local, got '" + engine + "'");
  const int default_cpus = engine == "local" ? int(std::max(1u, cores() / unsigned(*jobs))) : 1;
  const std::optional<int> cpus = count_option(
      "--cpus-per-task", a.cpus_per_task.empty() ? std::to_string(default_cpus) : a.cpus_per_task,
      1, 4096);
  if (!cpus) return kExitBadInput;
  if (!partition_ok(a.partition))
    return bad_input("--partition: not a partition name: '" + a.partition + "'");

  std::optional<shot::Shot> shot = load(a.shot);
  if (!shot) return kExitBadInput;
  const std::string pattern = farm::absolute_pattern(shot->output.pattern);
  const fs::path out_dir = pipeline::output_folder(pattern, shot->file);
  if (const std::string problem =
          output_folder_problem(out_dir, "choose another output pattern in the shot");
      !problem.empty())
    return bad_input(problem);

  // Plan once (cached where every task looks), and check the shot can be produced at all.
  std::unique_ptr<pipeline::Production> production;
  if (const int code = produce(*shot, pipeline::cache_folder(pattern, shot->file), production);
      code != kExitOk)
    return code;
  std::vector<int> frames;
  const std::string frame_text = !a.frames.empty() ? a.frames : shot->output.frames;
  try {
    frames = frame_text.empty() ? production->all_frames() : pipeline::parse_frame_list(frame_text);
  } catch (const pipeline::FrameListError& e) {
    return bad_input(std::string("--frames: ") + e.what());
  }
  if (frames.empty()) return bad_input("no frames to render");
  const std::vector<int> performance = production->all_frames();
  for (int f : frames)
    if (f < performance.front() || f > performance.back())
      return bad_input(fmt::format("{}: frame {} is outside the performance's frames {}-{}",
                                   a.frames.empty() ? shot->file + ": /output/frames" : "--frames",
                                   f, performance.front(), performance.back()));

  farm::FarmState state;
  state.dir = farm::new_farm_dir(*shot, pattern);
  state.shot = fs::absolute(a.shot).lexically_normal().string();
  state.workdir = fs::current_path().string();
  state.liondance = a.liondance.empty() ? this_binary() : fs::absolute(a.liondance).string();
  state.pattern = pattern;
  state.frames = pipeline::format_frame_list(frames);
  state.chunk = *chunk;
  state.partition = a.partition;
  state.sbatch_args = a.sbatch_args;
  state.created = farm::unix_now();

  farm::Submission sub;
  sub.number = 1;
  sub.engine = engine;
  sub.chunks = farm::chunk_lists(farm::split_chunks(frames, *chunk));
  sub.max_running = *max_running;
  sub.cpus_per_task = *cpus;
  sub.dry_run = a.dry_run;
  if (!production->plan_from_cache())
    std::cerr << "liondance farm: planned " << shot->file << " (" << production->steps()
              << " steps); cached for the tasks\n";
  return launch(state, sub, {}, a, *jobs, *shot);
}

int run_resubmit(const SubmitArgs& a) {
  std::optional<shot::Shot> shot = load(a.shot);
  if (!shot) return kExitBadInput;
  fs::path dir = a.farm;
  if (dir.empty()) {
    const std::vector<fs::path> dirs =
        farm::farm_dirs_of(*shot, farm::absolute_pattern(shot->output.pattern));
    if (dirs.empty())
      return bad_input("no farm folder for " + shot->file + " (farm submit it first)");
    dir = dirs.front();
  }
  farm::FarmState state;
  try {
    state = farm::read_state(dir);
  } catch (const farm::FarmError& e) {
    return bad_input(e.what());
  }
  if (state.submissions.empty()) return bad_input(state.file().string() + ": no submissions");
  const farm::Submission& last = state.submissions.back();

  const std::optional<int> chunk =
      count_option("--chunk", a.chunk.empty() ? std::to_string(state.chunk) : a.chunk, 1, 1000000);
  const std::optional<int> max_running = count_option(
      "--max-running", a.max_running.empty() ? std::to_string(last.max_running) : a.max_running, 0,
      1000000);
  const std::optional<int> jobs = count_option("-j", a.jobs.empty() ? "1" : a.jobs, 1, 4096);
  if (!chunk || !max_running || !jobs) return kExitBadInput;
  const std::string engine = a.engine.empty() ? last.engine : a.engine;
  if (engine != "slurm" && engine != "local")
    return bad_input("--engine must be slurm or local, got '" + engine + "'");
  const std::optional<int> cpus = count_option(
      "--cpus-per-task",
      a.cpus_per_task.empty() ? std::to_string(last.cpus_per_task) : a.cpus_per_task, 1, 4096);
  if (!cpus) return kExitBadInput;
  if (!partition_ok(a.partition))
    return bad_input("--partition: not a partition name: '" + a.partition + "'");
  if (!a.partition.empty()) state.partition = a.partition;
  if (!a.sbatch_args.empty()) state.sbatch_args = a.sbatch_args;
  state.liondance = a.liondance.empty() ? this_binary() : fs::absolute(a.liondance).string();
  state.chunk = *chunk;

  // Which frames: those of the farm (or of --frames) that are neither valid on disk nor
  // still being rendered.
  std::set<int> wanted;
  try {
    const std::vector<int> all = pipeline::parse_frame_list(state.frames);
    const std::set<int> farm_frames(all.begin(), all.end());
    for (int f : a.frames.empty() ? all : pipeline::parse_frame_list(a.frames)) {
      if (!farm_frames.count(f))
        return bad_input(
            fmt::format("--frames: frame {} is not one of this farm's ({})", f, state.frames));
      wanted.insert(f);
    }
  } catch (const pipeline::FrameListError& e) {
    return bad_input(std::string("--frames: ") + e.what());
  }
  const farm::FarmStatus st = farm::farm_status(state, *shot);
  if (!st.slurm_problem.empty())
    return failure("cannot tell which frames are still rendering: Slurm did not answer (" +
                   st.slurm_problem + ")");
  std::vector<int> redo;
  int in_flight_frames = 0;
  for (const farm::FrameStatus& f : st.frames) {
    if (!wanted.count(f.frame)) continue;
    if (f.state == "failed" || f.state == "missing" || f.state == "stale") redo.push_back(f.frame);
    if (f.state == "running" || f.state == "pending") ++in_flight_frames;
  }
  std::vector<std::string> after_any;
  for (const farm::SubmissionStatus& s : st.submissions)
    if (s.in_flight && s.engine == "slurm" && !s.array_job.empty())
      after_any.push_back(s.array_job);
  if (in_flight_frames > 0)
    std::cerr << fmt::format(
        "liondance farm: {} frames are still queued or rendering; they are left to their tasks\n",
        in_flight_frames);
  // Earlier assemble jobs that have not started yet are superseded by the new one.
  if (!a.dry_run)
    for (const farm::Submission& s : state.submissions) {
      if (s.engine != "slurm" || s.assemble_job.empty() || s.dry_run) continue;
      if (const auto rec = farm::query_job(s.assemble_job);
          rec && !rec->empty() && rec->front().state == "PENDING")
        farm::scancel(s.assemble_job);
    }

  farm::Submission sub;
  sub.number = last.number + 1;
  sub.engine = engine;
  sub.max_running = *max_running;
  sub.cpus_per_task = *cpus;
  sub.dry_run = a.dry_run;
  if (redo.empty()) {
    if (st.assembled && after_any.empty()) {
      std::cout << "nothing to resubmit: every frame is done and assembled ("
                << st.manifest.string() << ")\n";
      return kExitOk;
    }
    // Nothing to render: assemble (after whatever still runs).
    if (engine == "local") {
      const farm::Manifest m = farm::assemble(state, std::cerr);
      return m.complete ? kExitOk : kExitFailure;
    }
    if (a.dry_run) {
      std::cout << "dry run: nothing to render; would submit only an assemble job\n";
      return kExitOk;
    }
    farm::write_scripts(state, sub, after_any);
    sub.submitted_at = farm::unix_now();
    try {
      sub.assemble_job = farm::submit_assemble(state, after_any);
    } catch (const farm::FarmError& e) {
      return failure(e.what());
    }
    state.submissions.push_back(sub);
    farm::write_state(state);
    std::cout << fmt::format("nothing to render; submitted assemble job {}\nfarm folder {}\n",
                             sub.assemble_job, state.dir.string());
    if (!a.wait) return kExitOk;
    farm::wait_for(sub);
    const farm::FarmStatus done = farm::farm_status(state, *shot);
    print_status_line(done);
    return done.assembled ? kExitOk : kExitFailure;
  }

  // The plan and the performance are cached where the tasks look (again, should the cache have
  // been cleared), as on the first submission: no task repeats the performance's searches.
  std::unique_ptr<pipeline::Production> warmed;
  if (const int code = produce(*shot, pipeline::cache_folder(state.pattern, state.shot), warmed);
      code != kExitOk)
    return code;
  sub.chunks = farm::chunk_lists(farm::split_chunks(redo, *chunk));
  std::cerr << fmt::format("liondance farm: resubmitting {} frames ({}) as submission {}\n",
                           redo.size(), pipeline::format_frame_list(redo), sub.number);
  return launch(state, sub, after_any, a, *jobs, *shot);
}

fs::path resolve_target(const std::string& target) {
  std::error_code ec;
  if (fs::is_directory(target, ec)) return target;
  if (fs::is_regular_file(target, ec)) {
    const std::optional<shot::Shot> shot = load(target);
    if (!shot) return {};
    const std::vector<fs::path> dirs =
        farm::farm_dirs_of(*shot, farm::absolute_pattern(shot->output.pattern));
    if (dirs.empty()) std::cerr << "liondance farm: no farm folder for " << target << "\n";
    return dirs.empty() ? fs::path() : dirs.front();
  }
  const std::string head = target.substr(0, target.find('_'));
  if (!head.empty() && head.find_first_not_of("0123456789") == std::string::npos) {
    const fs::path dir = farm::find_job_dir(target);
    if (dir.empty())
      std::cerr << "liondance farm: job " << target
                << " is unknown to Slurm and to the job index; give the farm folder instead\n";
    return dir;
  }
  std::cerr << "liondance farm: " << target << ": not a farm folder, shot file or job id\n";
  return {};
}

int run_status(const StatusArgs& a) {
  const std::optional<int> lines = count_option("--lines", a.lines, 0, 100000);
  if (!lines) return kExitBadInput;
  const fs::path dir = resolve_target(a.target);
  if (dir.empty()) return kExitBadInput;
  farm::FarmState state;
  try {
    state = farm::read_state(dir);
  } catch (const farm::FarmError& e) {
    return bad_input(e.what());
  }
  const std::optional<shot::Shot> shot = load(state.shot);
  if (!shot) return kExitBadInput;
  const farm::FarmStatus st = farm::farm_status(state, *shot);
  std::cout << (a.json ? farm::status_json(st) : farm::format_status(st, *lines));
  return kExitOk;
}

int run_assemble(const std::string& dir) {
  try {
    const farm::FarmState state = farm::read_state(dir);
    const farm::Manifest m = farm::assemble(state, std::cerr);
    return m.complete ? kExitOk : kExitFailure;
  } catch (const farm::FarmError& e) {
    return failure(e.what());
  }
}

void add_submit_options(CLI::App* sub, SubmitArgs& a, bool resubmit) {
  const std::string keep = resubmit ? " (default: the farm's)" : "";
  sub->add_option("shot", a.shot, "Shot file (JSON)")->required();
  sub->add_option("--frames", a.frames,
                  resubmit ? "Only these of the farm's frames (default: all of them)"
                           : "Frames, e.g. 1-240 or 1-240x4 (default: the shot's, else all)");
  sub->add_option("--chunk", a.chunk, "Frames per task (default 8)" + keep);
  sub->add_option("--max-running", a.max_running,
                  "At most this many tasks at once; 0 = no cap (default 0)" + keep);
  sub->add_option("--cpus-per-task", a.cpus_per_task,
                  "Cores per task and render threads (default: 1 on Slurm, cores/-j here)" + keep);
  sub->add_option("--partition", a.partition, "Slurm partition (default: the cluster's)" + keep);
  sub->add_option(
      "--sbatch-arg", a.sbatch_args,
      "Extra sbatch option, passed as given (repeatable), e.g. --sbatch-arg=--time=1:00:00");
  sub->add_option("--engine", a.engine,
                  "slurm (default) or local (the same tasks as child processes here)" + keep);
  sub->add_option("-j,--jobs", a.jobs, "--engine local: tasks at once (default 1)");
  sub->add_option("--liondance", a.liondance,
                  "The liondance binary the tasks run (default: this one; the same path must "
                  "work on every node)");
  sub->add_flag("--dry-run", a.dry_run, "Write the scripts and print the sbatch commands only");
  sub->add_flag("--wait", a.wait, "Slurm: wait until the tasks and the assemble job end");
  if (resubmit) sub->add_option("--farm", a.farm, "The farm folder (default: the shot's newest)");
}

}  // namespace

Runner add_farm_command(CLI::App& app) {
  auto submit = std::make_shared<SubmitArgs>();
  auto resubmit = std::make_shared<SubmitArgs>();
  auto status = std::make_shared<StatusArgs>();
  auto assemble_dir = std::make_shared<std::string>();
  CLI::App* farm = app.add_subcommand(
      "farm", "Render a shot's frames as a job array on Slurm (or here), verify and assemble them");
  farm->require_subcommand(1);

  CLI::App* s = farm->add_subcommand(
      "submit",
      "Plan once, split the frames into chunks, submit a render array and an assemble job");
  add_submit_options(s, *submit, false);
  CLI::App* r = farm->add_subcommand(
      "resubmit", "Submit the farm's missing or invalid frames again, as a new array");
  add_submit_options(r, *resubmit, true);
  CLI::App* st = farm->add_subcommand(
      "status", "Frames done, running, failed; tasks and their logs (JOB, FARM_DIR or SHOT.json)");
  st->add_option("target", status->target, "A job id, a farm folder or a shot file")->required();
  st->add_flag("--json", status->json, "As JSON");
  st->add_option("--lines", status->lines, "Lines of each failed task's log (default 20)");
  CLI::App* as = farm->add_subcommand(
      "assemble",
      "Check every frame of a farm, write the previews, movie, contact sheet and "
      "manifest (the assemble job runs this)");
  as->add_option("farm_dir", *assemble_dir, "The farm folder")->required();

  return [=] {
    if (s->parsed()) return run_submit(*submit);
    if (r->parsed()) return run_resubmit(*resubmit);
    if (st->parsed()) return run_status(*status);
    if (as->parsed()) return run_assemble(*assemble_dir);
    return kExitBadInput;
  };
}

}  // namespace liondance::cli
