// `liondance farm` through the real binary without Slurm: the local engine end to end with a
// shot and folder named `a'; rm -rf x; '`, resubmitting what was lost, a dry run, bad options.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/process.h"
#include "farm/shell.h"
#include "pipeline/frame_check.h"
#include "tests/cli/cli_runner.h"

namespace liondance::cli_test {
namespace {

const std::string kEvil = "a'; rm -rf x; '";

// About 0.05 s a frame after the first.
const char* kTinyShot = R"({
  "layout": {"kind": "quincunx", "seed": 2},
  "fps": 12,
  "render": {"width": 64, "height": 36, "spp": 4, "bounces": 3},
  "output": {"pattern": "out/<shot>.####.exr"}
}
)";

std::uint64_t hash_of(const fs::path& exr) {
  const pipeline::FrameCheck c = pipeline::check_frame(exr, 64, 36);
  EXPECT_TRUE(c.ok) << exr << ": " << c.problem;
  return c.pixel_hash;
}

std::string hex(std::uint64_t h) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
  return s;
}

// A folder and a shot with the evil name, and folders named x that `rm -rf x` would remove.
struct EvilWorkspace {
  TempDir root;
  fs::path work = root / kEvil;
  std::string shot = kEvil + ".json";
  EvilWorkspace() {
    fs::create_directories(root / "x");
    fs::create_directories(work / "x");
    fs::create_directories(work / "out" / "x");
    write_file(work / shot, kTinyShot);
  }
  bool unharmed() const {
    return fs::exists(root / "x") && fs::exists(work / "x") && fs::exists(work / "out" / "x") &&
           fs::exists(work / shot);
  }
  fs::path frame(int f) const {
    char name[16];
    std::snprintf(name, sizeof name, ".%04d.exr", f);
    return work / "out" / (kEvil + name);
  }
};

TEST(FarmLocal, AnEvilNameRendersAssemblesResubmitsAndHarmsNothing) {
  EvilWorkspace ws;
  Result r = run(ws.work, {"farm", "submit", ws.shot, "--frames", "1-5", "--chunk", "2", "--engine",
                           "local", "-j", "2", "--cpus-per-task", "1"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "5 done")) << describe(r);
  EXPECT_TRUE(ws.unharmed());

  // The manifest: every frame with its pixel hash, seconds and host; the review outputs.
  const fs::path manifest = ws.work / "out" / (kEvil + ".manifest.json");
  const nlohmann::json m = nlohmann::json::parse(read_file(manifest));
  EXPECT_TRUE(m["complete"].get<bool>());
  ASSERT_EQ(m["frames"].size(), 5u);
  for (const nlohmann::json& f : m["frames"]) {
    EXPECT_TRUE(f["ok"].get<bool>());
    EXPECT_GT(f["seconds"].get<double>(), 0.0);
    EXPECT_FALSE(f["host"].get<std::string>().empty());
  }
  EXPECT_GT(fs::file_size(ws.work / "out" / (kEvil + ".mp4")), 1000u);
  EXPECT_GT(fs::file_size(ws.work / "out" / (kEvil + ".contact.png")), 1000u);
  EXPECT_TRUE(fs::exists(ws.work / "out" / "preview" / (kEvil + ".0003.png")));

  // The same frames rendered plainly are bit-identical.
  r = run(ws.work, {"render", ws.shot, "--frames", "1-5", "--threads", "2", "--no-preview",
                    "--output", "ref/<shot>.####.exr"});
  ASSERT_EQ(r.code, 0) << describe(r);
  for (int f = 1; f <= 5; ++f) {
    char name[16];
    std::snprintf(name, sizeof name, ".%04d.exr", f);
    const std::uint64_t ref = hash_of(ws.work / "ref" / (kEvil + name));
    EXPECT_EQ(hash_of(ws.frame(f)), ref) << "frame " << f;
    EXPECT_EQ(m["frames"][f - 1]["pixel_hash"], hex(ref)) << "frame " << f;
  }

  // Lose one frame, truncate another: status sees it, resubmit renders only those two.
  fs::remove(ws.frame(2));
  fs::resize_file(ws.frame(4), fs::file_size(ws.frame(4)) / 2);
  r = run(ws.work, {"farm", "status", ws.shot});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "frames: 3 done")) << r.out;
  r = run(ws.work, {"farm", "resubmit", ws.shot, "-j", "2"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.err, "resubmitting 2 frames (2,4)")) << describe(r);
  const std::uint64_t ref4 = hash_of(ws.work / "ref" / (kEvil + ".0004.exr"));
  EXPECT_EQ(hash_of(ws.frame(4)), ref4);
  EXPECT_TRUE(fs::exists(ws.frame(2)));
  r = run(ws.work, {"farm", "resubmit", ws.shot});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "nothing to resubmit")) << describe(r);

  // Status as JSON, by folder.
  const fs::path dir = fs::directory_iterator(ws.work / "out" / "farm")->path();
  r = run(ws.work, {"farm", "status", dir.string(), "--json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const nlohmann::json st = nlohmann::json::parse(r.out);
  EXPECT_EQ(st["done"], 5);
  EXPECT_TRUE(st["assembled"].get<bool>());
  EXPECT_EQ(st["submissions"].size(), 2u);
  EXPECT_TRUE(ws.unharmed());
}

// The shot's name goes into the scripts' comment lines: a newline in it starts no command when
// the local engine runs them (nor under Slurm: the same scripts).
TEST(FarmLocal, ANewlineInTheShotNameRunsNothing) {
  TempDir root;
  const std::string name = "evil\ntouch pwned\n";
  write_file(root / (name + ".json"), kTinyShot);
  const Result r = run(root.path(), {"farm", "submit", name + ".json", "--frames", "1-2", "--chunk",
                                     "2", "--engine", "local", "--cpus-per-task", "1"});
  EXPECT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "2 done")) << describe(r);
  EXPECT_FALSE(fs::exists(root / "pwned")) << "the name's second line ran";
  EXPECT_TRUE(fs::exists(root / "out" / (name + ".0002.exr")));
}

// Frames rendered before the shot changed are stale: status says so, assemble refuses them,
// resubmit renders them again.
TEST(FarmLocal, FramesOfAnEarlierShotAreStale) {
  TempDir root;
  write_file(root / "s.json", kTinyShot);
  Result r = run(root.path(), {"farm", "submit", "s.json", "--frames", "1-2", "--engine", "local",
                               "--cpus-per-task", "2"});
  ASSERT_EQ(r.code, 0) << describe(r);
  std::string shot = kTinyShot;
  shot.replace(shot.find("\"spp\": 4"), 8, "\"spp\": 5");
  write_file(root / "s.json", shot);
  r = run(root.path(), {"farm", "status", "s.json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "frames: 0 done, 0 running, 0 pending, 0 failed, 0 missing, 2 stale"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "frame 1 stale: rendered with other render settings")) << r.out;
  const fs::path dir = fs::directory_iterator(root / "out" / "farm")->path();
  r = run(root.path(), {"farm", "assemble", dir.string()});
  EXPECT_EQ(r.code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, "stale: rendered with other render settings")) << describe(r);
  r = run(root.path(), {"farm", "resubmit", "s.json"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.err, "resubmitting 2 frames (1,2)")) << describe(r);
  EXPECT_TRUE(contains(r.out, "2 done")) << describe(r);
}

TEST(FarmLocal, ADryRunWritesTheScriptsAndPrintsTheSbatchCommands) {
  EvilWorkspace ws;
  const Result r =
      run(ws.work, {"farm", "submit", ws.shot, "--frames", "1-20", "--chunk", "8", "--max-running",
                    "2", "--cpus-per-task", "2", "--partition", "debug", "--dry-run"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "sbatch --parsable")) << r.out;
  EXPECT_TRUE(contains(r.out, "--array=0-2%2")) << r.out;
  EXPECT_TRUE(contains(r.out, "--cpus-per-task=2")) << r.out;
  EXPECT_TRUE(contains(r.out, "--partition=debug")) << r.out;
  EXPECT_TRUE(contains(r.out, "--dependency=afterok:")) << r.out;
  EXPECT_TRUE(contains(r.out, R"(/a'\''; rm -rf x; '\''/out/farm/)")) << "quoted: " << r.out;
  const fs::path dir = fs::directory_iterator(ws.work / "out" / "farm")->path();
  for (const char* script : {"render-1.sbatch", "assemble.sbatch", "submit-1.sh"}) {
    ASSERT_TRUE(fs::exists(dir / script)) << script;
    EXPECT_EQ(run_capture({"bash", "-n", (dir / script).string()}).status, 0) << script;
  }
  const std::string script = read_file(dir / "render-1.sbatch");
  EXPECT_TRUE(contains(script, "0) frames='1-8' ;;"));
  EXPECT_TRUE(contains(script, "2) frames='17-20' ;;")) << "the last chunk is short";
  const nlohmann::json state = nlohmann::json::parse(read_file(dir / "farm.json"));
  EXPECT_TRUE(state["submissions"][0]["dry_run"].get<bool>());
  EXPECT_FALSE(fs::exists(ws.frame(1)));
  const Result st = run(ws.work, {"farm", "status", dir.string()});
  EXPECT_TRUE(contains(st.out, "20 missing")) << describe(st);

  // A resubmission caches the plan and the performance for its tasks again, as the first
  // submission did, so that no task repeats the performance's searches.
  const auto cached = [&](const std::string& prefix) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(ws.work / "out" / ".liondance-cache"))
      n += e.path().filename().string().rfind(prefix, 0) == 0;
    return n;
  };
  EXPECT_EQ(cached("plan-"), 1);
  EXPECT_EQ(cached("performance-"), 1);
  fs::remove_all(ws.work / "out" / ".liondance-cache");
  const Result again = run(ws.work, {"farm", "resubmit", ws.shot, "--dry-run"});
  ASSERT_EQ(again.code, 0) << describe(again);
  EXPECT_EQ(cached("plan-"), 1);
  EXPECT_EQ(cached("performance-"), 1);
  EXPECT_TRUE(ws.unharmed());
}

TEST(FarmLocal, BadOptionsAreBadInput) {
  EvilWorkspace ws;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"farm", "submit", ws.shot, "--chunk", "0"},
        {"farm", "submit", ws.shot, "--chunk", "-1"},
        {"farm", "submit", ws.shot, "--engine", "pbs"},
        {"farm", "submit", ws.shot, "--partition", "a b"},
        {"farm", "submit", ws.shot, "--frames", "1-3,2"},
        {"farm", "submit", "missing.json"},
        {"farm", "status", "no-such-thing"},
        {"farm", "resubmit", ws.shot}}) {
    const Result r = run(ws.work, args);
    EXPECT_EQ(r.code, 2) << args[1] << " " << args.back() << ": " << describe(r);
  }
  EXPECT_TRUE(ws.unharmed());
}

}  // namespace
}  // namespace liondance::cli_test
