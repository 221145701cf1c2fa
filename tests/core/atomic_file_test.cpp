#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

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
