#include "farm/job_script.h"

#include <fmt/format.h>

#include "farm/shell.h"
#include "pipeline/production.h"

namespace liondance::farm {

namespace {

std::string shot_label(const FarmState& state) {
  return job_name("liondance-" + pipeline::shot_name(state.shot));
}

// #SBATCH lines are read by sbatch, not by a shell, with quoting rules of their own: a value
// goes there only when it is a plain word; the command line (array_sbatch_args) always
// carries every option, so the script needs them only when submitted by hand.
void directive(std::string& out, const std::string& option, const std::string& value) {
  if (plain_word(value))
    out += "#SBATCH " + option + "=" + value + "\n";
  else
    out += "# (" + option + " is given on the sbatch command line: submit-<n>.sh)\n";
}

std::vector<std::string> common_args(const FarmState& state) {
  std::vector<std::string> a{"--chdir=" + state.workdir};
  if (!state.partition.empty()) a.push_back("--partition=" + state.partition);
  a.insert(a.end(), state.sbatch_args.begin(), state.sbatch_args.end());
  return a;
}

}  // namespace

std::string array_spec(std::size_t tasks, int max_running) {
  std::string s = tasks <= 1 ? "0" : fmt::format("0-{}", tasks - 1);
  if (max_running > 0) s += fmt::format("%{}", max_running);
  return s;
}

std::string render_script(const FarmState& state, const Submission& sub) {
  std::string s = "#!/bin/bash\n";
  s += fmt::format(
      "# liondance farm: render tasks of {} (submission {}, written by `liondance farm`).\n"
      "# Task i renders chunk i with --resume: a retry or a requeue only fills the gaps.\n"
      "# Slurm gives the task in SLURM_ARRAY_TASK_ID; the local engine in LIONDANCE_TASK_ID.\n",
      comment_text(pipeline::shot_name(state.shot)), sub.number);
  directive(s, "--job-name", shot_label(state));
  directive(s, "--array", array_spec(sub.chunks.size(), sub.max_running));
  directive(s, "--cpus-per-task", std::to_string(sub.cpus_per_task));
  s += "#SBATCH --requeue\n#SBATCH --open-mode=append\n";
  directive(s, "--output", slurm_filename(state.logs().string()) + "/%A_%a.log");
  if (!state.partition.empty()) directive(s, "--partition", state.partition);
  s += "set -u\n";
  s += "liondance=" + shell_quote(state.liondance) + "\n";
  s += "shot=" + shell_quote(state.shot) + "\n";
  s += "workdir=" + shell_quote(state.workdir) + "\n";
  s += "pattern=" + shell_quote(state.pattern) + "\n";
  s += "farm=" + shell_quote(state.dir.string()) + "\n";
  s += fmt::format("threads={}\n", sub.cpus_per_task);
  s += "task=\"${LIONDANCE_TASK_ID:-${SLURM_ARRAY_TASK_ID:-}}\"\n";
  s += "job=\"${LIONDANCE_JOB_ID:-${SLURM_ARRAY_JOB_ID:-}}\"\n";
  s += "case \"$task\" in\n";
  for (std::size_t i = 0; i < sub.chunks.size(); ++i)
    s += fmt::format("{}) frames={} ;;\n", i, shell_quote(sub.chunks[i]));
  s +=
      "*) echo \"liondance farm: no chunk for task '$task' (not an array task?)\" >&2; exit 2 ;;\n";
  s += "esac\n";
  s += R"SH(id="${job}_${task}"
host="$(hostname)"
start="$(date +%s.%N)"
echo "liondance farm: task $id on $host: frames $frames (restart ${SLURM_RESTART_COUNT:-0})"
cd "$workdir" || exit 1
"$liondance" render "$shot" --frames "$frames" --resume --no-preview --threads "$threads" -q \
  --output "$pattern" --log "$farm/logs/$id.render.jsonl"
status=$?
end="$(date +%s.%N)"
echo "liondance farm: task $id exit $status"
printf '{"task": %s, "job": "%s", "frames": "%s", "exit": %d, "start": %s, "end": %s, "host": "%s"}\n' \
  "$task" "$job" "$frames" "$status" "$start" "$end" "$host" >"$farm/tasks/$id.json.tmp" &&
  mv -f "$farm/tasks/$id.json.tmp" "$farm/tasks/$id.json"
exit "$status"
)SH";
  return s;
}

std::string assemble_script(const FarmState& state) {
  std::string s = "#!/bin/bash\n";
  s += fmt::format(
      "# liondance farm: assemble {} once every render task succeeded: check each frame,\n"
      "# write the previews, the movie, the contact sheet and the manifest.\n",
      comment_text(pipeline::shot_name(state.shot)));
  directive(s, "--job-name", shot_label(state) + "-assemble");
  directive(s, "--output", slurm_filename(state.logs().string()) + "/assemble-%j.log");
  s += "set -u\n";
  s += "liondance=" + shell_quote(state.liondance) + "\n";
  s += "workdir=" + shell_quote(state.workdir) + "\n";
  s += "farm=" + shell_quote(state.dir.string()) + "\n";
  s += "cd \"$workdir\" || exit 1\n";
  s += "exec \"$liondance\" farm assemble \"$farm\"\n";
  return s;
}

std::vector<std::string> array_sbatch_args(const FarmState& state, const Submission& sub) {
  std::vector<std::string> a{"--parsable",
                             "--job-name=" + shot_label(state),
                             "--array=" + array_spec(sub.chunks.size(), sub.max_running),
                             "--cpus-per-task=" + std::to_string(sub.cpus_per_task),
                             "--requeue",
                             "--open-mode=append",
                             "--output=" + slurm_filename(state.logs().string()) + "/%A_%a.log"};
  for (const std::string& c : common_args(state))
    a.push_back(c);
  a.push_back((state.dir / sub.script()).string());
  return a;
}

std::vector<std::string> assemble_sbatch_args(const FarmState& state, const std::string& after_ok,
                                              const std::vector<std::string>& after_any) {
  std::string dependency;
  if (!after_ok.empty()) dependency = "afterok:" + after_ok;
  for (const std::string& j : after_any)
    dependency += (dependency.empty() ? "afterany:" : ",afterany:") + j;
  std::vector<std::string> a{
      "--parsable", "--job-name=" + shot_label(state) + "-assemble",
      "--output=" + slurm_filename(state.logs().string()) + "/assemble-%j.log"};
  if (!dependency.empty()) {
    a.push_back("--dependency=" + dependency);
    a.push_back("--kill-on-invalid-dep=yes");
  }
  for (const std::string& c : common_args(state))
    a.push_back(c);
  a.push_back((state.dir / "assemble.sbatch").string());
  return a;
}

std::string submit_script(const FarmState& state, const Submission& sub,
                          const std::vector<std::string>& after_any) {
  std::vector<std::string> array{"sbatch"};
  for (const std::string& a : array_sbatch_args(state, sub))
    array.push_back(a);
  // The array's id goes into our own --dependency word, outside the quotes; found by position
  // (the first word that starts so), never by a search through the quoted text of paths.
  const std::string placeholder = "--dependency=afterok:ARRAY_JOB";
  std::string assemble_line = "sbatch";
  bool placed = false;
  for (const std::string& a : assemble_sbatch_args(state, "ARRAY_JOB", after_any)) {
    assemble_line += ' ';
    if (!placed && a.compare(0, placeholder.size(), placeholder) == 0) {
      assemble_line += "--dependency=afterok:\"$array\"";
      if (a.size() > placeholder.size()) assemble_line += shell_quote(a.substr(placeholder.size()));
      placed = true;
    } else {
      assemble_line += shell_command({a});
    }
  }
  std::string s = "#!/bin/bash\n";
  s += fmt::format(
      "# How submission {} of this farm was submitted (liondance farm): the render array,\n"
      "# then the assemble job after it. Running this again submits both again.\n",
      sub.number);
  s += "set -euo pipefail\n";
  s += "array=\"$(" + shell_command(array) + ")\"\n";
  s += "array=\"${array%%;*}\"\n";
  s += "echo \"render array job $array\"\n";
  s += assemble_line + "\n";
  return s;
}

}  // namespace liondance::farm
