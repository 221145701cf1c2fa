// The farm's pieces alone: chunks, shell quoting (checked by bash itself), the task script run
// with a stand-in binary that records its arguments, Slurm output parsing, the state file,
// render logs and the manifest.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/process.h"
#include "farm/assemble.h"
#include "farm/chunks.h"
#include "farm/farm_state.h"
#include "farm/job_script.h"
#include "farm/shell.h"
#include "farm/slurm.h"
#include "farm/submit.h"
#include "pipeline/frame_list.h"
#include "tests/cli/cli_runner.h"

namespace liondance::farm {
namespace {

namespace fs = std::filesystem;
using cli_test::read_file;
using cli_test::TempDir;
using cli_test::write_file;

const char* kEvil = "a'; rm -rf x; '";

TEST(FarmChunks, EvenAndShortLastChunk) {
  const std::vector<int> frames = pipeline::parse_frame_list("1-10");
  const auto chunks = split_chunks(frames, 4);
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[0], (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(chunks[2], (std::vector<int>{9, 10}));
  EXPECT_EQ(chunk_lists(chunks), (std::vector<std::string>{"1-4", "5-8", "9,10"}));
  EXPECT_EQ(split_chunks(pipeline::parse_frame_list("1-240"), 8).size(), 30u);
  EXPECT_EQ(split_chunks(frames, 10).size(), 1u);
  EXPECT_EQ(split_chunks(frames, 100).size(), 1u);
  EXPECT_EQ(split_chunks(frames, 1).size(), 10u);
  EXPECT_TRUE(split_chunks({}, 3).empty());
  EXPECT_THROW(split_chunks(frames, 0), std::invalid_argument);
}

TEST(FarmChunks, KeepTheListsOrderStepsAndReverseRanges) {
  const auto chunks = split_chunks(pipeline::parse_frame_list("1-9x2,20,14-12"), 3);
  EXPECT_EQ(chunk_lists(chunks), (std::vector<std::string>{"1-5x2", "7,9,20", "14,13,12"}));
  // Every frame exactly once, in order.
  std::vector<int> joined;
  for (const auto& c : chunks)
    joined.insert(joined.end(), c.begin(), c.end());
  EXPECT_EQ(joined, pipeline::parse_frame_list("1-9x2,20,14-12"));
}

TEST(FarmScripts, ArraySpecCapsTasksAtOnce) {
  EXPECT_EQ(array_spec(12, 0), "0-11");
  EXPECT_EQ(array_spec(12, 2), "0-11%2");
  EXPECT_EQ(array_spec(1, 0), "0");
  EXPECT_EQ(array_spec(1, 4), "0%4");
}

// What bash makes of `x=<quoted>; printf %s "$x"`: the text back, and nothing run.
TEST(FarmQuoting, BashReadsBackExactlyWhatWasQuoted) {
  TempDir dir;
  const std::string pwned = (dir / "pwned").string();
  const std::vector<std::string> texts = {kEvil,
                                          "",
                                          "'",
                                          "'''",
                                          "$(touch " + pwned + ")",
                                          "`touch " + pwned + "`",
                                          "a \"b\" c",
                                          "back\\slash\\",
                                          "new\nline",
                                          "tab\there",
                                          "$HOME ${PATH} $1 !! * ? ~ #",
                                          "; touch " + pwned + " #"};
  for (const std::string& t : texts) {
    const Captured r = run_capture({"bash", "-c", "x=" + shell_quote(t) + "; printf %s \"$x\""});
    EXPECT_EQ(r.status, 0) << t << ": " << r.err;
    EXPECT_EQ(r.out, t);
    const Captured words = run_capture({"bash", "-c", "printf '%s|' " + shell_command({t, t})});
    EXPECT_EQ(words.out, t + "|" + t + "|");
  }
  EXPECT_FALSE(fs::exists(pwned));
  EXPECT_EQ(shell_quote(kEvil), R"('a'\''; rm -rf x; '\''')");
  EXPECT_EQ(shell_command({"sbatch", "--array=0-3%2", kEvil}),
            R"(sbatch --array=0-3%2 'a'\''; rm -rf x; '\''')");
}

TEST(FarmQuoting, JobNamesAndSlurmFileNames) {
  EXPECT_EQ(job_name("liondance-tiny"), "liondance-tiny");
  EXPECT_EQ(job_name(std::string("liondance-") + kEvil), "liondance-a___rm_-rf_x___");
  EXPECT_EQ(job_name(""), "_");
  EXPECT_EQ(job_name(std::string(100, 'a')).size(), 64u);
  EXPECT_EQ(slurm_filename("/a/50%/logs"), "/a/50%%/logs");
  EXPECT_TRUE(plain_word("/tmp/x/logs/%A_%a.log"));
  EXPECT_FALSE(plain_word(kEvil));
}

// A farm whose every path is the evil name, with a stand-in `liondance` that writes down the
// arguments it was given: the task script must pass them through exactly, and harm nothing.
FarmState evil_state(const fs::path& root) {
  FarmState s;
  const fs::path work = root / kEvil;
  fs::create_directories(work / "x");
  s.dir = work / "farm" / (std::string(kEvil) + "-1");
  fs::create_directories(s.dir);
  s.shot = (work / (std::string(kEvil) + ".json")).string();
  s.workdir = work.string();
  s.liondance = (work / ("bin " + std::string(kEvil))).string();
  s.pattern = (work / "out" / "<shot>.####.exr").string();
  s.frames = "1-10";
  s.chunk = 4;
  s.created = 1;
  write_file(
      s.liondance,
      "#!/bin/bash\nprintf '%s\\n' \"$PWD\" \"$@\" > \"$FAKE_ARGS\"\nexit \"${FAKE_EXIT:-0}\"\n");
  fs::permissions(s.liondance, fs::perms::owner_all);
  return s;
}

TEST(FarmScripts, TheTaskScriptPassesEveryPathThroughUnharmed) {
  TempDir root;
  fs::create_directories(root / "x");
  FarmState s = evil_state(root.path());
  Submission sub;
  sub.number = 1;
  sub.array_job = "77";
  sub.chunks = chunk_lists(split_chunks(pipeline::parse_frame_list(s.frames), 4));
  sub.cpus_per_task = 3;
  write_scripts(s, sub, {});
  const fs::path script = s.dir / sub.script();
  EXPECT_EQ(run_capture({"bash", "-n", script.string()}).status, 0);
  EXPECT_EQ(run_capture({"bash", "-n", (s.dir / "assemble.sbatch").string()}).status, 0);
  EXPECT_EQ(run_capture({"bash", "-n", (s.dir / "submit-1.sh").string()}).status, 0);
  const std::string text = read_file(script);
  EXPECT_NE(text.find("#SBATCH --requeue"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --cpus-per-task=3"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --array=0-2\n"), std::string::npos);
  EXPECT_EQ(text.find("#SBATCH --output"), std::string::npos) << "not a plain word";

  // Task 2 as the local engine runs it.
  const fs::path args = root / "args.txt";
  const pid_t pid = spawn_logged({"bash", script.string()},
                                 {{"LIONDANCE_TASK_ID", "2"},
                                  {"LIONDANCE_JOB_ID", "77"},
                                  {"FAKE_ARGS", args.string()},
                                  {"FAKE_EXIT", "3"}},
                                 s.logs() / "77_2.log");
  ASSERT_GT(pid, 0);
  const auto [done, status] = wait_any();
  EXPECT_EQ(done, pid);
  EXPECT_EQ(status, 3) << read_file(s.logs() / "77_2.log");
  const std::string expected = s.workdir + "\nrender\n" + s.shot +
                               "\n--frames\n9,10\n--resume\n--no-preview\n--threads\n3\n-q\n"
                               "--output\n" +
                               s.pattern + "\n--log\n" + (s.logs() / "77_2.render.jsonl").string() +
                               "\n";
  EXPECT_EQ(read_file(args), expected);
  const nlohmann::json record = nlohmann::json::parse(read_file(s.tasks() / "77_2.json"));
  EXPECT_EQ(record["exit"], 3);
  EXPECT_EQ(record["task"], 2);
  EXPECT_EQ(record["frames"], "9,10");
  EXPECT_GE(record["end"].get<double>(), record["start"].get<double>());
  EXPECT_NE(read_file(s.logs() / "77_2.log").find("task 77_2"), std::string::npos);
  EXPECT_TRUE(fs::exists(root / "x"));
  EXPECT_TRUE(fs::exists(fs::path(s.workdir) / "x"));

  // A task id with no chunk is an error, not a render of nothing.
  const Captured none = run_capture({"bash", script.string()});
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no chunk"), std::string::npos);
}

// A newline in the shot's name must not end the comment it is written into: each script, run
// by bash as Slurm or the local engine would, runs no line of the name.
TEST(FarmScripts, ANewlineInTheShotNameRunsNothing) {
  TempDir root;
  FarmState s = evil_state(root.path());
  const std::string name = "s\ntouch pwned\n#SBATCH --wrap=x\r\\n";
  s.shot = (fs::path(s.workdir) / (name + ".json")).string();
  Submission sub;
  sub.number = 1;
  sub.array_job = "5";
  sub.chunks = {"1-4"};
  write_scripts(s, sub, {"12"});
  // The header (comments and #SBATCH directives, up to the first command, `set ...`) is all
  // comment lines, none of them a directive from the name. (Later, in single quotes, the name
  // keeps its newlines: that is a value, not code, and past the directives.)
  for (const char* script : {"render-1.sbatch", "assemble.sbatch", "submit-1.sh"}) {
    const std::string text = read_file(s.dir / script);
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line) && line.rfind("set ", 0) != 0;) {
      EXPECT_EQ(line.rfind("#", 0), 0u) << script << ":\n" << text;
      EXPECT_NE(line.rfind("#SBATCH --wrap", 0), 0u) << script << ":\n" << text;
    }
  }
  EXPECT_NE(
      read_file(s.dir / "render-1.sbatch")
          .find("# liondance farm: render tasks of s\\ntouch pwned\\n#SBATCH --wrap=x\\r\\\\n "
                "(submission 1"),
      std::string::npos)
      << read_file(s.dir / "render-1.sbatch");
  const fs::path args = root / "args.txt";
  for (const char* script : {"render-1.sbatch", "assemble.sbatch"}) {
    const Captured r =
        run_capture({"bash", "-c",
                     "cd " + shell_quote(root.path().string()) +
                         " && LIONDANCE_TASK_ID=0 FAKE_ARGS=" + shell_quote(args.string()) +
                         " bash " + shell_quote((s.dir / script).string())});
    EXPECT_EQ(r.status, 0) << script << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(root / "pwned"));
  EXPECT_FALSE(fs::exists(fs::path(s.workdir) / "pwned"));
}

TEST(FarmQuoting, CommentTextStaysOnOneLine) {
  EXPECT_EQ(comment_text("plain name-1.json"), "plain name-1.json");
  EXPECT_EQ(comment_text("a\nb"), "a\\nb");
  EXPECT_EQ(comment_text("a\r\tb\\"), "a\\r\\tb\\\\");
  EXPECT_EQ(comment_text(std::string("\x1b[2J\x7f", 5)), "\\x1b[2J\\x7f");
  EXPECT_EQ(comment_text(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(comment_text("\xe7\x8d\x85 lion"), "\xe7\x8d\x85 lion") << "UTF-8 kept";
  // What bash makes of it after a '#': nothing at all.
  TempDir dir;
  const std::string pwned = (dir / "pwned").string();
  const Captured r = run_capture({"bash", "-c", "# " + comment_text("x\ntouch " + pwned + "\n")});
  EXPECT_EQ(r.status, 0);
  EXPECT_FALSE(fs::exists(pwned));
}

// The assemble job's dependency on the array is placed in our own --dependency word, even when
// a path holds the placeholder's text.
TEST(FarmScripts, TheSubmitScriptPutsTheArrayIdOnlyIntoTheDependency) {
  TempDir root;
  FarmState s = evil_state(root.path());
  s.dir = fs::path(s.workdir) / "farm" / "afterok:ARRAY_JOB";
  fs::create_directories(s.dir);
  Submission sub;
  sub.number = 1;
  sub.chunks = {"1-4"};
  write_scripts(s, sub, {"12"});
  const std::string text = read_file(s.dir / "submit-1.sh");
  EXPECT_NE(text.find(" --dependency=afterok:\"$array\"',afterany:12' "), std::string::npos)
      << text;
  EXPECT_NE(text.find("/farm/afterok:ARRAY_JOB/assemble.sbatch"), std::string::npos) << text;
  EXPECT_EQ(run_capture({"bash", "-n", (s.dir / "submit-1.sh").string()}).status, 0);
}

TEST(FarmScripts, SbatchArgumentsCarryEveryOption) {
  TempDir root;
  FarmState s = evil_state(root.path());
  s.partition = "gpu";
  s.sbatch_args = {"--time=10:00"};
  Submission sub;
  sub.number = 2;
  sub.chunks = {"1-4", "5-8", "9-10"};
  sub.max_running = 2;
  sub.cpus_per_task = 4;
  const std::vector<std::string> a = array_sbatch_args(s, sub);
  auto has = [&](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  EXPECT_TRUE(has(a, "--parsable"));
  EXPECT_TRUE(has(a, "--array=0-2%2"));
  EXPECT_TRUE(has(a, "--cpus-per-task=4"));
  EXPECT_TRUE(has(a, "--requeue"));
  EXPECT_TRUE(has(a, "--partition=gpu"));
  EXPECT_TRUE(has(a, "--time=10:00"));
  EXPECT_TRUE(has(a, "--chdir=" + s.workdir));
  EXPECT_TRUE(has(a, "--output=" + (s.logs() / "%A_%a.log").string()));
  EXPECT_EQ(a.back(), (s.dir / "render-2.sbatch").string());
  const std::vector<std::string> b = assemble_sbatch_args(s, "41", {"12", "30"});
  EXPECT_TRUE(has(b, "--dependency=afterok:41,afterany:12,afterany:30"));
  EXPECT_TRUE(has(b, "--kill-on-invalid-dep=yes"));
  EXPECT_EQ(b.back(), (s.dir / "assemble.sbatch").string());
  const std::vector<std::string> c = assemble_sbatch_args(s, "", {});
  EXPECT_FALSE(has(c, "--kill-on-invalid-dep=yes"));
}

TEST(FarmSlurm, ParsesScontrolSbatchAndTaskIds) {
  EXPECT_EQ(parse_task_ids("3"), (std::vector<int>{3}));
  EXPECT_EQ(parse_task_ids("2-4%2"), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(parse_task_ids("0,4-6"), (std::vector<int>{0, 4, 5, 6}));
  EXPECT_EQ(parse_task_ids("0-6:3"), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(parse_parsable("123\n"), "123");
  EXPECT_EQ(parse_parsable("sbatch: warning: x\n456;cluster\n"), "456");
  EXPECT_FALSE(parse_parsable("sbatch: error: Batch job submission failed\n"));
  const std::string text =
      "JobId=1 ArrayJobId=1 ArrayTaskId=2-3%2 ArrayTaskThrottle=2 JobName=t.sh UserId=root(0) "
      "JobState=PENDING Reason=JobArrayTaskLimit Dependency=(null) ExitCode=0:0 NodeList=(null) "
      "Command=/a b/render-1.sbatch WorkDir=/a b\n"
      "JobId=4 ArrayJobId=1 ArrayTaskId=1 JobState=FAILED Reason=NonZeroExitCode ExitCode=1:0 "
      "NodeList=vm\n"
      "JobId=9 JobName=assemble JobState=CANCELLED Reason=DependencyNeverSatisfied\n";
  const std::vector<JobRecord> r = parse_scontrol(text);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].tasks, (std::vector<int>{2, 3}));
  EXPECT_EQ(r[0].state, "PENDING");
  EXPECT_EQ(r[1].job_id, "4");
  EXPECT_EQ(r[1].array_job_id, "1");
  EXPECT_EQ(r[1].exit_code, "1:0");
  EXPECT_EQ(r[1].nodes, "vm");
  EXPECT_EQ(r[2].reason, "DependencyNeverSatisfied");
  EXPECT_TRUE(r[2].tasks.empty());
  EXPECT_TRUE(in_flight("PENDING"));
  EXPECT_TRUE(in_flight("RUNNING"));
  EXPECT_FALSE(in_flight("COMPLETED"));
  EXPECT_FALSE(in_flight("CANCELLED"));
}

TEST(FarmState, RoundTripsThroughItsFile) {
  TempDir root;
  FarmState s = evil_state(root.path());
  s.sbatch_args = {"--qos=low"};
  Submission a;
  a.number = 1;
  a.array_job = "12";
  a.assemble_job = "13";
  a.chunks = {"1-4", "5-8", "9-10"};
  a.max_running = 2;
  a.submitted_at = 1234.5;
  Submission b = a;
  b.number = 2;
  b.engine = "local";
  b.array_job = "local-2";
  b.assemble_job = "";
  b.chunks = {"5-6"};
  s.submissions = {a, b};
  write_state(s);
  const FarmState t = read_state(s.dir);
  EXPECT_EQ(t.shot, s.shot);
  EXPECT_EQ(t.pattern, s.pattern);
  EXPECT_EQ(t.liondance, s.liondance);
  EXPECT_EQ(t.sbatch_args, s.sbatch_args);
  ASSERT_EQ(t.submissions.size(), 2u);
  EXPECT_EQ(t.submissions[0].chunks, a.chunks);
  EXPECT_EQ(t.submissions[0].assemble_job, "13");
  EXPECT_EQ(t.submissions[1].engine, "local");
  EXPECT_EQ(t.submissions[1].task_id(0), "local-2_0");
  EXPECT_DOUBLE_EQ(t.submissions[0].submitted_at, 1234.5);
  EXPECT_THROW(read_state(root / "nowhere"), FarmError);
  write_file(s.dir / "farm.json", "{\"shot\": 1}");
  EXPECT_THROW(read_state(s.dir), FarmError);
}

TEST(FarmManifest, RenderLogsGiveTheLatestLineOfEachFrame) {
  TempDir dir;
  write_file(
      dir / "a.jsonl",
      R"({"frame": 1, "file": "/x/out/s.0001.exr", "status": "rendered", "seconds": 1.5, "spp": 4})"
      "\n"
      R"({"frame": 2, "file": "/x/out/s.0002.exr", "status": "rendered", "seconds": 2.0, "spp": 4, "host": "n1"})"
      "\n");
  write_file(
      dir / "b.jsonl",
      R"({"frame": 2, "file": "/y/out/s.0002.exr", "status": "rendered", "seconds": 3.0, "spp": 8, "host": "n2"})"
      "\n"
      R"({"frame": 1, "file": "/x/out/s.0001.exr", "status": "complete"})"
      "\n"
      R"({"frame": 3, "file": "/x/out/other.0003.exr", "status": "rendered", "seconds": 9})"
      "\n"
      R"({"frame": 3, "file": "/x/out/s.00)");  // cut short by a kill
  const std::map<int, std::string> names{{1, "s.0001.exr"}, {2, "s.0002.exr"}, {3, "s.0003.exr"}};
  const std::map<int, RenderRecord> r = read_render_logs({dir / "a.jsonl", dir / "b.jsonl"}, names);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.at(1).seconds, 1.5);
  EXPECT_EQ(r.at(1).host, "");
  EXPECT_DOUBLE_EQ(r.at(2).seconds, 3.0);
  EXPECT_EQ(r.at(2).host, "n2");
  EXPECT_EQ(r.at(2).spp, 8);
  EXPECT_FALSE(r.count(3)) << "another file's line does not count";
}

TEST(FarmManifest, RoundTripsAndKeepsHashesExact) {
  TempDir dir;
  Manifest m;
  m.shot = std::string("/w/") + kEvil + ".json";
  m.frames = "1-2";
  m.width = 64;
  m.height = 36;
  m.channels = {"R", "G", "B", "A"};
  m.complete = false;
  m.movie = "/w/out/s.mp4";
  ManifestFrame a;
  a.frame = 1;
  a.file = "/w/out/s.0001.exr";
  a.ok = true;
  a.pixel_hash = 0xfedcba9876543210ull;  // above 2^53: a JSON number would round it
  a.render = RenderRecord{0.25, "node7", 4};
  ManifestFrame b;
  b.frame = 2;
  b.file = "/w/out/s.0002.exr";
  b.problem = "missing";
  m.frame_list = {a, b};
  write_file(dir / "m.json", manifest_json(m));
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "m.json"));
  EXPECT_EQ(j["frames"][0]["pixel_hash"], "fedcba9876543210");
  EXPECT_EQ(j["frames"][0]["host"], "node7");
  EXPECT_TRUE(j["frames"][1]["seconds"].is_null());
  const Manifest back = read_manifest(dir / "m.json");
  EXPECT_EQ(back.shot, m.shot);
  ASSERT_EQ(back.frame_list.size(), 2u);
  EXPECT_EQ(back.frame_list[0].pixel_hash, a.pixel_hash);
  ASSERT_TRUE(back.frame_list[0].render.has_value());
  EXPECT_EQ(back.frame_list[0].render->host, "node7");
  EXPECT_FALSE(back.frame_list[1].ok);
  EXPECT_EQ(back.frame_list[1].problem, "missing");
  EXPECT_FALSE(back.frame_list[1].render.has_value());
  EXPECT_THROW(read_manifest(dir / "none.json"), FarmError);
}

}  // namespace
}  // namespace liondance::farm
