#include "pipeline/render_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/temp_dir.h"

namespace liondance::pipeline {
namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RenderLog, AppendsWholeLines) {
  TempDir dir;
  const fs::path file = dir / "a.jsonl";
  {
    RenderLog log(file);
    log.write_line(R"({"frame": 1})");
    log.write_line(R"({"frame": 2})");
  }
  RenderLog(file).write_line(R"({"frame": 3})");
  EXPECT_EQ(slurp(file), "{\"frame\": 1}\n{\"frame\": 2}\n{\"frame\": 3}\n");
}

// A run killed mid-line (or a full disk) left half a line: the next line starts on a line of
// its own instead of completing the half one.
TEST(RenderLog, AHalfLineIsNotAppendedOnto) {
  TempDir dir;
  const fs::path file = dir / "a.jsonl";
  std::ofstream(file, std::ios::binary) << "{\"frame\": 1}\n{\"frame\": 2, \"fi";
  RenderLog(file).write_line(R"({"frame": 3})");
  EXPECT_EQ(slurp(file), "{\"frame\": 1}\n{\"frame\": 2, \"fi\n{\"frame\": 3}\n");
}

TEST(RenderLog, FailuresNameTheLog) {
  TempDir dir;
  try {
    RenderLog("/dev/full").write_line(R"({"frame": 1})");
    ADD_FAILURE() << "no error on a full device";
  } catch (const RenderLogError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write to the log /dev/full: No space left"),
              std::string::npos)
        << e.what();
  }
  try {
    RenderLog log(dir.path);
    ADD_FAILURE() << "opened a folder";
  } catch (const RenderLogError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the log " + dir.path.string()),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace liondance::pipeline
