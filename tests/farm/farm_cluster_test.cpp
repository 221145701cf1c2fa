// `liondance farm` on a real one-node Slurm cluster (scripts/slurm-cluster up): an array of
// chunks with one task cancelled mid-render, a resubmit that fills the gap, every frame present,
// valid and bit-identical to a plain local render, the assemble job's outputs; and a task made
// to fail, reported by `farm status` with its log. Slurm missing is a failure, not a skip.
// The working folder and the shot are named `a'; rm -rf x; '` throughout.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/process.h"
#include "pipeline/frame_check.h"
#include "tests/cli/cli_runner.h"

namespace liondance::cli_test {
namespace {

using Clock = std::chrono::steady_clock;
const std::string kEvil = "a'; rm -rf x; '";

// ~0.5 s a frame on one thread after the process's first: long enough to cancel a task between
// two frames of its chunk.
const char* kShot = R"({
  "layout": {"kind": "quincunx", "seed": 2},
  "fps": 12,
  "render": {"width": 64, "height": 36, "spp": 256, "bounces": 3},
  "output": {"pattern": "out/<shot>.####.exr"}
}
)";

fs::path script() {
  return fs::path(LIONDANCE_SOURCE_DIR) / "scripts" / "slurm-cluster";
}

class FarmCluster : public ::testing::Test {
 protected:
  // Several test processes (and build trees) may share the cluster: each holds a shared lock
  // on it while it runs, and the last one out takes it down, if none found it up.
  static void SetUpTestSuite() {
    const char* d = std::getenv("LIONDANCE_SLURM_DIR");
    const std::string dir = d && *d ? d : "/tmp/liondance-slurm";
    setenv("SLURM_CONF", (dir + "/etc/slurm.conf").c_str(), 1);
    fs::create_directories(dir);
    lock_fd_ = open((dir + "/test-users.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ >= 0) flock(lock_fd_, LOCK_SH);
    was_up_ = run_capture({"bash", script().string(), "status"}).status == 0;
    const Captured up = run_capture({"bash", script().string(), "up"});
    up_ = up.status == 0;
    up_message_ = up.out + up.err;
    // The job index goes to a folder of the test's own.
    state_home_ = std::make_unique<TempDir>();
    setenv("XDG_STATE_HOME", state_home_->path().c_str(), 1);
  }
  static void TearDownTestSuite() {
    if (lock_fd_ >= 0) {
      flock(lock_fd_, LOCK_UN);
      if (up_ && !was_up_ && flock(lock_fd_, LOCK_EX | LOCK_NB) == 0)
        run_capture({"bash", script().string(), "down"});
      close(lock_fd_);
    }
    state_home_.reset();
  }
  void SetUp() override {
    ASSERT_TRUE(up_) << "scripts/slurm-cluster up failed (Slurm is required here, run "
                        "scripts/install-deps):\n"
                     << up_message_;
    fs::create_directories(root_ / "x");
    fs::create_directories(work_ / "x");
    fs::create_directories(work_ / "out" / "x");
    write_file(work_ / shot_, kShot);
  }
  bool unharmed() const {
    return fs::exists(root_ / "x") && fs::exists(work_ / "x") && fs::exists(work_ / "out" / "x");
  }
  fs::path frame(const std::string& dir, int f) const {
    char name[16];
    std::snprintf(name, sizeof name, ".%04d.exr", f);
    return work_ / dir / (kEvil + name);
  }
  nlohmann::json status_json(const std::string& target) {
    const Result r = run(work_, {"farm", "status", target, "--json"});
    EXPECT_EQ(r.code, 0) << describe(r);
    return r.code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  }
  // Polls `done` every 50 ms for up to `seconds`.
  static bool wait_until(double seconds, const std::function<bool()>& done) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return done();
  }
  static std::string array_job(const std::string& out) {
    const std::string key = "submitted array job ";
    const std::size_t at = out.find(key);
    if (at == std::string::npos) return "";
    return out.substr(at + key.size(), out.find(' ', at + key.size()) - at - key.size());
  }

  static inline bool was_up_ = false, up_ = false;
  static inline int lock_fd_ = -1;
  static inline std::string up_message_;
  static inline std::unique_ptr<TempDir> state_home_;
  TempDir tmp_;
  fs::path root_ = tmp_.path();
  fs::path work_ = root_ / kEvil;
  std::string shot_ = kEvil + ".json";
};

TEST_F(FarmCluster, SubmitCancelResubmitAndVerify) {
  // 12 frames in 3 tasks of 4, two at a time.
  Result r = run(work_, {"farm", "submit", shot_, "--frames", "1-12", "--chunk", "4",
                         "--max-running", "2", "--cpus-per-task", "1"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const std::string job = array_job(r.out);
  ASSERT_FALSE(job.empty()) << r.out;
  const fs::path farm_dir = fs::directory_iterator(work_ / "out" / "farm")->path();

  // Cancel task 1 once it has rendered the first frame of its chunk (frames 5-8).
  const fs::path log1 = farm_dir / "logs" / (job + "_1.render.jsonl");
  ASSERT_TRUE(wait_until(60, [&] { return read_file(log1).find("rendered") != std::string::npos; }))
      << "task 1 rendered nothing:\n"
      << read_file(farm_dir / "logs" / (job + "_1.log"));
  ASSERT_EQ(run_capture({"scancel", job + "_1"}).status, 0);

  // The array ends (tasks 0 and 2 complete); the assemble job dies with its dependency.
  nlohmann::json st;
  ASSERT_TRUE(wait_until(90, [&] {
    st = status_json(job);
    return !st.empty() && !st["submissions"][0]["in_flight"].get<bool>();
  })) << st.dump(2);
  EXPECT_FALSE(st["assembled"].get<bool>());
  EXPECT_EQ(st["tasks"][1]["state"], "CANCELLED") << st.dump(2);
  EXPECT_EQ(st["tasks"][0]["state"], "COMPLETED");
  EXPECT_EQ(st["tasks"][2]["state"], "COMPLETED");
  EXPECT_EQ(st["submissions"][0]["assemble_state"].get<std::string>().rfind("CANCELLED", 0), 0u)
      << st.dump(2);
  int done_in_chunk = 0;
  for (int f = 5; f <= 8; ++f)
    done_in_chunk += st["frames"][f - 1]["state"] == "done";
  EXPECT_GE(done_in_chunk, 1);
  EXPECT_LT(done_in_chunk, 4) << "the cancel landed after the task's last frame";
  EXPECT_EQ(st["failed"].get<int>(), 4 - done_in_chunk);
  r = run(work_, {"farm", "status", job});
  EXPECT_TRUE(contains(r.out, "task " + job + "_1 CANCELLED")) << r.out;
  EXPECT_TRUE(contains(r.out, "liondance farm: task " + job + "_1 on ")) << "the log's tail";

  // Resubmit: only the cancelled chunk's missing frames, then the assemble job.
  r = run(work_, {"farm", "resubmit", shot_, "--wait"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.err, "resubmitting " + std::to_string(4 - done_in_chunk) + " frames"))
      << r.err;
  st = status_json(farm_dir.string());
  EXPECT_EQ(st["done"], 12) << st.dump(2);
  EXPECT_TRUE(st["assembled"].get<bool>());
  EXPECT_EQ(st["submissions"][1]["assemble_state"], "COMPLETED");

  // Every frame present, valid, and bit-identical to a plain render here.
  r = run(work_, {"render", shot_, "--frames", "1-12", "--threads", "2", "--no-preview", "--output",
                  "ref/<shot>.####.exr", "-q"});
  ASSERT_EQ(r.code, 0) << describe(r);
  const std::vector<std::string> channels{"R", "G", "B", "A", "albedo.R", "N.X", "Z"};
  const nlohmann::json manifest =
      nlohmann::json::parse(read_file(work_ / "out" / (kEvil + ".manifest.json")));
  ASSERT_EQ(manifest["frames"].size(), 12u);
  EXPECT_TRUE(manifest["complete"].get<bool>());
  for (int f = 1; f <= 12; ++f) {
    const pipeline::FrameCheck farm = pipeline::check_frame(frame("out", f), 64, 36, channels);
    const pipeline::FrameCheck ref = pipeline::check_frame(frame("ref", f), 64, 36, channels);
    ASSERT_TRUE(farm.ok) << "frame " << f << ": " << farm.problem;
    ASSERT_TRUE(ref.ok) << "frame " << f << ": " << ref.problem;
    EXPECT_EQ(farm.pixel_hash, ref.pixel_hash) << "frame " << f;
    const nlohmann::json& m = manifest["frames"][f - 1];
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ref.pixel_hash));
    EXPECT_EQ(m["pixel_hash"], hex) << "frame " << f;
    EXPECT_GT(m["seconds"].get<double>(), 0.0) << "frame " << f;
    EXPECT_FALSE(m["host"].get<std::string>().empty()) << "frame " << f;
  }
  EXPECT_GT(fs::file_size(work_ / "out" / (kEvil + ".mp4")), 1000u);
  EXPECT_GT(fs::file_size(work_ / "out" / (kEvil + ".contact.png")), 1000u);
  EXPECT_TRUE(unharmed());
}

TEST_F(FarmCluster, AFailedTaskIsReportedWithItsLog) {
  // Tasks that run a binary that is not there fail; the assemble job dies with them.
  Result r = run(work_, {"farm", "submit", shot_, "--frames", "1-3", "--chunk", "2", "--liondance",
                         "/nonexistent/bin/liondance", "--wait"});
  EXPECT_EQ(r.code, 1) << describe(r);
  const std::string job = array_job(r.out);
  ASSERT_FALSE(job.empty()) << r.out;
  r = run(work_, {"farm", "status", job, "--lines", "5"});
  ASSERT_EQ(r.code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "frames: 0 done, 0 running, 0 pending, 3 failed")) << r.out;
  EXPECT_TRUE(contains(r.out, "task " + job + "_0 FAILED")) << r.out;
  EXPECT_TRUE(contains(r.out, "task " + job + "_1 FAILED")) << r.out;
  EXPECT_TRUE(contains(r.out, "/nonexistent/bin/liondance: No such file or directory")) << r.out;
  EXPECT_TRUE(contains(r.out, "| liondance farm: task " + job + "_1 exit 127")) << r.out;
  EXPECT_TRUE(contains(r.out, "not assembled")) << r.out;
  const nlohmann::json st = status_json(job);
  EXPECT_EQ(st["failed"], 3);
  EXPECT_EQ(st["submissions"][0]["assemble_state"].get<std::string>().rfind("CANCELLED", 0), 0u)
      << st.dump(2);
  EXPECT_TRUE(unharmed());
}

}  // namespace
}  // namespace liondance::cli_test
