#include "core/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("liondance_core_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(AtomicFile, WritesAndReplacesWithoutLeavingTemporaries) {
  fs::path dir = fresh_dir("replace");
  fs::path target = dir / "plan.json";
  liondance::write_file_atomically(target, "first");
  liondance::write_file_atomically(target, "second");
  EXPECT_EQ(slurp(target), "second");
  int entries = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(dir))
    ++entries;
  EXPECT_EQ(entries, 1);
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_TRUE(st.st_mode & S_IRUSR);
}

TEST(AtomicFile, FailureLeavesTheOldFileIntact) {
  fs::path dir = fresh_dir("fail");
  fs::path target = dir / "plan.json";
  liondance::write_file_atomically(target, "kept");
  // A directory in the target's place makes the rename fail after the write succeeded.
  fs::path blocked = dir / "sub";
  fs::create_directories(blocked / "x");
  EXPECT_THROW(liondance::write_file_atomically(blocked, "lost"), std::runtime_error);
  EXPECT_EQ(slurp(target), "kept");
  EXPECT_THROW(liondance::write_file_atomically(dir / "missing" / "f", "x"), std::runtime_error);
}

// Temporaries are hidden, carry no extension of their own (no `*.exr` listing takes one for a
// frame) and are locked while they live.
TEST(AtomicFile, TemporariesAreHiddenLockedAndEndInNoExtension) {
  fs::path dir = fresh_dir("names");
  const liondance::LockedTemporary t = liondance::create_locked_temporary(dir / "shot.0009.exr");
  const std::string name = t.path.filename().string();
  EXPECT_EQ(name.rfind(".shot.0009.exr.tmp.", 0), 0u) << name;
  EXPECT_EQ(name.size(), std::string(".shot.0009.exr.tmp.XXXXXX").size()) << name;
  EXPECT_NE(t.path.extension(), ".exr");
  EXPECT_TRUE(liondance::is_temporary_name(name));
  const int other = ::open(t.path.c_str(), O_RDWR);
  ASSERT_GE(other, 0);
  EXPECT_NE(::flock(other, LOCK_EX | LOCK_NB), 0) << "held by its writer";
  ::close(other);
  ::close(t.fd);
  ::unlink(t.path.c_str());
}

TEST(AtomicFile, TemporaryNames) {
  using liondance::is_temporary_name;
  EXPECT_TRUE(is_temporary_name(".tiny.0009.exr.tmp.Ab12Cd"));
  EXPECT_TRUE(is_temporary_name(".tiny.0009.exr.tmp.Ab12Cd.exr")) << "the old frames' form";
  EXPECT_TRUE(is_temporary_name(".plan-0f.txt.tmp.000000"));
  EXPECT_FALSE(is_temporary_name("tiny.0009.exr.tmp.Ab12Cd")) << "not hidden: not ours";
  EXPECT_FALSE(is_temporary_name(".tiny.0009.exr"));
  EXPECT_FALSE(is_temporary_name(".notes.tmp.abc"));
  EXPECT_FALSE(is_temporary_name(".notes.tmp.abc-12"));
  EXPECT_FALSE(is_temporary_name(".tmp.Ab12Cd")) << "no target name";
}

// A killed writer's temporaries go on the next run; one another writer holds locked, one made
// after the run began, and files that are not ours stay.
TEST(AtomicFile, StaleTemporariesAreRemovedOthersKept) {
  fs::path dir = fresh_dir("stale");
  const auto now = fs::file_time_type::clock::now();
  const auto old = now - std::chrono::hours(1);
  auto make = [&](const std::string& name, fs::file_time_type when) {
    std::ofstream(dir / name) << "partial";
    fs::last_write_time(dir / name, when);
    return dir / name;
  };
  const fs::path killed = make(".s.0009.exr.tmp.Ab12Cd.exr", old);
  const fs::path killed_new = make(".s.0003.exr.tmp.Zz99Yy", old);
  const fs::path fresh = make(".s.0004.exr.tmp.Qq11Ww", now + std::chrono::seconds(5));
  const fs::path mine = make("notes.tmp.Ab12Cd", old);
  const fs::path frame = make("s.0001.exr", old);
  const liondance::LockedTemporary live = liondance::create_locked_temporary(dir / "s.0005.exr");
  fs::last_write_time(live.path, old);
  const std::vector<fs::path> removed = liondance::remove_stale_temporaries(dir, now);
  EXPECT_EQ(removed.size(), 2u);
  EXPECT_FALSE(fs::exists(killed));
  EXPECT_FALSE(fs::exists(killed_new));
  for (const fs::path& kept : {fresh, mine, frame, live.path})
    EXPECT_TRUE(fs::exists(kept)) << kept;
  ::close(live.fd);
  EXPECT_EQ(liondance::remove_stale_temporaries(dir, now).size(), 1u) << "its writer is gone";
  EXPECT_TRUE(liondance::remove_stale_temporaries(dir / "none", now).empty());
}

TEST(AtomicFile, UnwritableFolderProblem) {
  fs::path dir = fresh_dir("writable");
  EXPECT_EQ(liondance::unwritable_folder_problem(dir), "");
  int entries = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(dir))
    ++entries;
  EXPECT_EQ(entries, 0) << "the test file is gone";
  std::ofstream(dir / "file") << "x";
  EXPECT_EQ(liondance::unwritable_folder_problem(dir / "file"), "Not a directory");
  EXPECT_NE(liondance::unwritable_folder_problem("/proc"), "") << "root or not";
}
